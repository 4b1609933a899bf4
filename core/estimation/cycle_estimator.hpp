#pragma once
// The EKF as the firmware runs it, once per cycle: the one implementation shared by the firmware
// (firmware/app/attitude_filter.hpp) and the ground station's host EKF (hostekf/host_ekf.hpp), so
// both give the same attitude from the same samples.
//
//   - the EKF works against magnetic north: the reference is the configured field (inclination,
//     strength) when the strength is > 0, else it is learned from the data after initialisation;
//   - the output is turned by the declination to true north;
//   - initialisation (TRIAD) on the first sample with a good accelerometer, dt from the cycle
//     time stamps, each sensor applied only when its reading is good;
//   - a state that became non-finite restarts the filter (initialised again from this sample);
//   - a learned reference is learned again when the magnetometer calibration changes, and (in
//     the EKF itself, EkfParams::magRelearnS) when every reading has contradicted it for 20 s,
//     keeping heading, rate and bias. That used to restart the whole filter, which made yaw and
//     rate jump every few seconds when the magnetometer is not calibrated and the board tumbles.
// Header-only, no heap, no exceptions.
#include <cmath>
#include <cstdint>

#include "estimation/ekf.hpp"

namespace imu {

// One cycle's body-frame readings (FRD), calibrated, with a validity flag each.
template <typename T>
struct CycleSample {
    quat::Vec3<T> gyro{quat::Vec3<T>::Zero()};   // rad/s
    quat::Vec3<T> accel{quat::Vec3<T>::Zero()};  // m/s^2, specific force
    quat::Vec3<T> mag{quat::Vec3<T>::Zero()};    // uT, after the S/B correction
    bool gyroOk{false};
    bool accelOk{false};
    bool magOk{false};
};

// Where the EKF's magnetic reference comes from, and the turn to true north.
template <typename T>
struct MagneticSetup {
    T declinationRad{0};  // east positive: true heading = magnetic + declination
    T inclinationRad{0};  // down positive, used when fieldUt > 0
    T fieldUt{0};         // total field; <= 0: learned from the data
};

struct CycleEstimatorCounters {
    std::uint32_t restarts{0};           // every (re)start, the first one included
    std::uint32_t divergences{0};        // non-finite state
    std::uint32_t referenceRelearns{0};  // learned reference contradicted or recalibrated
};

template <typename T>
class CycleEstimator {
  public:
    using Vec3 = quat::Vec3<T>;
    using Quat = quat::Quat<T>;

    // Noise and gating; applies to the running filter (nothing restarts).
    void setParams(const EkfParams<T>& params) { ekf_.setParams(params); }
    const EkfParams<T>& params() const { return ekf_.params(); }

    // A new inclination or strength restarts the filter; the declination only turns the output.
    void setMagnetic(const MagneticSetup<T>& m) {
        declinationRad_ = m.declinationRad;
        if (m.fieldUt != magnetic_.fieldUt || m.inclinationRad != magnetic_.inclinationRad) {
            magnetic_ = m;
            restart();
        }
        magnetic_.declinationRad = m.declinationRad;
    }
    const MagneticSetup<T>& magnetic() const { return magnetic_; }

    // The magnetometer calibration changed: a reference learned with the old one is learned
    // again (attitude kept).
    void calibrationChanged() {
        if (!ekf_.initialised() || magnetic_.fieldUt > T(0)) return;
        relearnPending_ = true;  // with the next sample's accelerometer
    }

    // Starts over (the next good sample initialises the attitude again).
    void restart() {
        ekf_ = Ekf<T>(ekf_.params());
        if (magnetic_.fieldUt > T(0))
            ekf_.setMagneticReference(Vec3(magnetic_.fieldUt * std::cos(magnetic_.inclinationRad),
                                           T(0),
                                           magnetic_.fieldUt * std::sin(magnetic_.inclinationRad)));
        hasTime_ = false;
        relearnPending_ = false;
        ++counters_.restarts;
    }

    // One cycle at nowUs (the cycle's time stamp, microseconds).
    void update(const CycleSample<T>& s, std::uint64_t nowUs) {
        if (!ekf_.initialised()) {
            initialiseFrom(s, nowUs);
            return;
        }
        if (ekf_.checkInitialisation(s.accel, s.accelOk, s.mag, s.magOk)) {
            lastUs_ = nowUs;
            hasTime_ = true;
            return;
        }
        const T dt = hasTime_ ? static_cast<T>(nowUs - lastUs_) * T(1e-6) : T(0);
        lastUs_ = nowUs;
        hasTime_ = true;
        const std::uint32_t relearnsBefore = ekf_.status().counters.referenceRelearns;
        ekf_.cycle(dt, s.gyro, s.gyroOk, s.accel, s.accelOk, s.mag, s.magOk);
        if (!ekf_.state().x.allFinite()) {
            ++counters_.divergences;
            restart();
            initialiseFrom(s, nowUs);
            return;
        }
        if (magnetic_.fieldUt <= T(0) && relearnPending_) {
            ekf_.relearnMagneticReference();
            relearnPending_ = false;
        }
        counters_.referenceRelearns += ekf_.status().counters.referenceRelearns - relearnsBefore;
    }

    bool initialised() const { return ekf_.initialised(); }
    // Body-to-NED, true north (identity before initialisation).
    Quat attitude() const {
        const T h = declinationRad_ / T(2);
        return quat::multiply(Quat(std::cos(h), T(0), T(0), std::sin(h)), ekf_.attitude());
    }
    Vec3 rate() const { return ekf_.rate(); }
    Vec3 gyroBias() const { return ekf_.gyroBias(); }
    const Ekf<T>& ekf() const { return ekf_; }
    const CycleEstimatorCounters& counters() const { return counters_; }

  private:
    void initialiseFrom(const CycleSample<T>& s, std::uint64_t nowUs) {
        if (s.accelOk && ekf_.initialise(s.accel, s.mag, s.magOk)) {
            lastUs_ = nowUs;
            hasTime_ = true;
        }
    }

    Ekf<T> ekf_{};
    MagneticSetup<T> magnetic_{T(0), T(0),
                               T(-1)};  // never equal to a real setup: first set restarts
    T declinationRad_{0};
    std::uint64_t lastUs_{0};
    bool hasTime_{false};
    bool relearnPending_{false};
    CycleEstimatorCounters counters_{};
};

}  // namespace imu
