// EkfParams::magTiltCoupling: while the accelerometer is not used, heading updates do not tilt
// the attitude through the correlations in P.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "estimation/ekf.hpp"
#include "math/units.hpp"

namespace {

using namespace imu;
using Vec3 = quat::Vec3<double>;
using Vec4 = Eigen::Matrix<double, 4, 1>;

const Vec3 kField(38.77, -1.18, 24.15);  // uT NED

double tiltDeg(const quat::Quat<double>& q) {
    const Vec3 down = quat::rotateBodyToEarth(q, Vec3(0, 0, 1));
    return std::acos(std::clamp(down[2], -1.0, 1.0)) / units::kRadPerDeg;
}

ImuSample<double> levelAtRest(double t, bool accelValid) {
    ImuSample<double> s;
    s.t = t;
    s.gyro = Vec3::Zero();
    s.accel = Vec3(0, 0, -kGravity<double>);
    s.accelValid = accelValid;
    s.mag = kField;
    return s;
}

// A filter converged level at rest, then left 10 deg off in heading with P correlating that
// heading with a tilt about north (0.05 per quaternion component on each, correlation 0.5: the kind
// of correlation garbage left in session 18's fuzz finding), then 5 s at rest with the
// accelerometer out. Returns the tilt at the end, deg.
double tiltAfterAccelDropout(double coupling) {
    EkfParams<double> p;
    p.magTiltCoupling = coupling;
    Ekf<double> ekf(p);
    ekf.setMagneticReference(kField);
    double t = 0;
    for (int k = 0; k < 2000; ++k, t += 0.01) ekf.step(levelAtRest(t, true));
    EkfState<double> s = ekf.state();
    const quat::Quat<double> q = quat::fromEuler(0.0, 0.0, 10 * units::kRadPerDeg);
    s.x.segment<4>(ekf::kQ) = q;
    const Vec4 up(-q[3], -q[2], q[1], q[0]);     // d q / d(heading) / 2
    const Vec4 north(-q[1], q[0], q[3], -q[2]);  // d q / d(roll about north) / 2
    const double var = 0.05 * 0.05;
    s.P.topLeftCorner<4, 4>() += var * (up * up.transpose() + north * north.transpose() +
                                        0.5 * (up * north.transpose() + north * up.transpose()));
    ekf.setState(s);
    for (int k = 0; k < 500; ++k, t += 0.01) {
        ekf.step(levelAtRest(t, false));
        EXPECT_EQ(ekf.status().mag, SensorVerdict::Used);
    }
    return tiltDeg(ekf.attitude());
}

TEST(EkfHeadingTilt, HeadingUpdatesDoNotTiltWhileTheAccelerometerIsOut) {
    const double coupled = tiltAfterAccelDropout(1.0);
    const double kept = tiltAfterAccelDropout(EkfParams<double>{}.magTiltCoupling);
    std::printf(
        "tilt after the heading's 10 deg were corrected with the accelerometer out: %.2f "
        "deg with the optimal gain, %.3f deg with magTiltCoupling 0\n",
        coupled, kept);
    EXPECT_GT(coupled, 3.0);  // the failure: the heading correction tilts a level board
    EXPECT_LT(kept, 0.1);
}

}  // namespace
