#pragma once
// Simulated ITG-3205: identity, configuration registers, data-ready flag, hardware reset, sleep.
// Fed with the true angular rate and temperature; it converts them to counts as the chip does.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"
#include "port/host/sim_i2c_device.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::host {

class SimItg3205 final : public SimI2cDevice {
  public:
    static constexpr uint8_t kWhoAmI = 0x00, kSmplrtDiv = 0x15, kDlpfFs = 0x16, kIntCfg = 0x17,
                             kIntStatus = 0x1A, kTempOutH = 0x1B, kPwrMgm = 0x3E;

    SimItg3205() { reset(); }

    void reset() {
        registers_.fill(0);
        registers_[kWhoAmI] = 0x68;
    }

    // True rate (rad/s, chip axes) and die temperature (deg C): latched as the next sample.
    void setTruth(const quat::Vec3<double>& rateRadPerSec, double temperatureC) {
        using namespace gy85::itg3205;
        const double countsPerRad = kLsbPerRadPerSecond;
        setRaw(toCounts((temperatureC - kTempOffsetC) * kTempLsbPerC - kTempRawOffset),
               toCounts(rateRadPerSec.x() * countsPerRad),
               toCounts(rateRadPerSec.y() * countsPerRad),
               toCounts(rateRadPerSec.z() * countsPerRad));
    }

    void setRaw(int16_t temperature, int16_t x, int16_t y, int16_t z) {
        if (registers_[kPwrMgm] & 0x40) return;  // SLEEP: outputs frozen
        putBigEndian(kTempOutH, temperature);
        putBigEndian(kTempOutH + 2, x);
        putBigEndian(kTempOutH + 4, y);
        putBigEndian(kTempOutH + 6, z);
        registers_[kIntStatus] |= 0x01;  // RAW_DATA_RDY
    }

    // Output rate the configuration selects (Hz).
    double sampleRateHz() const {
        const double internal = (registers_[kDlpfFs] & 0x07) == 0 ? 8000.0 : 1000.0;
        return internal / (registers_[kSmplrtDiv] + 1.0);
    }
    bool fullScaleCorrect() const { return ((registers_[kDlpfFs] >> 3) & 0x03) == 3; }

  protected:
    void writeRegister(uint8_t reg, uint8_t value) override {
        switch (reg) {
            case kSmplrtDiv:
            case kDlpfFs:
            case kIntCfg:
                registers_[reg] = value;
                break;
            case kPwrMgm:
                if (value & 0x80) {
                    reset();
                } else {
                    registers_[reg] = value & 0x7F;
                }
                break;
            default:
                break;  // WHO_AM_I, status and data are read-only here
        }
    }
    uint8_t readRegister(uint8_t reg) override {
        const uint8_t value = registers_[reg];
        if (reg == kIntStatus) registers_[kIntStatus] &= static_cast<uint8_t>(~0x01);
        return value;
    }

  private:
    static int16_t toCounts(double value) {
        return static_cast<int16_t>(std::clamp(std::lround(value), long(gy85::itg3205::kMinCount),
                                               long(gy85::itg3205::kMaxCount)));
    }
};

}  // namespace imu::fw::host
