#pragma once
// File-backed NVM for imu-sitl: the whole image is kept in memory and every write or erase is
// written through to the file and flushed, so the parameters survive a restart.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "hal/nvm.hpp"

namespace imu::fw::host {

class FileNvm final : public hal::Nvm {
  public:
    // Opens (or creates, erased) a storage file of `size` bytes; ok() tells whether it worked.
    FileNvm(const std::string& path, size_t size) : bytes_(size, 0xFF) {
        file_ = std::fopen(path.c_str(), "r+b");
        if (file_ != nullptr) {
            const size_t got = std::fread(bytes_.data(), 1, size, file_);
            if (got < size) flush(got, size - got);  // short or new file: extend it erased
        } else {
            file_ = std::fopen(path.c_str(), "w+b");
            if (file_ != nullptr) flush(0, size);
        }
    }
    ~FileNvm() {
        if (file_ != nullptr) std::fclose(file_);
    }
    FileNvm(const FileNvm&) = delete;
    FileNvm& operator=(const FileNvm&) = delete;

    bool ok() const { return file_ != nullptr && !failed_; }
    size_t size() const override { return bytes_.size(); }

    hal::NvmStatus read(size_t offset, uint8_t* out, size_t length) override {
        if (offset + length > bytes_.size()) return hal::NvmStatus::OutOfRange;
        for (size_t i = 0; i < length; ++i) out[i] = bytes_[offset + i];
        return hal::NvmStatus::Ok;
    }
    hal::NvmStatus write(size_t offset, const uint8_t* data, size_t length) override {
        if (offset + length > bytes_.size()) return hal::NvmStatus::OutOfRange;
        for (size_t i = 0; i < length; ++i) bytes_[offset + i] = data[i];
        return flush(offset, length) ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }
    hal::NvmStatus erase(size_t offset, size_t length) override {
        if (offset + length > bytes_.size()) return hal::NvmStatus::OutOfRange;
        for (size_t i = 0; i < length; ++i) bytes_[offset + i] = 0xFF;
        return flush(offset, length) ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }

  private:
    bool flush(size_t offset, size_t length) {
        if (file_ == nullptr) return false;
        const bool ok = std::fseek(file_, static_cast<long>(offset), SEEK_SET) == 0 &&
                        std::fwrite(bytes_.data() + offset, 1, length, file_) == length &&
                        std::fflush(file_) == 0;
        if (!ok) failed_ = true;
        return ok;
    }

    std::vector<uint8_t> bytes_;
    std::FILE* file_{nullptr};
    bool failed_{false};
};

}  // namespace imu::fw::host
