#pragma once
// I2C1 master on PB6 (SCL) / PB7 (SDA) at 400 kHz, polled, for the GY-85 (RM0008 26.3.3, with
// the 1-, 2- and N-byte reception sequences). Every wait is bounded by a deadline on the DWT
// cycle counter; a timeout, a lost arbitration or a bus error leaves the bus in recovery: the
// pins are taken as GPIO, SCL is clocked up to 9 times until a slave holding SDA low lets go,
// a STOP is generated, and the peripheral is reset and configured again.
#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"
#include "port/cortexm/cortexm.hpp"
#include "port/stm32f1/registers.hpp"

namespace imu::fw::stm32f1 {

class I2cMaster final : public hal::I2cBus {
  public:
    static constexpr uint32_t kSclPin = 6, kSdaPin = 7;

    explicit I2cMaster(uint32_t pclk1Hz, uint32_t coreHz)
        : pclk1Hz_(pclk1Hz), timeoutCycles_(coreHz / 1000 * 2) {}  // 2 ms per step

    void start() {
        reg(kRccApb2enr) |= kApb2GpioB | kApb2Afio;
        reg(kRccApb1enr) |= kApb1I2c1;
        recoverBus();
    }

    hal::I2cStatus writeRegisters(uint8_t address, uint8_t regAddr, const uint8_t* data,
                                  size_t length) override {
        hal::I2cStatus s = begin(address, false);
        if (s == hal::I2cStatus::Ok) s = sendByte(regAddr);
        for (size_t i = 0; s == hal::I2cStatus::Ok && i < length; ++i) s = sendByte(data[i]);
        if (s == hal::I2cStatus::Ok) s = waitSr1(kI2cSr1Btf);
        return finish(s);
    }

    hal::I2cStatus readRegisters(uint8_t address, uint8_t regAddr, uint8_t* out,
                                 size_t length) override {
        if (length == 0) return hal::I2cStatus::Ok;
        hal::I2cStatus s = begin(address, false);
        if (s == hal::I2cStatus::Ok) s = sendByte(regAddr);
        if (s == hal::I2cStatus::Ok) s = waitSr1(kI2cSr1Btf);
        if (s == hal::I2cStatus::Ok) s = begin(address, true, length);  // repeated start
        if (s == hal::I2cStatus::Ok) s = receive(out, length);
        if (s != hal::I2cStatus::Ok) return finish(s);
        ++transfers_;
        return waitStopCleared();
    }

    uint32_t transfers() const { return transfers_; }
    uint32_t recoveries() const { return recoveries_; }

  private:
    static volatile uint32_t& r(uint32_t offset) { return reg(kI2c1 + offset); }
    static uint32_t cycles() { return reg(cortexm::kDwtCyccnt); }
    // Reading SR1 then SR2 clears ADDR.
    static void clearAddr() {
        uint32_t sr = r(kI2cSr1);
        sr = r(kI2cSr2);
        __asm volatile("" : : "r"(sr));
    }

    void configure() {
        r(kI2cCr1) = kI2cCr1Swrst;
        r(kI2cCr1) = 0;
        const uint32_t mhz = pclk1Hz_ / 1000000u;
        r(kI2cCr2) = mhz;                                     // FREQ
        r(kI2cCcr) = (1u << 15) | (pclk1Hz_ / (3 * 400000));  // fast mode, duty 2:1
        r(kI2cTrise) = mhz * 300 / 1000 + 1;                  // 300 ns rise time
        r(kI2cCr1) = kI2cCr1Pe;
    }

    // Frees a bus a slave holds (it was cut off mid-byte): up to 9 SCL pulses until SDA is
    // high, then a STOP; then the peripheral starts over.
    void recoverBus() {
        ++recoveries_;
        r(kI2cCr1) = 0;
        reg(kGpioB + kGpioBsrr) = (1u << kSclPin) | (1u << kSdaPin);
        configurePin(kGpioB, kSclPin, kPinOutOpenDrain);
        configurePin(kGpioB, kSdaPin, kPinOutOpenDrain);
        delayUs(5);
        for (int i = 0; i < 9 && (reg(kGpioB + kGpioIdr) & (1u << kSdaPin)) == 0; ++i) {
            reg(kGpioB + kGpioBrr) = 1u << kSclPin;
            delayUs(5);
            reg(kGpioB + kGpioBsrr) = 1u << kSclPin;
            delayUs(5);
        }
        reg(kGpioB + kGpioBrr) = 1u << kSdaPin;  // STOP: SDA rises while SCL is high
        delayUs(5);
        reg(kGpioB + kGpioBsrr) = 1u << kSdaPin;
        delayUs(5);
        configurePin(kGpioB, kSclPin, kPinAfOpenDrain);
        configurePin(kGpioB, kSdaPin, kPinAfOpenDrain);
        configure();
    }

    void delayUs(uint32_t us) const {
        const uint32_t start = cycles();
        const uint32_t wait = timeoutCycles_ / 2000 * us;
        while (cycles() - start < wait) {
        }
    }

    hal::I2cStatus waitSr1(uint32_t mask) {
        const uint32_t start = cycles();
        for (;;) {
            const uint32_t sr1 = r(kI2cSr1);
            if (sr1 & kI2cSr1Af) {
                r(kI2cSr1) = ~kI2cSr1Af;
                return hal::I2cStatus::Nack;
            }
            if (sr1 & (kI2cSr1Berr | kI2cSr1Arlo)) return hal::I2cStatus::Timeout;
            if (sr1 & mask) return hal::I2cStatus::Ok;
            if (cycles() - start > timeoutCycles_) return hal::I2cStatus::Timeout;
        }
    }

    // START (or repeated START) and the address; for a read, sets up ACK/POS for `length`.
    hal::I2cStatus begin(uint8_t address, bool read, size_t length = 0) {
        if (!read) {
            const uint32_t start = cycles();
            while (r(kI2cSr2) & kI2cSr2Busy) {
                if (cycles() - start > timeoutCycles_) return hal::I2cStatus::Timeout;
            }
        }
        r(kI2cCr1) = (r(kI2cCr1) & ~kI2cCr1Pos) | kI2cCr1Start | kI2cCr1Ack;
        hal::I2cStatus s = waitSr1(kI2cSr1Sb);
        if (s != hal::I2cStatus::Ok) return s;
        r(kI2cDr) = static_cast<uint32_t>(address << 1) | (read ? 1u : 0u);
        if (read && length == 2) r(kI2cCr1) = r(kI2cCr1) | kI2cCr1Pos;
        s = waitSr1(kI2cSr1Addr);
        if (s != hal::I2cStatus::Ok) return s;
        if (read && length == 1) {
            // Single byte: NACK it and ask for STOP right after ADDR is cleared.
            r(kI2cCr1) = r(kI2cCr1) & ~kI2cCr1Ack;
            cortexm::CriticalSection cs;
            clearAddr();
            r(kI2cCr1) = r(kI2cCr1) | kI2cCr1Stop;
            return hal::I2cStatus::Ok;
        }
        clearAddr();
        if (read && length == 2) r(kI2cCr1) = r(kI2cCr1) & ~kI2cCr1Ack;
        return hal::I2cStatus::Ok;
    }

    hal::I2cStatus sendByte(uint8_t b) {
        const hal::I2cStatus s = waitSr1(kI2cSr1Txe);
        if (s == hal::I2cStatus::Ok) r(kI2cDr) = b;
        return s;
    }

    hal::I2cStatus receive(uint8_t* out, size_t n) {
        hal::I2cStatus s;
        if (n == 1) {
            if ((s = waitSr1(kI2cSr1Rxne)) != hal::I2cStatus::Ok) return s;
            out[0] = static_cast<uint8_t>(r(kI2cDr));
            return s;
        }
        if (n == 2) {
            if ((s = waitSr1(kI2cSr1Btf)) != hal::I2cStatus::Ok) return s;
            cortexm::CriticalSection cs;
            r(kI2cCr1) = r(kI2cCr1) | kI2cCr1Stop;
            out[0] = static_cast<uint8_t>(r(kI2cDr));
            out[1] = static_cast<uint8_t>(r(kI2cDr));
            return s;
        }
        size_t i = 0;
        while (n - i > 3) {
            if ((s = waitSr1(kI2cSr1Rxne)) != hal::I2cStatus::Ok) return s;
            out[i++] = static_cast<uint8_t>(r(kI2cDr));
        }
        // Three left: N-2 in DR, N-1 in the shift register once BTF is set.
        if ((s = waitSr1(kI2cSr1Btf)) != hal::I2cStatus::Ok) return s;
        r(kI2cCr1) = r(kI2cCr1) & ~kI2cCr1Ack;
        out[i++] = static_cast<uint8_t>(r(kI2cDr));
        if ((s = waitSr1(kI2cSr1Btf)) != hal::I2cStatus::Ok) return s;
        {
            cortexm::CriticalSection cs;
            r(kI2cCr1) = r(kI2cCr1) | kI2cCr1Stop;
            out[i++] = static_cast<uint8_t>(r(kI2cDr));
        }
        if ((s = waitSr1(kI2cSr1Rxne)) != hal::I2cStatus::Ok) return s;
        out[i++] = static_cast<uint8_t>(r(kI2cDr));
        return s;
    }

    hal::I2cStatus waitStopCleared() {
        const uint32_t start = cycles();
        while (r(kI2cCr1) & kI2cCr1Stop) {
            if (cycles() - start > timeoutCycles_) {
                recoverBus();
                return hal::I2cStatus::Timeout;
            }
        }
        return hal::I2cStatus::Ok;
    }

    // Ends a write (or a failed read): STOP, and recovery when the bus misbehaved.
    hal::I2cStatus finish(hal::I2cStatus s) {
        if (s == hal::I2cStatus::Timeout) {
            recoverBus();
            return s;
        }
        r(kI2cCr1) = r(kI2cCr1) | kI2cCr1Stop;
        const hal::I2cStatus stop = waitStopCleared();
        if (s == hal::I2cStatus::Ok) ++transfers_;
        return s == hal::I2cStatus::Ok ? stop : s;
    }

    uint32_t pclk1Hz_;
    uint32_t timeoutCycles_;
    uint32_t transfers_{0};
    uint32_t recoveries_{0};
};

}  // namespace imu::fw::stm32f1
