#pragma once
// Earth-frame conversions. Inside the project the earth frame is NED and the body frame FRD.
// At the edges ENU is offered the way ROS (REP-103) and MAVROS use it: earth ENU with body FLU,
// q_enu_flu = q_enu_from_ned * q_ned_frd * q_frd_from_flu.
#include "math/quaternion.hpp"

namespace imu {

enum class EarthFrame { Ned, Enu };

namespace frames {

template <typename T>
quat::Quat<T> enuFromNed() {
    const T h = T(1) / std::sqrt(T(2));
    return quat::Quat<T>(T(0), h, h, T(0));  // 180 deg about (1,1,0)/sqrt(2)
}

template <typename T>
quat::Quat<T> frdFromFlu() {
    return quat::Quat<T>(T(0), T(1), T(0), T(0));  // 180 deg about body x
}

template <typename T>
quat::Quat<T> nedFrdToEnuFlu(const quat::Quat<T>& qNed) {
    return quat::normalized(
        quat::multiply(quat::multiply(enuFromNed<T>(), qNed), frdFromFlu<T>()));
}

template <typename T>
quat::Quat<T> toFrame(const quat::Quat<T>& qNed, EarthFrame frame) {
    return frame == EarthFrame::Ned ? quat::normalized(qNed) : nedFrdToEnuFlu(qNed);
}

template <typename T>
quat::Vec3<T> nedToEnu(const quat::Vec3<T>& v) {
    return quat::Vec3<T>(v[1], v[0], -v[2]);
}

}  // namespace frames
}  // namespace imu
