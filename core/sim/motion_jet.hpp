#pragma once
// Building blocks for the analytic truth profiles: a scalar with its first and second time
// derivatives (a "jet"), exact arithmetic on jets, smooth windows and moves, and the conversion of
// Euler-angle jets to attitude, body rate and body angular acceleration. Every profile built from
// these has derivatives that are exact to rounding (no finite differences).
//   Jet x = hannBurst(t, t0, T) * sinWave(t, t0, f);   // x.v, x.d = dx/dt, x.dd = d2x/dt2
#include <cmath>

#include "math/euler.hpp"
#include "math/quaternion.hpp"

namespace imu::sim {

struct Jet {
    double v = 0, d = 0, dd = 0;
};

inline Jet operator+(const Jet& a, const Jet& b) {
    return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
inline Jet operator-(const Jet& a, const Jet& b) {
    return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
inline Jet& operator+=(Jet& a, const Jet& b) {
    return a = a + b;
}
inline Jet operator*(double k, const Jet& a) {
    return {k * a.v, k * a.d, k * a.dd};
}
// Product rule up to the second derivative.
inline Jet operator*(const Jet& a, const Jet& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd};
}
inline Jet sin(const Jet& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return {s, c * a.d, c * a.dd - s * a.d * a.d};
}
inline Jet cos(const Jet& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return {c, -s * a.d, -s * a.dd - c * a.d * a.d};
}

constexpr double kJetPi = 3.14159265358979323846;

// sin(2 pi f (t - t0) + phase).
inline Jet sinWave(double t, double t0, double f, double phase = 0) {
    const double w = 2 * kJetPi * f;
    return sin(Jet{w * (t - t0) + phase, w, 0});
}

// A Hann window on [t0, t0 + T): sin^2(pi (t - t0) / T); zero with zero slope outside.
inline Jet hannBurst(double t, double t0, double T) {
    if (t < t0 || t >= t0 + T) return {};
    const double k = kJetPi / T, x = k * (t - t0);
    const double s = std::sin(x), c = std::cos(x);
    return {s * s, 2 * s * c * k, 2 * (c * c - s * s) * k * k};
}

// A smoother window on [t0, t0 + T): sin^4(pi (t - t0) / T). Value, slope and curvature are zero
// at both ends, so a burst windowed by it has a continuous second derivative (acceleration, angular
// acceleration) whatever its phase there.
inline Jet smoothBurst(double t, double t0, double T) {
    if (t < t0 || t >= t0 + T) return {};
    const double k = kJetPi / T, x = k * (t - t0);
    const double s = std::sin(x), c = std::cos(x);
    return {s * s * s * s, 4 * s * s * s * c * k, 4 * k * k * (3 * s * s * c * c - s * s * s * s)};
}

// A smooth step S(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7 of u in [0, ramp), x = u / ramp, as a jet in
// u: 0 at x = 0, 1 at x = 1, and its first three derivatives are 0 at both ends. A flat-top
// acceleration made of it has a continuous jerk and snap, so an attitude that follows the
// acceleration (drive's pitch) has a continuous angular acceleration and its derivative.
inline Jet smootherStep(double u, double ramp) {
    const double x = u / ramp, x2 = x * x, y = 1 - x;
    return {x2 * x2 * (35 - 84 * x + 70 * x2 - 20 * x2 * x), 140 * x2 * x * y * y * y / ramp,
            420 * x2 * y * y * (1 - 2 * x) / (ramp * ramp)};
}

// A flat-top window: smooth-step ramp up over [t0, t0 + ramp), 1, ramp down over
// [t1 - ramp, t1), 0 outside. Requires t1 - t0 >= 2 ramp.
inline Jet flatTop(double t, double t0, double t1, double ramp) {
    if (t < t0 || t >= t1) return {};
    if (t < t0 + ramp) return smootherStep(t - t0, ramp);
    if (t >= t1 - ramp) {
        const Jet r = smootherStep(t1 - t, ramp);  // mirrored in time
        return {r.v, -r.d, r.dd};
    }
    return {1, 0, 0};
}

// The position jet whose acceleration is flatTop(t, t0, t1, ramp) (unit plateau), starting at rest
// at 0: {position, velocity, acceleration}. After t1 it coasts at the final speed t1 - t0 - ramp.
// Requires t1 - t0 >= 2 ramp.
inline Jet flatTopDoubleIntegral(double t, double t0, double t1, double ramp) {
    if (t < t0) return {};
    const double T = t1 - t0, speed = T - ramp;
    // The ramp-up from its start: velocity G1(u) = int S, position G2(u) = int G1.
    auto g1 = [ramp](double u) {
        const double x = u / ramp, x5 = x * x * x * x * x;
        return ramp * x5 * (7 - 14 * x + 10 * x * x - 2.5 * x * x * x);
    };
    auto g2 = [ramp](double u) {
        const double x = u / ramp, x6 = x * x * x * x * x * x;
        return ramp * ramp * x6 * (7.0 / 6 - 2 * x + 1.25 * x * x - 5.0 / 18 * x * x * x);
    };
    const double tau = t - t0;
    if (tau < ramp) return {g2(tau), g1(tau), smootherStep(tau, ramp).v};
    const double midEnd = T - ramp;
    if (tau < midEnd) {
        const double x = tau - ramp;
        return {g2(ramp) + g1(ramp) * x + 0.5 * x * x, g1(ramp) + x, 1};
    }
    const double xm = midEnd - ramp;
    const double posMidEnd = g2(ramp) + g1(ramp) * xm + 0.5 * xm * xm;
    // The ramp-down mirrors the ramp-up in time: velocity speed - G1(T - tau); position from the
    // end, p(T) - speed (T - tau) + G2(T - tau), with p(T) = p(T - ramp) + speed ramp - G2(ramp).
    const double posEnd = posMidEnd + speed * ramp - g2(ramp);
    if (tau < T) {
        const double u = T - tau;
        return {posEnd - speed * u + g2(u), speed - g1(u), smootherStep(u, ramp).v};
    }
    return {posEnd + speed * (tau - T), speed, 0};
}

// A short smooth knock of peak |acceleration| `peakAccel` lasting T: x = D sin^4(pi (t - t0) / T),
// D = peakAccel / (4 (pi/T)^2). Position, velocity and acceleration are zero at both ends.
inline Jet tapPulse(double t, double t0, double T, double peakAccel) {
    const double k = kJetPi / T;
    return (peakAccel / (4 * k * k)) * smoothBurst(t, t0, T);
}

// A vector of jets (a position and its derivatives, NED).
struct Jet3 {
    Jet x, y, z;
    quat::Vec3<double> value() const { return {x.v, y.v, z.v}; }
    quat::Vec3<double> rate() const { return {x.d, y.d, z.d}; }
    quat::Vec3<double> accel() const { return {x.dd, y.dd, z.dd}; }
};
inline Jet3& operator+=(Jet3& a, const Jet3& b) {
    a.x += b.x;
    a.y += b.y;
    a.z += b.z;
    return a;
}
// A scalar jet along a fixed direction.
inline Jet3 along(const quat::Vec3<double>& dir, const Jet& s) {
    return {dir[0] * s, dir[1] * s, dir[2] * s};
}

// Attitude, body rate and body angular acceleration from Z-Y-X Euler angle jets (roll, pitch,
// yaw). Body rate = inverse of eq. 7 (never singular); its derivative by the product rule.
struct EulerKinematics {
    quat::Quat<double> attitude;
    quat::Vec3<double> bodyRate;
    quat::Vec3<double> bodyAngularAccel;
};

inline EulerKinematics eulerKinematics(const Jet& roll, const Jet& pitch, const Jet& yaw) {
    const double sr = std::sin(roll.v), cr = std::cos(roll.v);
    const double sp = std::sin(pitch.v), cp = std::cos(pitch.v);
    const double rd = roll.d, pd = pitch.d, yd = yaw.d;
    EulerKinematics k;
    k.attitude = quat::normalized(quat::fromEuler(roll.v, pitch.v, yaw.v));
    k.bodyRate = quat::Vec3<double>(rd - yd * sp, pd * cr + yd * cp * sr, -pd * sr + yd * cp * cr);
    k.bodyAngularAccel = quat::Vec3<double>(
        roll.dd - yaw.dd * sp - yd * cp * pd,
        pitch.dd * cr - pd * sr * rd + yaw.dd * cp * sr - yd * sp * pd * sr + yd * cp * cr * rd,
        -pitch.dd * sr - pd * cr * rd + yaw.dd * cp * cr - yd * sp * pd * cr - yd * cp * sr * rd);
    return k;
}

}  // namespace imu::sim
