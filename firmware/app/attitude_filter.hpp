#pragma once
// The firmware's attitude filter: the core's CycleEstimator (estimation/cycle_estimator.hpp, the
// same code the ground station's host EKF runs) configured from the parameters and fed once per
// cycle with the sensor front end's sample.
#include <cstdint>

#include "app/params.hpp"
#include "app/sensor_frontend.hpp"
#include "estimation/cycle_estimator.hpp"
#include "math/units.hpp"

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
        estimator_.setParams(e);
        MagneticSetup<float> m;
        m.declinationRad = p.get(Param::MagDec) * units::radPerDeg<float>;
        m.inclinationRad = p.get(Param::MagInc) * units::radPerDeg<float>;
        m.fieldUt = p.get(Param::MagF);
        estimator_.setMagnetic(m);
        const Param sb[6] = {Param::MagSx, Param::MagSy, Param::MagSz,
                             Param::MagBx, Param::MagBy, Param::MagBz};
        bool changed = false;
        for (int i = 0; i < 6; ++i) {
            const float v = p.get(sb[i]);
            changed = changed || v != calibration_[i];
            calibration_[i] = v;
        }
        if (changed) estimator_.calibrationChanged();
    }

    // Starts over (the next sample initialises the attitude again).
    void restart() { estimator_.restart(); }

    void update(const BodySample& s, uint64_t nowUs) {
        CycleSample<float> c;
        c.gyro = s.gyro;
        c.accel = s.accel;
        c.mag = s.mag;
        c.gyroOk = s.gyroOk;
        c.accelOk = s.accelOk;
        c.magOk = s.magOk;
        estimator_.update(c, nowUs);
    }

    bool initialised() const { return estimator_.initialised(); }
    // Body-to-NED, true north.
    quat::Quat<float> attitude() const { return estimator_.attitude(); }
    quat::Vec3<float> rate() const { return estimator_.rate(); }
    quat::Vec3<float> gyroBias() const { return estimator_.gyroBias(); }
    const Ekf<float>& ekf() const { return estimator_.ekf(); }
    const CycleEstimator<float>& estimator() const { return estimator_; }
    uint32_t divergences() const { return estimator_.counters().divergences; }
    uint32_t restarts() const { return estimator_.counters().restarts; }
    uint32_t referenceRelearns() const { return estimator_.counters().referenceRelearns; }

  private:
    CycleEstimator<float> estimator_{};
    float calibration_[6]{1, 1, 1, 0, 0, 0};  // MAG_S*, MAG_B* last applied
};

}  // namespace imu::fw::app
