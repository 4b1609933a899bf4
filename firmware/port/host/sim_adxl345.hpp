#pragma once
// Simulated ADXL345: DEVID, BW_RATE, DATA_FORMAT (range and full resolution change the scale
// and the clamp), POWER_CTL (no new data in standby), data-ready in INT_SOURCE.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "port/host/sim_i2c_device.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::host {

class SimAdxl345 final : public SimI2cDevice {
  public:
    static constexpr uint8_t kDevId = 0x00, kBwRate = 0x2C, kPowerCtl = 0x2D, kIntSource = 0x30,
                             kDataFormat = 0x31, kDataX0 = 0x32;

    SimAdxl345() {
        registers_[kDevId] = 0xE5;
        registers_[kBwRate] = 0x0A;
        registers_[kIntSource] = 0x02;
    }

    // True specific force (m/s^2, chip axes): converted with the configured format.
    void setTruth(const quat::Vec3<double>& specificForce) {
        const uint8_t format = registers_[kDataFormat];
        const int range = format & 0x03;
        const bool fullResolution = (format & 0x08) != 0;
        const double lsbPerG = gy85::adxl345::lsbPerG(range, fullResolution);
        const long limit = gy85::adxl345::maxCount(range, fullResolution);  // 10..13 bits
        int16_t counts[3];
        for (int axis = 0; axis < 3; ++axis)
            counts[axis] = static_cast<int16_t>(
                std::clamp(std::lround(specificForce[axis] / units::kStandardGravity * lsbPerG),
                           -limit - 1, limit));
        setRaw(counts[0], counts[1], counts[2]);
    }

    void setRaw(int16_t x, int16_t y, int16_t z) {
        if ((registers_[kPowerCtl] & 0x08) == 0) return;  // standby
        putLittleEndian(kDataX0, x);
        putLittleEndian(kDataX0 + 2, y);
        putLittleEndian(kDataX0 + 4, z);
        registers_[kIntSource] |= 0x80;  // DATA_READY
    }

    bool measuring() const { return (registers_[kPowerCtl] & 0x08) != 0; }

  protected:
    void writeRegister(uint8_t reg, uint8_t value) override {
        if (reg == kBwRate || reg == kPowerCtl || reg == kDataFormat ||
            (reg >= 0x1D && reg <= 0x2A) || reg == 0x2E || reg == 0x2F || reg == 0x38)
            registers_[reg] = value;
    }
    void afterRead() override {}
    uint8_t readRegister(uint8_t reg) override {
        if (reg >= kDataX0 && reg < kDataX0 + 6)
            registers_[kIntSource] &= static_cast<uint8_t>(~0x80);
        return registers_[reg];
    }
};

}  // namespace imu::fw::host
