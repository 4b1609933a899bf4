#pragma once
// Mahony's explicit complementary filter (R. Mahony, T. Hamel, J.-M. Pflimlin, "Nonlinear
// complementary filters on the special orthogonal group", IEEE TAC 2008), quaternion form with
// accelerometer and magnetometer directions:
//   w_mes = sum_i v_i x v_hat_i,  b_dot = -Ki w_mes,  q_dot = 1/2 q * (w_gyro - b + Kp w_mes).
// Conventions: body-to-earth quaternion, earth NED, body FRD; the normalised specific force
// points up, (0,0,-1) in NED.
#include <cmath>

#include "estimation/attitude_init.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/vector_observation.hpp"
#include "math/euler.hpp"

namespace imu {

template <typename T>
struct MahonyParams {
    // Proportional gain, rad/s (crossover of the complementary filter).
    T kp{T(1.0)};
    // Integral gain for the gyro bias, rad/s^2 (0 disables the bias estimate).
    T ki{T(0.05)};
    // Weight of the magnetometer direction relative to the accelerometer's, unitless.
    T magWeight{T(1.0)};
    // Largest dt integrated in one step, s.
    T maxDt{T(0.5)};
};

template <typename T>
class Mahony {
  public:
    using Vec3 = quat::Vec3<T>;
    using Quat = quat::Quat<T>;

    explicit Mahony(const MahonyParams<T>& params = MahonyParams<T>{}) : params_(params) {}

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

    void update(const Vec3& gyro, const Vec3& accel, bool accelValid, const Vec3& mag,
                bool magValid, T dt) {
        dt = observe::usableDt(dt, params_.maxDt);
        Vec3 correction = Vec3::Zero();
        if (accelValid && observe::usableVector(accel)) {
            const Vec3 up(T(0), T(0), T(-1));
            correction += accel.normalized().cross(quat::rotateEarthToBody(q_, up));
        }
        if (magValid && observe::usableVector(mag)) {
            const Vec3 m = mag.normalized();
            const Vec3 b =
                hasReference_ ? Vec3(reference_.normalized()) : Vec3(observe::fieldFromData(q_, m));
            correction += params_.magWeight * m.cross(quat::rotateEarthToBody(q_, b));
        }
        if (params_.ki > T(0)) bias_ -= params_.ki * correction * dt;
        const Vec3 w =
            (gyro.allFinite() ? gyro : Vec3(Vec3::Zero())) - bias_ + params_.kp * correction;
        const Quat qdot = T(0.5) * quat::multiply(q_, Quat(T(0), w[0], w[1], w[2]));
        q_ = (q_ + qdot * dt).normalized();
    }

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

    MahonyParams<T> params_;
    Quat q_{quat::identity<T>()};
    Vec3 bias_{Vec3::Zero()};
    Vec3 reference_{Vec3::Zero()};
    bool hasReference_{false};
    bool initialised_{false};
    T lastTime_{0};
};

}  // namespace imu
