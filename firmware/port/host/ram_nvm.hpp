#pragma once
// RAM-backed NVM with fault injection: cutPowerAfter(n) lets the next n bytes of writes and
// erases land, tears the byte after them (a garbage value), then fails every operation until
// restorePower(). With flash semantics a write can only clear bits, as on NOR flash.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/nvm.hpp"

namespace imu::fw::host {

class RamNvm final : public hal::Nvm {
  public:
    explicit RamNvm(size_t size, bool flashSemantics = true)
        : bytes_(size, 0xFF), flash_(flashSemantics) {}

    size_t size() const override { return bytes_.size(); }

    hal::NvmStatus read(size_t offset, uint8_t* out, size_t length) override {
        if (offset + length > bytes_.size()) return hal::NvmStatus::OutOfRange;
        if (!powered_) return hal::NvmStatus::Error;
        for (size_t i = 0; i < length; ++i) out[i] = bytes_[offset + i];
        return hal::NvmStatus::Ok;
    }

    hal::NvmStatus write(size_t offset, const uint8_t* data, size_t length) override {
        return apply(offset, length, [&](size_t i) {
            return flash_ ? static_cast<uint8_t>(bytes_[offset + i] & data[i]) : data[i];
        });
    }

    hal::NvmStatus erase(size_t offset, size_t length) override {
        return apply(offset, length, [](size_t) { return uint8_t{0xFF}; });
    }

    void cutPowerAfter(size_t bytes) {
        budget_ = bytes;
        armed_ = true;
    }
    void restorePower() {
        powered_ = true;
        armed_ = false;
    }
    bool powered() const { return powered_; }
    size_t bytesTouched() const { return touched_; }
    std::vector<uint8_t>& raw() { return bytes_; }

  private:
    template <typename NewValue>
    hal::NvmStatus apply(size_t offset, size_t length, NewValue&& newValue) {
        if (offset + length > bytes_.size()) return hal::NvmStatus::OutOfRange;
        if (!powered_) return hal::NvmStatus::Error;
        for (size_t i = 0; i < length; ++i) {
            if (armed_ && budget_ == 0) {
                bytes_[offset + i] = static_cast<uint8_t>(newValue(i) ^ 0x5A);  // torn byte
                powered_ = false;
                return hal::NvmStatus::Error;
            }
            if (armed_) --budget_;
            bytes_[offset + i] = newValue(i);
            ++touched_;
        }
        return hal::NvmStatus::Ok;
    }

    std::vector<uint8_t> bytes_;
    bool flash_;
    bool powered_{true};
    bool armed_{false};
    size_t budget_{0};
    size_t touched_{0};
};

}  // namespace imu::fw::host
