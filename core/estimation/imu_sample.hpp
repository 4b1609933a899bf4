#pragma once
// One time-stamped set of calibrated sensor readings in the body frame (FRD), SI units.
#include "math/quaternion.hpp"

namespace imu {

template <typename T>
struct ImuSample {
    T t{0};                                      // s
    quat::Vec3<T> gyro{quat::Vec3<T>::Zero()};   // rad/s, body FRD
    quat::Vec3<T> accel{quat::Vec3<T>::Zero()};  // m/s^2, specific force, body FRD
    quat::Vec3<T> mag{quat::Vec3<T>::Zero()};    // uT, body FRD, calibrated (paper eq. 1)
    bool gyroValid{true};
    bool accelValid{true};
    bool magValid{true};  // false: no new sample or overflow
};

// Standard gravity, m/s^2.
template <typename T>
constexpr T kGravity = T(9.80665);

}  // namespace imu
