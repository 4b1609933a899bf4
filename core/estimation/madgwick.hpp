#pragma once
// Madgwick's MARG orientation filter (S. Madgwick, "An efficient orientation filter for
// inertial and inertial/magnetic sensor arrays", 2010): gradient descent step of size beta on
// the accelerometer and magnetometer alignment errors, fused with the gyro rate, plus the
// report's gyro bias drift compensation (zeta). Written in the project's conventions:
// body-to-earth quaternion, earth NED, body FRD; the normalised specific force points up,
// i.e. to (0,0,-1) in NED.
#include <cmath>

#include "estimation/attitude_init.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/vector_observation.hpp"
#include "math/euler.hpp"

namespace imu {

template <typename T>
struct MadgwickParams {
    // Gradient step gain, rad/s. Madgwick's value for 2.7 deg/s gyro error: sqrt(3/4) * 0.047.
    T beta{T(0.041)};
    // Gyro bias drift gain, rad/s^2 (0 disables the bias estimate).
    T zeta{T(0.015)};
    // Largest dt integrated in one step, s.
    T maxDt{T(0.5)};
};

template <typename T>
class Madgwick {
  public:
    using Vec3 = quat::Vec3<T>;
    using Quat = quat::Quat<T>;

    explicit Madgwick(const MadgwickParams<T>& params = MadgwickParams<T>{}) : params_(params) {}

    // Fixed earth field (NED, any unit); without it b = (|h_xy|, 0, h_z) from the data.
    void setMagneticReference(const Vec3& magNed) {
        if (observe::usableVector(magNed)) {
            reference_ = magNed;
            hasReference_ = true;
        }
    }

    void initialise(const Quat& q) {
        q_ = q.normalized();
        initialised_ = true;
    }
    bool initialised() const { return initialised_; }

    // One fused step over dt seconds. Sensors not flagged valid or not finite are left out.
    void update(const Vec3& gyro, const Vec3& accel, bool accelValid, const Vec3& mag,
                bool magValid, T dt) {
        dt = observe::usableDt(dt, params_.maxDt);
        Vec3 w = gyro.allFinite() ? Vec3(gyro - bias_) : Vec3(Vec3::Zero());
        Quat qdot = T(0.5) * quat::multiply(q_, Quat(T(0), w[0], w[1], w[2]));
        if (accelValid && observe::usableVector(accel)) {
            const Vec3 a = accel.normalized();
            const Vec3 up(T(0), T(0), T(-1));
            Quat grad = observe::rotateEarthToBodyJacobian(q_, up).transpose() *
                        (quat::rotateEarthToBody(q_, up) - a);
            if (magValid && observe::usableVector(mag)) {
                const Vec3 m = mag.normalized();
                const Vec3 b = hasReference_ ? Vec3(reference_.normalized())
                                             : Vec3(observe::fieldFromData(q_, m));
                grad += observe::rotateEarthToBodyJacobian(q_, b).transpose() *
                        (quat::rotateEarthToBody(q_, b) - m);
            }
            const T n = grad.norm();
            if (n > T(0)) {
                grad /= n;
                if (params_.zeta > T(0)) {
                    const Quat we = T(2) * quat::multiply(quat::conjugate(q_), grad);
                    bias_ += params_.zeta * dt * Vec3(we[1], we[2], we[3]);
                }
                qdot -= params_.beta * grad;
            }
        }
        q_ = (q_ + qdot * dt).normalized();
    }

    // Initialises from the first usable sample, then steps by the time stamp difference.
    void step(const ImuSample<T>& s) {
        if (!initialised_) {
            const InitialAttitude<T> init =
                attitudeFromAccelMag<T>(s.accel, s.mag, s.magValid && s.mag.allFinite());
            if (s.accelValid && init.ok) {
                initialise(alignToReference(init.q, s));
                lastTime_ = s.t;
            }
            return;
        }
        T dt = std::isfinite(s.t) ? s.t - lastTime_ : T(0);
        if (std::isfinite(s.t)) lastTime_ = s.t;
        update(s.gyroValid ? s.gyro : Vec3::Zero(), s.accel, s.accelValid, s.mag, s.magValid, dt);
    }

    Quat attitude() const { return quat::normalized(q_); }
    Euler<T> euler() const { return quat::toEuler(attitude()); }
    Vec3 gyroBias() const { return bias_; }

  private:
    Quat alignToReference(const Quat& q, const ImuSample<T>& s) const {
        if (!hasReference_ || !s.magValid || !observe::usableVector(s.mag)) return q;
        const Vec3 m = quat::rotateBodyToEarth(q, s.mag);
        const T turn = std::atan2(reference_[1], reference_[0]) - std::atan2(m[1], m[0]);
        return quat::multiply(Quat(std::cos(turn / T(2)), T(0), T(0), std::sin(turn / T(2))), q);
    }

    MadgwickParams<T> params_;
    Quat q_{quat::identity<T>()};
    Vec3 bias_{Vec3::Zero()};
    Vec3 reference_{Vec3::Zero()};
    bool hasReference_{false};
    bool initialised_{false};
    T lastTime_{0};
};

}  // namespace imu
