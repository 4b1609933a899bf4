#pragma once
// Aerospace Euler angles, Z-Y-X order: yaw psi about earth down, then pitch theta, then roll phi.
// R(q) = Rz(yaw) * Ry(pitch) * Rx(roll), body-to-earth. All angles in radians.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/asin.hpp"
#include "math/quaternion.hpp"

namespace imu {

template <typename T>
struct Euler {
    T roll{0};   // phi, rad
    T pitch{0};  // theta, rad, in [-pi/2, pi/2]
    T yaw{0};    // psi, rad, in (-pi, pi]
};

namespace quat {

template <typename T>
Quat<T> fromEuler(T roll, T pitch, T yaw) {
    const T cr = std::cos(roll / T(2)), sr = std::sin(roll / T(2));
    const T cp = std::cos(pitch / T(2)), sp = std::sin(pitch / T(2));
    const T cy = std::cos(yaw / T(2)), sy = std::sin(yaw / T(2));
    return Quat<T>(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                   cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy);
}

template <typename T>
Quat<T> fromEuler(const Euler<T>& e) {
    return fromEuler(e.roll, e.pitch, e.yaw);
}

// Near pitch = +-90 deg roll and yaw are not separable; the sum (or difference) is kept in yaw
// and roll is set to zero, so the returned angles still reproduce the attitude.
template <typename T>
Euler<T> toEuler(const Quat<T>& qIn) {
    const Quat<T> q = qIn.normalized();
    const T w = q[0], x = q[1], y = q[2], z = q[3];
    const T sinPitch = T(2) * (w * y - x * z);
    Euler<T> e;
    if (std::abs(sinPitch) >= T(1) - T(1e-7)) {
        e.pitch = std::copysign(std::numbers::pi_v<T> / T(2), sinPitch);
        e.roll = T(0);
        // R(0,1) and R(1,1) carry yaw -/+ roll at the singularity.
        const Mat3<T> r = toRotationMatrix(q);
        e.yaw = std::atan2(-r(0, 1), r(1, 1));
        return e;
    }
    e.roll = std::atan2(T(2) * (w * x + y * z), T(1) - T(2) * (x * x + y * y));
    e.pitch = asinViaAtan2(sinPitch);
    e.yaw = std::atan2(T(2) * (w * z + x * y), T(1) - T(2) * (y * y + z * z));
    return e;
}

}  // namespace quat

// Paper eq. (7): Euler angle rates from body rates (singular at pitch = +-90 deg).
template <typename T>
quat::Vec3<T> eulerRates(const Euler<T>& e, const quat::Vec3<T>& bodyRate) {
    const T sr = std::sin(e.roll), cr = std::cos(e.roll);
    const T tp = std::tan(e.pitch), cp = std::cos(e.pitch);
    quat::Mat3<T> m;
    m << T(1), sr * tp, cr * tp, T(0), cr, -sr, T(0), sr / cp, cr / cp;
    return m * bodyRate;
}

// Wraps an angle into (-pi, pi].
template <typename T>
T wrapPi(T a) {
    const T twoPi = T(2) * std::numbers::pi_v<T>;
    a = std::fmod(a + std::numbers::pi_v<T>, twoPi);
    if (a <= T(0)) a += twoPi;
    return a - std::numbers::pi_v<T>;
}

}  // namespace imu
