#pragma once
// hal::Nvm on the last two 1 KB pages of the STM32F103C8's flash (0x0800F800, RM0008 3.3.3 and
// PM0075): erase is per page, programming is per half-word and only onto an erased half-word.
// firmware/storage writes even lengths at even offsets, which maps onto half-words directly; an
// odd edge is merged with the byte already there (allowed while that half-word is still erased).
// The CPU stalls while flash is busy (about 20 ms per page erase): a save costs one cycle.
#include <cstddef>
#include <cstdint>

#include "hal/nvm.hpp"
#include "port/stm32f1/registers.hpp"

namespace imu::fw::stm32f1 {

class FlashNvm final : public hal::Nvm {
  public:
    static constexpr uint32_t kBase = 0x0800F800;
    static constexpr size_t kPageBytes = 1024;
    static constexpr size_t kBytes = 2 * kPageBytes;

    size_t size() const override { return kBytes; }

    hal::NvmStatus read(size_t offset, uint8_t* out, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        const auto* p = reinterpret_cast<const volatile uint8_t*>(kBase + offset);
        for (size_t i = 0; i < length; ++i) out[i] = p[i];
        return hal::NvmStatus::Ok;
    }

    hal::NvmStatus erase(size_t offset, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        unlock();
        bool ok = true;
        for (size_t page = offset / kPageBytes * kPageBytes; page < offset + length && ok;
             page += kPageBytes) {
            reg(kFlashCr) = kFlashCrPer;
            reg(kFlashAr) = kBase + page;
            reg(kFlashCr) = kFlashCrPer | kFlashCrStrt;
            ok = waitDone();
        }
        lock();
        return ok ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }

    hal::NvmStatus write(size_t offset, const uint8_t* data, size_t length) override {
        if (offset + length > kBytes) return hal::NvmStatus::OutOfRange;
        unlock();
        bool ok = true;
        size_t i = 0;
        while (i < length && ok) {
            const size_t at = offset + i;
            const size_t even = at & ~size_t{1};
            auto* half = reinterpret_cast<volatile uint16_t*>(kBase + even);
            uint16_t value = *half;
            if (at == even && i + 1 < length) {
                value = static_cast<uint16_t>(data[i] | (data[i + 1] << 8));
                i += 2;
            } else if (at == even) {
                value = static_cast<uint16_t>((value & 0xFF00) | data[i]);
                i += 1;
            } else {
                value = static_cast<uint16_t>((value & 0x00FF) | (data[i] << 8));
                i += 1;
            }
            if (*half == value) continue;
            if (*half != 0xFFFF) {
                ok = false;  // not erased: flash cannot set bits
                break;
            }
            reg(kFlashCr) = kFlashCrPg;
            *half = value;
            ok = waitDone() && *half == value;
        }
        reg(kFlashCr) = 0;
        lock();
        return ok ? hal::NvmStatus::Ok : hal::NvmStatus::Error;
    }

  private:
    static void unlock() {
        if (reg(kFlashCr) & kFlashCrLock) {
            reg(kFlashKeyr) = 0x45670123;
            reg(kFlashKeyr) = 0xCDEF89AB;
        }
    }
    static void lock() { reg(kFlashCr) = kFlashCrLock; }
    static bool waitDone() {
        while (reg(kFlashSr) & kFlashSrBsy) {
        }
        const uint32_t sr = reg(kFlashSr);
        reg(kFlashSr) = kFlashSrEop | kFlashSrPgErr | kFlashSrWrPrtErr;  // write 1 to clear
        reg(kFlashCr) = reg(kFlashCr) & ~(kFlashCrPer | kFlashCrStrt);
        return (sr & (kFlashSrPgErr | kFlashSrWrPrtErr)) == 0;
    }
};

}  // namespace imu::fw::stm32f1
