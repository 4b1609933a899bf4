#pragma once
// Tilt and heading of a body-to-NED attitude, degrees, for tests that check how an estimate
// comes back to level and north.
#include <algorithm>
#include <cmath>

#include "math/quaternion.hpp"
#include "math/units.hpp"

namespace imu::testing_support {

// Angle between the body's down axis and the earth's down axis.
inline double tiltDeg(const imu::quat::Quat<float>& q) {
    using V = imu::quat::Vec3<float>;
    const V down = imu::quat::rotateBodyToEarth(q, V(0, 0, 1));
    return imu::units::radToDeg(std::acos(std::clamp(double(down[2]), -1.0, 1.0)));
}

// Direction of the body's forward axis about the earth vertical, east of north.
inline double headingDeg(const imu::quat::Quat<float>& q) {
    using V = imu::quat::Vec3<float>;
    const V x = imu::quat::rotateBodyToEarth(q, V(1, 0, 0));
    return imu::units::radToDeg(std::atan2(double(x[1]), double(x[0])));
}

}  // namespace imu::testing_support
