#pragma once
// The core EKF in float, fed once per cycle, with the firmware's view of the magnetic reference:
// the EKF works against magnetic north (reference from MAG_INC/MAG_F when MAG_F > 0, else from
// the data at start) and the output is turned by MAG_DEC to true north.
#include <cmath>
#include <cstdint>

#include "app/params.hpp"
#include "app/sensor_frontend.hpp"
#include "estimation/ekf.hpp"

namespace imu::fw::app {

class AttitudeFilter {
  public:
    void configure(const Parameters& p) {
        EkfParams<float> e;
        e.gyroNoise = p.get(Param::EkfGyrNse);
        e.accelNoise = p.get(Param::EkfAccNse);
        e.magNoise = p.get(Param::EkfMagNse);
        e.rateRandomWalk = p.get(Param::EkfRateRw);
        e.biasRandomWalk = p.get(Param::EkfBiasRw);
        e.accelRejectThreshold = p.get(Param::EkfAccRej);
        ekf_.setParams(e);
        constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
        declinationRad_ = p.get(Param::MagDec) * kDegToRad;
        const float f = p.get(Param::MagF), inc = p.get(Param::MagInc) * kDegToRad;
        if (f != fieldUt_ || inc != inclinationRad_) {
            fieldUt_ = f;
            inclinationRad_ = inc;
            restart();
        }
    }

    // Starts over (the next sample initialises the attitude again).
    void restart() {
        ekf_ = Ekf<float>(ekf_.params());
        if (fieldUt_ > 0.0f)
            ekf_.setMagneticReference(quat::Vec3<float>(fieldUt_ * std::cos(inclinationRad_), 0.0f,
                                                        fieldUt_ * std::sin(inclinationRad_)));
        hasTime_ = false;
        magMismatchRun_ = 0;
        ++restarts_;
    }

    void update(const BodySample& s, uint64_t nowUs) {
        if (!ekf_.initialised()) {
            if (s.accelOk && ekf_.initialise(s.accel, s.mag, s.magOk)) {
                lastUs_ = nowUs;
                hasTime_ = true;
            }
            return;
        }
        const float dt = hasTime_ ? static_cast<float>(nowUs - lastUs_) * 1e-6f : 0.0f;
        lastUs_ = nowUs;
        hasTime_ = true;
        ekf_.predict(dt);
        if (s.gyroOk) ekf_.updateGyro(s.gyro);
        if (s.accelOk) ekf_.updateAccel(s.accel);
        if (s.magOk) ekf_.updateMag(s.mag);
        if (!ekf_.state().x.allFinite()) {
            ++divergences_;
            restart();
            return;
        }
        // A reference taken from the data can be wrong (a disturbed first sample, S/B changed
        // since): when every magnetometer sample disagrees with it for a while, start over.
        const SensorVerdict v = ekf_.status().mag;
        const bool mismatch = v == SensorVerdict::NormMismatch || v == SensorVerdict::DipMismatch;
        magMismatchRun_ =
            s.magOk && mismatch ? magMismatchRun_ + 1 : (s.magOk ? 0 : magMismatchRun_);
        if (fieldUt_ <= 0.0f && magMismatchRun_ >= kMismatchRestartSamples) {
            ++referenceRestarts_;
            restart();
        }
    }

    bool initialised() const { return ekf_.initialised(); }
    // Body-to-NED, true north.
    quat::Quat<float> attitude() const {
        const float h = declinationRad_ / 2.0f;
        return quat::multiply(quat::Quat<float>(std::cos(h), 0.0f, 0.0f, std::sin(h)),
                              ekf_.attitude());
    }
    quat::Vec3<float> rate() const { return ekf_.rate(); }
    quat::Vec3<float> gyroBias() const { return ekf_.gyroBias(); }
    const Ekf<float>& ekf() const { return ekf_; }
    uint32_t divergences() const { return divergences_; }
    uint32_t restarts() const { return restarts_; }
    uint32_t referenceRestarts() const { return referenceRestarts_; }

    static constexpr uint32_t kMismatchRestartSamples = 300;  // 3 s at 100 Hz

  private:
    Ekf<float> ekf_{};
    float declinationRad_{0};
    float fieldUt_{-1};
    float inclinationRad_{0};
    uint64_t lastUs_{0};
    bool hasTime_{false};
    uint32_t divergences_{0};
    uint32_t restarts_{0};
    uint32_t referenceRestarts_{0};
    uint32_t magMismatchRun_{0};
};

}  // namespace imu::fw::app
