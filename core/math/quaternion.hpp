#pragma once
// Quaternion helpers on plain Eigen 4-vectors.
// Convention (project-wide): Hamilton product, storage [w x y z], the quaternion rotates
// body-frame vectors into the earth frame: v_earth = q * v_body * conj(q).
// The paper's T(q) (eq. 8) is the transpose, earth to body: v_body = T(q) v_earth.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace imu::quat {

template <typename T>
using Quat = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
Quat<T> identity() {
    return Quat<T>(T(1), T(0), T(0), T(0));
}

template <typename T>
Quat<T> conjugate(const Quat<T>& q) {
    return Quat<T>(q[0], -q[1], -q[2], -q[3]);
}

// Hamilton product a * b.
template <typename T>
Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return Quat<T>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                   a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                   a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                   a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

// Unit quaternion with a non-negative scalar part (q and -q are the same rotation).
template <typename T>
Quat<T> normalized(const Quat<T>& q) {
    const T n = q.norm();
    if (!(n > T(0))) return identity<T>();
    Quat<T> u = q / n;
    if (u[0] < T(0)) u = -u;
    return u;
}

// Body-to-earth rotation matrix R(q): v_earth = R v_body.
template <typename T>
Mat3<T> toRotationMatrix(const Quat<T>& q) {
    const T w = q[0], x = q[1], y = q[2], z = q[3];
    Mat3<T> r;
    r << T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y),
        T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x),
        T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y);
    return r;
}

// The paper's T(q), eq. (8): earth to body, written as in the paper (valid for unit q).
template <typename T>
Mat3<T> paperEarthToBody(const Quat<T>& q) {
    const T q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
    Mat3<T> t;
    t << T(2) * q0 * q0 + T(2) * q1 * q1 - T(1), T(2) * q1 * q2 + T(2) * q0 * q3,
        T(2) * q1 * q3 - T(2) * q0 * q2,  //
        T(2) * q1 * q2 - T(2) * q0 * q3, T(2) * q0 * q0 + T(2) * q2 * q2 - T(1),
        T(2) * q2 * q3 + T(2) * q0 * q1,  //
        T(2) * q1 * q3 + T(2) * q0 * q2, T(2) * q2 * q3 - T(2) * q0 * q1,
        T(2) * q0 * q0 + T(2) * q3 * q3 - T(1);
    return t;
}

template <typename T>
Vec3<T> rotateBodyToEarth(const Quat<T>& q, const Vec3<T>& v) {
    return toRotationMatrix(q) * v;
}

template <typename T>
Vec3<T> rotateEarthToBody(const Quat<T>& q, const Vec3<T>& v) {
    return toRotationMatrix(q).transpose() * v;
}

// Quaternion of a rotation vector (axis * angle, rad), exact for any angle.
template <typename T>
Quat<T> fromRotationVector(const Vec3<T>& rv) {
    const T angle = rv.norm();
    if (angle < T(1e-8)) {
        // Second-order series keeps this exact to rounding for tiny angles.
        return normalized(
            Quat<T>(T(1) - angle * angle / T(8), rv[0] / T(2), rv[1] / T(2), rv[2] / T(2)));
    }
    const T s = std::sin(angle / T(2)) / angle;
    return Quat<T>(std::cos(angle / T(2)), rv[0] * s, rv[1] * s, rv[2] * s);
}

// Rotation vector of a unit quaternion, angle in [0, pi].
template <typename T>
Vec3<T> toRotationVector(const Quat<T>& qIn) {
    const Quat<T> q = normalized(qIn);
    const Vec3<T> v(q[1], q[2], q[3]);
    const T s = v.norm();
    if (s < T(1e-12)) return T(2) * v;
    const T angle = T(2) * std::atan2(s, q[0]);
    return v * (angle / s);
}

// Smallest angle (rad) between two attitudes.
template <typename T>
T angleBetween(const Quat<T>& a, const Quat<T>& b) {
    const T d = std::abs(a.normalized().dot(b.normalized()));
    return T(2) * std::acos(std::min(T(1), d));
}

// Angle (rad) between two directions; atan2 keeps it exact near 0 and pi, where acos is not.
template <typename T>
T angleBetweenVectors(const Vec3<T>& a, const Vec3<T>& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// angleBetweenVectors(a, b) < maxAngle for maxAngle under pi/2, given as sinMaxAngle =
// sin(maxAngle), without a square root or an arctangent (a test in the firmware's 100 Hz loop,
// in soft floating point): |a x b| < sin(maxAngle) |a| |b| on the same side.
template <typename T>
bool withinAngleOfSine(const Vec3<T>& a, const Vec3<T>& b, T sinMaxAngle) {
    return a.dot(b) > T(0) &&
           a.cross(b).squaredNorm() < sinMaxAngle * sinMaxAngle * a.squaredNorm() * b.squaredNorm();
}

template <typename T>
bool withinAngle(const Vec3<T>& a, const Vec3<T>& b, T maxAngle) {
    return withinAngleOfSine(a, b, std::sin(maxAngle));
}

// Quaternion from a body-to-earth rotation matrix (Shepperd's method).
template <typename T>
Quat<T> fromRotationMatrix(const Mat3<T>& r) {
    const T tr = r.trace();
    Quat<T> q;
    if (tr > r(0, 0) && tr > r(1, 1) && tr > r(2, 2)) {
        const T s = std::sqrt(T(1) + tr) * T(2);
        q << s / T(4), (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s;
    } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
        const T s = std::sqrt(T(1) + r(0, 0) - r(1, 1) - r(2, 2)) * T(2);
        q << (r(2, 1) - r(1, 2)) / s, s / T(4), (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s;
    } else if (r(1, 1) > r(2, 2)) {
        const T s = std::sqrt(T(1) + r(1, 1) - r(0, 0) - r(2, 2)) * T(2);
        q << (r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, s / T(4), (r(1, 2) + r(2, 1)) / s;
    } else {
        const T s = std::sqrt(T(1) + r(2, 2) - r(0, 0) - r(1, 1)) * T(2);
        q << (r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, s / T(4);
    }
    return normalized(q);
}

}  // namespace imu::quat
