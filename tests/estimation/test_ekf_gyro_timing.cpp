// Ekf::cycle: a gyro reading is the rate over the interval that ends with it, so the attitude is
// turned by the rate that reading gives, not by the rate of the cycle before.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/accuracy.hpp"
#include "estimation/ekf.hpp"
#include "math/units.hpp"
#include "synthetic.hpp"

namespace {

using namespace imu;

// A board swinging about its vertical at up to 4 rad/s (0.5 Hz), noise-free sensors, 100 Hz:
// total attitude error RMS from 2 s on, deg. A constant rate would not show the lag: the offset
// it leaves is constant, and the field takes it out.
template <typename StepFn>
double errorWhileTurningDeg(StepFn stepFn) {
    test::SyntheticConfig c;
    c.durationS = 10;
    c.bodyRate = [](double t) { return quat::Vec3<double>(0, 0, 4.0 * std::sin(3.0 * t)); };
    c.gyroNoise = c.accelNoise = c.magNoise = 0;
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    std::vector<estimation::AttitudeRecord> estimate;
    double last = 0;
    for (const auto& s : run.samples) {
        if (!ekf.initialised()) {
            ekf.step(s);
        } else {
            stepFn(ekf, s, s.t - last);
        }
        last = s.t;
        estimate.push_back({s.t, ekf.attitude()});
    }
    return units::radToDeg(estimation::compareAttitudes(run.truth, estimate, 2.0).total.rms);
}

TEST(EkfGyroTiming, TheAttitudeIncludesTheLatestReadingsRotation) {
    const double cycled = errorWhileTurningDeg(
        [](Ekf<double>& ekf, const ImuSample<double>& s, double) { ekf.step(s); });
    // The order before session 19: predict with the rate of the cycle before, then the readings.
    const double behind =
        errorWhileTurningDeg([](Ekf<double>& ekf, const ImuSample<double>& s, double dt) {
            ekf.predict(dt);
            ekf.correct(s.gyro, true, s.accel, true, s.mag, true);
        });
    std::printf(
        "swinging at up to 4 rad/s: attitude error RMS %.3f deg (a sample behind: %.2f deg)\n",
        cycled, behind);
    EXPECT_LT(cycled, 0.1);
    EXPECT_GT(behind, 1.0);  // the failure: the attitude a sample behind the motion
}

}  // namespace
