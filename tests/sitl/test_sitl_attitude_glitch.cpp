// The firmware's attitude on the simulated board against the simulator's truth over 60 s of
// tumble (issue #5: yaw jumps with body-rate spikes every few seconds). The cause was the
// firmware's magnetic reference restart (MAG_F = 0): with the magnetometer not calibrated the
// field strength changes with orientation, every sample "contradicted" the learned reference,
// and every ~3-7 s the whole EKF restarted: one cycle of identity attitude and zero rate
// (rate error 50-98 deg/s), then a TRIAD re-initialisation 5-15 deg off the tracked yaw. Now the
// reference is learned again with attitude, rate and bias kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "board_calibration.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "port/host/sitl_board.hpp"

using namespace imu;
namespace msg = imu::mavlink::msg;

namespace {

struct GlitchFigures {
    double maxAttitudeErrorDeg = 0;
    double maxYawErrorDeg = 0;   // heading part of the error rotation (earth frame)
    double maxErrorStepDeg = 0;  // largest change of the error rotation from one cycle to the next
    double maxRateErrorDegS = 0;
    std::uint32_t restarts = 0;
    std::uint32_t relearns = 0;
};

// Every cycle from convergenceS to 60 s of `motion`.
GlitchFigures run(sim::ProfileKind motion, bool calibrated, double convergenceS = 10.0) {
    fw::host::SitlOptions o;
    o.motion = motion;
    fw::host::SitlBoard board(o);
    board.boot();
    if (calibrated) test::applyTrueCalibration(board);
    GlitchFigures g;
    quat::Quat<double> lastError = quat::identity<double>();
    bool hasLast = false;
    const auto& filter = board.firmware().filter();
    for (int k = 1; k <= 6000; ++k) {
        board.runUntil(static_cast<std::uint64_t>(k) * 10000);
        const double t = board.nowUs() * 1e-6;
        if (t < convergenceS) continue;
        const auto truth = board.simulator().trajectory().at(t - 0.004);
        const quat::Quat<double> q = filter.attitude().cast<double>();
        const quat::Quat<double> error = quat::multiply(q, quat::conjugate(truth.attitude));
        g.maxAttitudeErrorDeg = std::max(g.maxAttitudeErrorDeg,
                                         quat::angleBetween(q, truth.attitude) * units::kDegPerRad);
        g.maxYawErrorDeg =
            std::max(g.maxYawErrorDeg, std::abs(quat::toEuler(error).yaw) * units::kDegPerRad);
        if (hasLast)
            g.maxErrorStepDeg = std::max(g.maxErrorStepDeg,
                                         quat::angleBetween(error, lastError) * units::kDegPerRad);
        lastError = error;
        hasLast = true;
        const double rateError = (filter.rate().cast<double>() - truth.bodyRate).norm();
        g.maxRateErrorDegS = std::max(g.maxRateErrorDegS, units::radToDeg(rateError));
    }
    g.restarts = filter.restarts();
    g.relearns = filter.referenceRelearns();
    return g;
}

void print(const char* what, const GlitchFigures& g) {
    std::printf(
        "%s, 10..60 s: max attitude error %.2f deg, max yaw error %.2f deg, max error step per "
        "cycle %.3f deg, max |rate - true rate| %.2f deg/s; restarts %u, reference relearns %u\n",
        what, g.maxAttitudeErrorDeg, g.maxYawErrorDeg, g.maxErrorStepDeg, g.maxRateErrorDegS,
        g.restarts, g.relearns);
}

}  // namespace

TEST(SitlAttitudeGlitch, TumbleWithTheDefaultParametersHasNoJumps) {
    // What imu-sitl --motion tumble runs: MAG_F = 0, magnetometer not calibrated.
    const GlitchFigures g = run(sim::ProfileKind::Tumble, false);
    print("tumble, uncalibrated magnetometer", g);
    EXPECT_EQ(g.restarts, 1u);  // the start only
    EXPECT_GT(g.relearns, 0u);  // the reference is contradicted, and learned again
    EXPECT_LT(g.maxRateErrorDegS, 5.0);
    EXPECT_LT(g.maxYawErrorDeg, 15.0);  // the uncalibrated magnetometer's heading error
    // A relearn levelled the tilt from one raw accelerometer reading and jumped 1-2 deg (issue
    // #12); now it levels only at rest.
    EXPECT_LT(g.maxErrorStepDeg, 1.0);
}

TEST(SitlAttitudeGlitch, TumbleCalibratedFollowsTruth) {
    const GlitchFigures g = run(sim::ProfileKind::Tumble, true);
    print("tumble, calibrated magnetometer", g);
    EXPECT_EQ(g.restarts, 1u);
    EXPECT_LT(g.maxErrorStepDeg, 1.0);
    EXPECT_LT(g.maxRateErrorDegS, 5.0);
    EXPECT_LT(g.maxYawErrorDeg, 4.0);
    EXPECT_LT(g.maxAttitudeErrorDeg, 5.0);
}
