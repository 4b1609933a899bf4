#pragma once
// Attitude from one accelerometer and one magnetometer sample (TRIAD, gravity first):
// down is exact, north is the horizontal part of the magnetic field (magnetic north).
#include <Eigen/Geometry>
#include <cmath>

#include "math/quaternion.hpp"

namespace imu {

template <typename T>
struct InitialAttitude {
    bool ok{false};
    quat::Quat<T> q{quat::identity<T>()};  // body-to-earth NED
};

// accel: specific force (level reads (0,0,-g)); mag: calibrated field, any unit.
// Without a usable magnetometer (magUsable false, or field parallel to gravity) yaw is zero,
// i.e. body x projected on the horizontal points north.
template <typename T>
InitialAttitude<T> attitudeFromAccelMag(const quat::Vec3<T>& accel, const quat::Vec3<T>& mag,
                                        bool magUsable = true) {
    InitialAttitude<T> out;
    const T an = accel.norm();
    if (!(an > T(1e-3)) || !accel.allFinite()) return out;
    const quat::Vec3<T> down = -accel / an;
    quat::Vec3<T> east = magUsable && mag.allFinite() ? down.cross(mag) : quat::Vec3<T>::Zero();
    if (!(east.norm() > T(1e-6) * (T(1) + mag.norm()))) {
        east = down.cross(quat::Vec3<T>(T(1), T(0), T(0)));
        if (!(east.norm() > T(1e-3))) east = down.cross(quat::Vec3<T>(T(0), T(1), T(0)));
    }
    east.normalize();
    const quat::Vec3<T> north = east.cross(down);
    quat::Mat3<T> bodyToEarth;
    bodyToEarth.row(0) = north.transpose();
    bodyToEarth.row(1) = east.transpose();
    bodyToEarth.row(2) = down.transpose();
    out.q = quat::fromRotationMatrix(bodyToEarth);
    out.ok = true;
    return out;
}

}  // namespace imu
