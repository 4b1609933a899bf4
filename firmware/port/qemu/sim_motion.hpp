#pragma once
// The GY-85's motion for the emulated board, in float without the heap: a body rate profile
// integrated into the attitude every 10 ms, gravity and the earth field rotated into the body,
// sensor noise and a gyro bias, rounded to the chips' counts (body FRD; the board maps them to
// chip axes). The ideas of core/sim (static, rate table, tumble), much smaller.
#include <array>
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::qemu {

enum class Motion : uint8_t { Static, RateTable, Tumble };

struct BodyCounts {
    std::array<int16_t, 3> gyro{};
    std::array<int16_t, 3> accel{};
    std::array<int16_t, 3> mag{};
    int16_t gyroTemperature{0};
};

class SimMotion {
  public:
    static constexpr float kDt = 0.01f;
    static constexpr float kG = units::standardGravity<float>;

    SimMotion(Motion motion, uint32_t seed) : motion_(motion), rng_(seed * 2654435761u + 1u) {
        // Start tilted a little (roll 2 deg, pitch -1 deg, yaw 30 deg), Z-Y-X.
        q_ = fromEuler(units::degToRad(2.0f), units::degToRad(-1.0f), units::degToRad(30.0f));
    }

    // One 10 ms step; returns the counts the chips hold for it.
    BodyCounts step() {
        t_ += kDt;
        const quat::Vec3<float> w = rate(t_);
        // q <- q * exp(w dt / 2)
        const float angle = w.norm() * kDt;
        if (angle > 0.0f) {
            const quat::Vec3<float> axis = w / w.norm();
            const float s = std::sin(angle * 0.5f);
            const quat::Quat<float> dq(std::cos(angle * 0.5f), axis.x() * s, axis.y() * s,
                                       axis.z() * s);
            q_ = quat::normalized(quat::multiply(q_, dq));
        }
        const quat::Vec3<float> specificForce =
            quat::rotateEarthToBody(q_, quat::Vec3<float>(0.0f, 0.0f, -kG));
        const quat::Vec3<float> field = quat::rotateEarthToBody(q_, fieldNed_);
        BodyCounts c;
        constexpr float kGyroLsbPerRad = float(gy85::itg3205::kLsbPerRadPerSecond);
        constexpr float kAccelLsbPerMs2 = float(gy85::adxl345::kLsbPerG / units::kStandardGravity);
        constexpr float kMagLsbPerUt = float(gy85::hmc5883l::kLsbPerMicroTesla);
        for (int i = 0; i < 3; ++i) {
            c.gyro[size_t(i)] = counts((w[i] + bias_[i]) * kGyroLsbPerRad + noise(3.0f));
            c.accel[size_t(i)] = counts(specificForce[i] * kAccelLsbPerMs2 + noise(0.8f));
            c.mag[size_t(i)] = counts(field[i] * kMagLsbPerUt + noise(2.2f));
        }
        using namespace gy85::itg3205;
        c.gyroTemperature =
            counts((30.0f - float(kTempOffsetC)) * float(kTempLsbPerC) - float(kTempRawOffset));
        return c;
    }

    float time() const { return t_; }
    const quat::Quat<float>& attitude() const { return q_; }

  private:
    quat::Vec3<float> rate(float t) const {
        switch (motion_) {
            case Motion::RateTable: {
                // 30 deg/s about body down after 2 s at rest.
                return quat::Vec3<float>(0.0f, 0.0f, t < 2.0f ? 0.0f : units::degToRad(30.0f));
            }
            case Motion::Tumble:
                return quat::Vec3<float>(1.5f * std::sin(0.70f * t),
                                         1.2f * std::sin(0.43f * t + 1.0f),
                                         1.0f * std::sin(0.31f * t + 2.0f));
            case Motion::Static:
            default:
                return quat::Vec3<float>::Zero();
        }
    }

    static quat::Quat<float> fromEuler(float roll, float pitch, float yaw) {
        const float cr = std::cos(roll / 2), sr = std::sin(roll / 2);
        const float cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
        const float cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
        return quat::Quat<float>(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                                 cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy);
    }

    static int16_t counts(float v) {
        if (v > 32767.0f) return 32767;
        if (v < -32768.0f) return -32768;
        return static_cast<int16_t>(v < 0.0f ? v - 0.5f : v + 0.5f);
    }

    // Approximately Gaussian (sum of four uniforms), standard deviation `sigma`.
    float noise(float sigma) {
        float sum = 0.0f;
        for (int i = 0; i < 4; ++i) {
            rng_ = rng_ * 1664525u + 1013904223u;
            sum += static_cast<float>(rng_ >> 8) * (1.0f / 16777216.0f) - 0.5f;
        }
        return sum * 1.7320508f * sigma;  // 4 uniforms: variance 1/3
    }

    Motion motion_;
    uint32_t rng_;
    float t_{0.0f};
    quat::Quat<float> q_;
    // Hanoi, WMM2025 at 2026: north 38.79, east -1.18, down 24.17 uT.
    quat::Vec3<float> fieldNed_{38.79f, -1.18f, 24.17f};
    quat::Vec3<float> bias_{0.004f, -0.003f, 0.002f};  // rad/s
};

}  // namespace imu::fw::qemu
