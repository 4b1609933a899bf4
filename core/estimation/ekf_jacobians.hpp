#pragma once
// Derivation of the 10-state EKF models, kept apart from the runtime update (tested against
// numerical differentiation in tests/estimation/test_ekf_jacobians.cpp).
//
// State x = [q0 q1 q2 q3, wx wy wz, bx by bz]: Hamilton quaternion body-to-earth (NED/FRD),
// body rate (rad/s), gyro bias (rad/s).
// Process:  q+ = q * exp(w dt / 2), w+ = w, b+ = b  (random walks on w and b).
// Measures: gyro z = w + b;  accel z = T(q) [0 0 -g];  mag z = T(q) m_earth,
// with T(q) the paper's earth-to-body matrix (eq. 8).
#include <Eigen/Core>
#include <cmath>

#include "math/quaternion.hpp"

namespace imu::ekf {

constexpr int kStateSize = 10;
constexpr int kQ = 0;  // quaternion block start
constexpr int kW = 4;  // body rate block start
constexpr int kB = 7;  // gyro bias block start

template <typename T>
using StateVector = Eigen::Matrix<T, kStateSize, 1>;
template <typename T>
using StateMatrix = Eigen::Matrix<T, kStateSize, kStateSize>;
template <typename T>
using Mat4 = Eigen::Matrix<T, 4, 4>;
template <typename T>
using Mat43 = Eigen::Matrix<T, 4, 3>;
template <typename T>
using Mat34 = Eigen::Matrix<T, 3, 4>;

// M_L(p) q = p * q (left multiplication by p).
template <typename T>
Mat4<T> leftProductMatrix(const quat::Quat<T>& p) {
    Mat4<T> m;
    m << p[0], -p[1], -p[2], -p[3],  //
        p[1], p[0], -p[3], p[2],     //
        p[2], p[3], p[0], -p[1],     //
        p[3], -p[2], p[1], p[0];
    return m;
}

// M_R(p) q = q * p (right multiplication by p).
template <typename T>
Mat4<T> rightProductMatrix(const quat::Quat<T>& p) {
    Mat4<T> m;
    m << p[0], -p[1], -p[2], -p[3],  //
        p[1], p[0], p[3], -p[2],     //
        p[2], -p[3], p[0], p[1],     //
        p[3], p[2], -p[1], p[0];
    return m;
}

// The quaternion step delta = exp(w dt / 2) = [cos(r dt/2), s(r) w], s(r) = sin(r dt/2) / r,
// and its derivative d delta / d w (4x3).
template <typename T>
struct RotationStep {
    quat::Quat<T> delta;
    Mat43<T> dDeltaDw;
};

template <typename T>
RotationStep<T> rotationStep(const quat::Vec3<T>& w, T dt) {
    const T r = w.norm();
    const T x = r * dt / T(2);
    const T halfDt = dt / T(2);
    T s;  // sin(x) / r
    T c;  // (ds/dr) / r, so that ds/dw = c w^T
    if (x < T(0.1)) {
        // Series: avoids 0/0 and the cancellation in cos(x) - sin(x)/x.
        const T x2 = x * x;
        s = halfDt * (T(1) - x2 / T(6) + x2 * x2 / T(120));
        c = dt * dt * dt / T(8) * (T(-1) / T(3) + x2 / T(30) - x2 * x2 / T(840));
    } else {
        s = std::sin(x) / r;
        c = (halfDt * std::cos(x) - s) / (r * r);
    }
    RotationStep<T> out;
    out.delta << std::cos(x), s * w[0], s * w[1], s * w[2];
    out.dDeltaDw.row(0) = -halfDt * s * w.transpose();
    out.dDeltaDw.template bottomRows<3>() = s * quat::Mat3<T>::Identity() + c * (w * w.transpose());
    return out;
}

// The non-trivial blocks of Phi = df/dx: Phi = [[A B 0], [0 I 0], [0 0 I]].
template <typename T>
struct TransitionBlocks {
    Mat4<T> dqdq;   // A = M_R(delta)
    Mat43<T> dqdw;  // B = M_L(q) d delta / d w
};

template <typename T>
TransitionBlocks<T> transitionBlocks(const quat::Quat<T>& q, const RotationStep<T>& step) {
    return {rightProductMatrix(step.delta), leftProductMatrix(q) * step.dDeltaDw};
}

// Process model f(x) for one step of dt seconds.
template <typename T>
StateVector<T> processModel(const StateVector<T>& x, T dt) {
    StateVector<T> out = x;
    const quat::Quat<T> q = x.template segment<4>(kQ);
    const RotationStep<T> step = rotationStep<T>(x.template segment<3>(kW), dt);
    out.template segment<4>(kQ) = rightProductMatrix(step.delta) * q;
    return out;
}

// Dense Phi, for tests and reference; the runtime uses the blocks.
template <typename T>
StateMatrix<T> transitionMatrix(const StateVector<T>& x, T dt) {
    const quat::Quat<T> q = x.template segment<4>(kQ);
    const TransitionBlocks<T> blocks =
        transitionBlocks(q, rotationStep<T>(x.template segment<3>(kW), dt));
    StateMatrix<T> phi = StateMatrix<T>::Identity();
    phi.template block<4, 4>(kQ, kQ) = blocks.dqdq;
    phi.template block<4, 3>(kQ, kW) = blocks.dqdw;
    return phi;
}

// T(q) v with the paper's eq. (8) (earth to body).
template <typename T>
quat::Vec3<T> earthToBody(const quat::Quat<T>& q, const quat::Vec3<T>& v) {
    return quat::paperEarthToBody(q) * v;
}

// d (T(q) v) / d q, 3x4, columns q0..q3, with T(q) as the paper writes it (eq. 8,
// quat::paperEarthToBody: diagonal 2 q0^2 + 2 qi^2 - 1). Equal to the rotation's on the unit
// sphere, not off it, so the slope along q differs from observe::rotateEarthToBodyJacobian's.
template <typename T>
Mat34<T> paperEarthToBodyJacobian(const quat::Quat<T>& q, const quat::Vec3<T>& v) {
    const T q0 = T(2) * q[0], q1 = T(2) * q[1], q2 = T(2) * q[2], q3 = T(2) * q[3];
    const T v0 = v[0], v1 = v[1], v2 = v[2];
    Mat34<T> j;
    j << T(2) * q0 * v0 + q3 * v1 - q2 * v2, T(2) * q1 * v0 + q2 * v1 + q3 * v2, q1 * v1 - q0 * v2,
        q0 * v1 + q1 * v2,  //
        -q3 * v0 + T(2) * q0 * v1 + q1 * v2, q2 * v0 + q0 * v2, q1 * v0 + T(2) * q2 * v1 + q3 * v2,
        -q0 * v0 + q2 * v2,  //
        q2 * v0 - q1 * v1 + T(2) * q0 * v2, q3 * v0 - q0 * v1, q0 * v0 + q3 * v1,
        q1 * v0 + q2 * v1 + T(2) * q3 * v2;
    return j;
}

// Measurement models h(x) (the gyro's Jacobian is [0 | I | I]).
template <typename T>
quat::Vec3<T> gyroModel(const StateVector<T>& x) {
    return x.template segment<3>(kW) + x.template segment<3>(kB);
}

template <typename T>
quat::Vec3<T> accelModel(const StateVector<T>& x, T gravity) {
    return earthToBody<T>(x.template segment<4>(kQ), quat::Vec3<T>(T(0), T(0), -gravity));
}

template <typename T>
quat::Vec3<T> magModel(const StateVector<T>& x, const quat::Vec3<T>& magEarth) {
    return earthToBody<T>(x.template segment<4>(kQ), magEarth);
}

// Dense 3x10 Jacobians, for tests; the runtime keeps only the non-zero 3x4 block.
template <typename T>
Eigen::Matrix<T, 3, kStateSize> gyroJacobian() {
    Eigen::Matrix<T, 3, kStateSize> h = Eigen::Matrix<T, 3, kStateSize>::Zero();
    h.template block<3, 3>(0, kW).setIdentity();
    h.template block<3, 3>(0, kB).setIdentity();
    return h;
}

template <typename T>
Eigen::Matrix<T, 3, kStateSize> vectorJacobian(const StateVector<T>& x,
                                               const quat::Vec3<T>& earthVector) {
    Eigen::Matrix<T, 3, kStateSize> h = Eigen::Matrix<T, 3, kStateSize>::Zero();
    h.template block<3, 4>(0, kQ) =
        paperEarthToBodyJacobian<T>(x.template segment<4>(kQ), earthVector);
    return h;
}

}  // namespace imu::ekf
