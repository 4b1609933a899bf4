#pragma once
// The three GY-85 chips read once per cycle, mapped into body FRD (mounting.hpp), the
// magnetometer corrected with the S/B parameters (paper eq. 1: M_hc = S * M_do + B, per axis).
#include <array>
#include <cstdint>

#include "app/mounting.hpp"
#include "app/params.hpp"
#include "drivers/adxl345.hpp"
#include "drivers/hmc5883l.hpp"
#include "drivers/itg3205.hpp"
#include "hal/i2c.hpp"

namespace imu::fw::app {

// One cycle's readings, body FRD. Raw counts keep their last value when a read fails.
struct BodySample {
    bool gyroOk{false};
    bool accelOk{false};
    bool magOk{false};  // a fresh, non-overflowing reading
    std::array<int16_t, 3> gyroCounts{};
    std::array<int16_t, 3> accelCounts{};
    std::array<int16_t, 3> magCounts{};                   // -4096 on an overflowing axis
    quat::Vec3<float> gyro{quat::Vec3<float>::Zero()};    // rad/s
    quat::Vec3<float> accel{quat::Vec3<float>::Zero()};   // m/s^2, specific force
    quat::Vec3<float> magRaw{quat::Vec3<float>::Zero()};  // uT, before eq. 1
    quat::Vec3<float> mag{quat::Vec3<float>::Zero()};     // uT, after eq. 1
    float temperatureC{0};
};

class SensorFrontend {
  public:
    explicit SensorFrontend(hal::I2cBus& bus, const BoardMounting& mounting = kGy85Mounting)
        : gyro_(bus), accel_(bus), mag_(bus), mounting_(mounting) {}

    void init() {
        gyro_.init();
        accel_.init();
        mag_.init();
    }

    void read(const Parameters& params, BodySample& out) {
        drivers::GyroSample<float> g;
        out.gyroOk = gyro_.read(g) == drivers::ReadStatus::Ok;
        if (out.gyroOk) {
            out.gyroCounts = bodyFromChipCounts(mounting_.gyro, g.raw);
            out.gyro = bodyFromChip(mounting_.gyro, g.rate);
            out.temperatureC = g.temperatureC;
        }
        drivers::AccelSample<float> a;
        out.accelOk = accel_.read(a) == drivers::ReadStatus::Ok;
        if (out.accelOk) {
            out.accelCounts = bodyFromChipCounts(mounting_.accel, a.raw);
            out.accel = bodyFromChip(mounting_.accel, a.accel);
        }
        drivers::MagSample<float> m;
        const auto magStatus = mag_.read(m);
        out.magOk = magStatus == drivers::ReadStatus::Ok;
        if (magStatus == drivers::ReadStatus::Ok || magStatus == drivers::ReadStatus::Invalid)
            out.magCounts = bodyFromChipCounts(mounting_.mag, m.raw, gy85::hmc5883l::kOverflow);
        if (out.magOk) {
            out.magRaw = bodyFromChip(mounting_.mag, m.field);
            const quat::Vec3<float> s(params.get(Param::MagSx), params.get(Param::MagSy),
                                      params.get(Param::MagSz));
            const quat::Vec3<float> b(params.get(Param::MagBx), params.get(Param::MagBy),
                                      params.get(Param::MagBz));
            out.mag = s.cwiseProduct(out.magRaw) + b;
        }
    }

    const drivers::SensorHealth& gyroHealth() const { return gyro_.health(); }
    const drivers::SensorHealth& accelHealth() const { return accel_.health(); }
    const drivers::SensorHealth& magHealth() const { return mag_.health(); }

  private:
    drivers::Itg3205<float> gyro_;
    drivers::Adxl345<float> accel_;
    drivers::Hmc5883l<float> mag_;
    BoardMounting mounting_;
};

}  // namespace imu::fw::app
