#pragma once
// The emulated board's parameter flash: two 1 KB pages as on the STM32F103, kept in RAM and
// written through to a host file over semihosting, so a saved set survives a QEMU restart.
// Flash rules: erase sets 0xFF, a write can only clear bits (new = old & data).
#include <cstddef>
#include <cstdint>

#include "hal/nvm.hpp"
#include "port/qemu/semihosting.hpp"

namespace imu::fw::qemu {

class FileFlash final : public hal::Nvm {
  public:
    static constexpr size_t kPageBytes = 1024;
    static constexpr size_t kBytes = 2 * kPageBytes;

    // Opens (or creates, erased) `path`; without a path the flash lives in RAM only.
    bool open(const char* path) {
        for (auto& b : bytes_) b = 0xFF;
        if (path == nullptr || path[0] == '\0') return true;
        fd_ = semihosting::open(path, 3);
        if (fd_ >= 0 && semihosting::fileLength(fd_) == static_cast<int32_t>(kBytes)) {
            if (semihosting::read(fd_, bytes_, kBytes)) return true;
        }
        if (fd_ < 0) fd_ = semihosting::open(path, 7);
        if (fd_ < 0) return false;
        for (auto& b : bytes_) b = 0xFF;
        return flushRange(0, kBytes);
    }

    size_t size() const override { return kBytes; }
    hal::NvmStatus read(size_t offset, uint8_t* out, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        for (size_t i = 0; i < length; ++i) out[i] = bytes_[offset + i];
        return hal::NvmStatus::Ok;
    }
    hal::NvmStatus write(size_t offset, const uint8_t* data, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        for (size_t i = 0; i < length; ++i) bytes_[offset + i] &= data[i];
        return flushRange(offset, length) ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }
    hal::NvmStatus erase(size_t offset, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        const size_t first = offset / kPageBytes * kPageBytes;
        const size_t end = (offset + length + kPageBytes - 1) / kPageBytes * kPageBytes;
        for (size_t i = first; i < end; ++i) bytes_[i] = 0xFF;
        return flushRange(first, end - first) ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }

    bool persistent() const { return fd_ >= 0; }

  private:
    bool flushRange(size_t offset, size_t length) {
        if (fd_ < 0) return true;
        return semihosting::seek(fd_, static_cast<uint32_t>(offset)) &&
               semihosting::write(fd_, bytes_ + offset, length);
    }

    uint8_t bytes_[kBytes]{};
    int32_t fd_{-1};
};

}  // namespace imu::fw::qemu
