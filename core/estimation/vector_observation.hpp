#pragma once
// Helpers shared by the Madgwick and Mahony baselines: the quaternion Jacobian of the
// earth-to-body rotation R(q)^T v, the field seen by the data, time-step sanitising.
#include <Eigen/Geometry>
#include <cmath>

#include "math/quaternion.hpp"

namespace imu::observe {

template <typename T>
using Mat34 = Eigen::Matrix<T, 3, 4>;

// d (R(q)^T v) / d q, 3x4, columns w x y z: the slope of quat::rotateEarthToBody, with R(q)
// as math/quaternion.hpp writes it (diagonal 1 - 2 (y^2 + z^2)). Not the EKF's
// ekf::paperEarthToBodyJacobian, which differentiates the paper's form of T(q).
template <typename T>
Mat34<T> rotateEarthToBodyJacobian(const quat::Quat<T>& q, const quat::Vec3<T>& v) {
    const T w = T(2) * q[0], x = T(2) * q[1], y = T(2) * q[2], z = T(2) * q[3];
    const T v0 = v[0], v1 = v[1], v2 = v[2];
    Mat34<T> j;
    j << z * v1 - y * v2, y * v1 + z * v2, T(-2) * y * v0 + x * v1 - w * v2,
        T(-2) * z * v0 + w * v1 + x * v2,  //
        -z * v0 + x * v2, y * v0 - T(2) * x * v1 + w * v2, x * v0 + z * v2,
        -w * v0 - T(2) * z * v1 + y * v2,  //
        y * v0 - x * v1, z * v0 - w * v1 - T(2) * x * v2, w * v0 + z * v1 - T(2) * y * v2,
        x * v0 + y * v1;
    return j;
}

// The horizontal/vertical earth field seen by the data: h = R m, b = (|h_xy|, 0, h_z).
template <typename T>
quat::Vec3<T> fieldFromData(const quat::Quat<T>& q, const quat::Vec3<T>& magBody) {
    const quat::Vec3<T> h = quat::rotateBodyToEarth(q, magBody);
    return quat::Vec3<T>(std::sqrt(h[0] * h[0] + h[1] * h[1]), T(0), h[2]);
}

// Sanitised time step: 0 for non-finite or negative dt, clamped to maxDt.
template <typename T>
T usableDt(T dt, T maxDt) {
    if (!std::isfinite(dt) || dt < T(0)) return T(0);
    return dt > maxDt ? maxDt : dt;
}

template <typename T>
bool usableVector(const quat::Vec3<T>& v) {
    return v.allFinite() && v.norm() > T(0);
}

}  // namespace imu::observe
