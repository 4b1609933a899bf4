#pragma once
// Simulated HMC5883L: CRA/CRB/MODE, identification 'H' '4' '3', data in X, Z, Y order, -4096 on
// an overflowing axis, the gain setting the scale, single-measurement mode returning to idle,
// continuous mode updating on each new truth value, RDY in STATUS, and the datasheet's pointer
// rule (after 0x08 back to 0x03; from 0x0C on back to 0x00).
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "port/host/sim_i2c_device.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::host {

class SimHmc5883l final : public SimI2cDevice {
  public:
    static constexpr uint8_t kCra = 0x00, kCrb = 0x01, kMode = 0x02, kDataXMsb = 0x03,
                             kStatus = 0x09, kIdA = 0x0A;

    SimHmc5883l() {
        registers_[kCra] = 0x10;
        registers_[kCrb] = 0x20;
        registers_[kMode] = 0x01;
        registers_[kIdA] = 'H';
        registers_[kIdA + 1] = '4';
        registers_[kIdA + 2] = '3';
    }

    // True field (uT, chip axes). Measured now in continuous mode, else at the next trigger.
    void setTruth(const quat::Vec3<double>& fieldMicrotesla) {
        truth_ = fieldMicrotesla;
        useRaw_ = false;
        if ((registers_[kMode] & 0x03) == 0x00) measure();
    }
    // Exact counts (X, Y, Z) for the next measurement, bypassing the gain.
    void setRaw(int16_t x, int16_t y, int16_t z) {
        raw_[0] = x;
        raw_[1] = y;
        raw_[2] = z;
        useRaw_ = true;
        if ((registers_[kMode] & 0x03) == 0x00) measure();
    }

    uint8_t gain() const { return registers_[kCrb] >> 5; }
    uint32_t measurements() const { return measurements_; }

  protected:
    void writeRegister(uint8_t reg, uint8_t value) override {
        if (reg == kCra || reg == kCrb) registers_[reg] = value;
        if (reg == kMode) {
            registers_[kMode] = value & 0x83;
            if ((value & 0x03) == 0x01) {
                measure();
                registers_[kMode] = (value & 0x80) | 0x03;  // back to idle
            }
        }
    }
    uint8_t readRegister(uint8_t reg) override {
        if (reg >= kDataXMsb && reg <= 0x08) registers_[kStatus] &= static_cast<uint8_t>(~0x01);
        return registers_[reg];
    }
    uint8_t nextPointer(uint8_t reg) const override {
        if (reg == 0x08) return kDataXMsb;
        if (reg >= 0x0C) return 0x00;
        return static_cast<uint8_t>(reg + 1);
    }

  private:
    void measure() {
        int16_t counts[3];
        for (int axis = 0; axis < 3; ++axis) {
            if (useRaw_) {
                counts[axis] = raw_[axis];
                continue;
            }
            const long value = std::lround(truth_[axis] / units::kMicroTeslaPerGauss *
                                           gy85::hmc5883l::kLsbPerGauss[gain() & 0x07]);
            counts[axis] = (value < gy85::hmc5883l::kMinCount || value > gy85::hmc5883l::kMaxCount)
                               ? gy85::hmc5883l::kOverflow
                               : int16_t(value);
        }
        putBigEndian(kDataXMsb, counts[0]);
        putBigEndian(kDataXMsb + 2, counts[2]);  // Z before Y
        putBigEndian(kDataXMsb + 4, counts[1]);
        registers_[kStatus] |= 0x01;
        ++measurements_;
    }

    quat::Vec3<double> truth_{quat::Vec3<double>::Zero()};
    int16_t raw_[3]{};
    bool useRaw_{false};
    uint32_t measurements_{0};
};

// QMC5883L lookalike, for the detection test: chip id 0xFF at 0x0D, little-endian X, Y, Z at 0x00.
class SimQmc5883l final : public SimI2cDevice {
  public:
    SimQmc5883l() { registers_[0x0D] = 0xFF; }

  protected:
    void writeRegister(uint8_t reg, uint8_t value) override {
        if (reg >= 0x09 && reg <= 0x0B) registers_[reg] = value;
    }
};

}  // namespace imu::fw::host
