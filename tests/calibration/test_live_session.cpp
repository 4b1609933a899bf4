// The live calibration session fed with the simulator's RAW_IMU counts (raw mode: hard and soft
// iron, quantisation, noise), as the wizard's Collect page would feed it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calibration/cal_json.hpp"
#include "calibration/live_session.hpp"
#include "sim/simulator.hpp"

namespace imu::calibration {
namespace {

struct Truth {
    EllipsoidModel model;  // normalised det(W) = 1
    Eigen::Vector3d hardIron;
};

Truth truthOf(const sim::Simulator& simulator) {
    const auto& d = simulator.sensor().distortion();
    Truth t;
    const Eigen::Matrix3d w = d.magSoftIron.inverse();
    const double s = std::cbrt(w.determinant());
    t.model.softIron = w / s;
    t.model.offset = d.magHardIronUt;
    t.model.fieldStrength = simulator.config().earthFieldNedUt.norm() / s;
    t.hardIron = d.magHardIronUt;
    return t;
}

ExpectedField expectedOf(const sim::SimConfig& c) {
    const Eigen::Vector3d e = c.earthFieldNedUt;
    return {e.norm(), std::atan2(e[2], e.head<2>().norm())};
}

struct FeedRun {
    double firstFullAtS = -1;  // sample time progress reached 100
    double maxProgressBeforeGood = 0;
    bool monotonic = true;
};

FeedRun feed(LiveCalibrationSession& session, sim::Simulator& simulator, double untilS = 1e9) {
    FeedRun run;
    sim::SimStep step;
    double last = 0;
    while (simulator.next(step)) {
        session.addRawImu(step.truth.t, step.counts.mag, step.counts.accel);
        const double p = session.progress();
        if (p < last) run.monotonic = false;
        last = p;
        if (p >= 100 && run.firstFullAtS < 0) run.firstFullAtS = step.truth.t;
        if (p < 100) run.maxProgressBeforeGood = std::max(run.maxProgressBeforeGood, p);
        if (step.truth.t >= untilS) break;
    }
    return run;
}

TEST(LiveSession, TumbleReachesHundredAndMatchesTheSimulatorsTruth) {
    sim::SimConfig config;
    config.durationS = 60;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    LiveSessionSettings settings;
    settings.expected = expectedOf(config);
    LiveCalibrationSession session(settings);
    const FeedRun run = feed(session, simulator);
    const LiveStatus s = session.status();
    std::printf(
        "tumble: progress 100 at t = %.2f s (%zu samples so far at the end), coverage %.0f %%, "
        "rate %.1f Hz, hint '%s'\n",
        run.firstFullAtS, s.received, 100 * s.coveredFraction, s.rateHz, s.hint.c_str());
    ASSERT_GT(run.firstFullAtS, 0) << s.hint;
    EXPECT_NEAR(run.firstFullAtS, 27, 0.5) << "the README: progress reaches 100 at 27 s";
    EXPECT_TRUE(run.monotonic);
    EXPECT_LE(run.maxProgressBeforeGood, 95.0);
    EXPECT_NEAR(s.rateHz, 100.0, 1.0);
    EXPECT_EQ(s.overflow, 0u);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_TRUE(session.lastFit().has_value());
    EXPECT_TRUE(session.lastFit()->good());

    const MagCalReport r = session.finish();
    ASSERT_TRUE(r.good()) << (r.issues.empty() ? "" : r.issues[0].reason);
    const Truth t = truthOf(simulator);
    const double f = t.model.fieldStrength;
    const double softErr =
        (r.ellipsoid.model.softIron - t.model.softIron).norm() / t.model.softIron.norm();
    const double offErr = (r.ellipsoid.model.offset - t.model.offset).norm() / f;
    // The firmware's per-axis S/B: the diagonal fit against the diagonal of the true model.
    const Eigen::Vector3d trueS = t.model.softIron.diagonal();
    const Eigen::Vector3d trueB = -trueS.cwiseProduct(t.hardIron);
    const ScaleBias diag = chooseScaleBias(r, ScaleBiasSource::Diagonal);
    const double sErr = ((diag.scale - trueS).cwiseQuotient(trueS)).cwiseAbs().maxCoeff();
    const double bErr = (diag.offset - trueB).cwiseAbs().maxCoeff() / f;
    // The paper's min/max: its centre (-B/S) is the hard iron.
    const ScaleBias paper = chooseScaleBias(r, ScaleBiasSource::Paper);
    const Eigen::Vector3d paperCenter = -paper.offset.cwiseQuotient(paper.scale);
    const double paperCenterErr = (paperCenter - t.hardIron).cwiseAbs().maxCoeff() / f;
    std::printf(
        "  against the truth: ellipsoid soft iron %.3f %%, offset %.3f %% of F; diagonal S "
        "%.3f %% (worst axis), B %.3f %% of F; paper min/max centre %.3f %% of F\n",
        100 * softErr, 100 * offErr, 100 * sErr, 100 * bErr, 100 * paperCenterErr);
    std::printf(
        "  paper S %.4f %.4f %.4f B %.3f %.3f %.3f uT; diagonal S %.4f %.4f %.4f B %.3f "
        "%.3f %.3f uT\n",
        paper.scale[0], paper.scale[1], paper.scale[2], paper.offset[0], paper.offset[1],
        paper.offset[2], diag.scale[0], diag.scale[1], diag.scale[2], diag.offset[0],
        diag.offset[1], diag.offset[2]);
    EXPECT_LT(softErr, 0.02);
    EXPECT_LT(offErr, 0.02);
    EXPECT_LT(sErr, 0.02);
    EXPECT_LT(bErr, 0.02);
    EXPECT_LT(paperCenterErr, 0.05);  // the paper's method is shown, not chosen
}

TEST(LiveSession, OneAxisStaysBelowHundredAndSaysWhy) {
    sim::SimConfig config;
    config.durationS = 40;
    sim::Simulator simulator(sim::ProfileKind::OneAxis, config, 7);
    LiveCalibrationSession session;
    const FeedRun run = feed(session, simulator);
    const LiveStatus s = session.status();
    std::printf("oneaxis: progress %.1f, coverage %.0f %%, spread %.2f %.2f %.2f, hint '%s'\n",
                s.progress, 100 * s.coveredFraction, s.axisSpread.spread[0], s.axisSpread.spread[1],
                s.axisSpread.spread[2], s.hint.c_str());
    EXPECT_LT(run.firstFullAtS, 0);
    EXPECT_LT(s.progress, 95.0);
    EXPECT_FALSE(s.hint.empty());
    EXPECT_FALSE(s.missing.empty());
    const MagCalReport r = session.finish();
    std::printf("  finish: verdict '%s': %s\n", toString(r.verdict),
                r.issues.empty() ? "" : r.issues[0].reason.c_str());
    EXPECT_EQ(r.verdict, MagVerdict::InsufficientCoverage);
}

TEST(LiveSession, PauseAndResumeKeepTheSamples) {
    sim::SimConfig config;
    config.durationS = 60;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    LiveCalibrationSession session;
    feed(session, simulator, 3.0);
    const LiveStatus before = session.status();
    const double progressBefore = session.progress();
    session.pause();
    EXPECT_TRUE(session.status().paused);
    EXPECT_EQ(session.status().hint, "paused: waiting for the link");
    // While the link is down nothing arrives; a stray sample is ignored, not counted.
    sim::SimStep step;
    for (int i = 0; i < 50 && simulator.next(step); ++i)
        session.addRawImu(step.truth.t, step.counts.mag, step.counts.accel);
    EXPECT_EQ(session.status().received, before.received);
    EXPECT_EQ(session.status().ignoredWhilePaused, 50u);
    EXPECT_GE(session.progress(), progressBefore);
    session.resume();
    const FeedRun run = feed(session, simulator);
    const LiveStatus s = session.status();
    std::printf(
        "pause/resume: %zu samples before the pause, %zu at the end, progress 100 at "
        "%.2f s\n",
        before.received, s.received, run.firstFullAtS);
    EXPECT_GT(s.received, before.received);
    EXPECT_EQ(session.samples().mag.size(), s.received);
    EXPECT_GT(run.firstFullAtS, 0);
}

TEST(LiveSession, SaturationAndSpikesWarn) {
    LiveCalibrationSession session;
    const std::array<std::int16_t, 3> accel{0, 0, -256};
    for (int i = 0; i < 200; ++i) {
        const double a = i * 0.05;
        std::array<std::int16_t, 3> mag{static_cast<std::int16_t>(400 * std::cos(a)),
                                        static_cast<std::int16_t>(400 * std::sin(a)), 200};
        if (i % 20 == 10) mag[0] = 1500;  // a spike
        if (i == 100) mag[1] = -4096;     // overflow
        if (i == 150) mag[2] = 2000;      // near the end of the range
        session.addRawImu(i * 0.01, mag, accel);
    }
    const LiveStatus s = session.status();
    bool saturation = false, spikes = false, near = false;
    for (const auto& w : s.warnings) {
        std::printf("warning %s: %s\n", toString(w.warning), w.text.c_str());
        saturation |= w.warning == LiveWarning::Saturation;
        spikes |= w.warning == LiveWarning::Spikes;
        near |= w.warning == LiveWarning::NearSaturation;
    }
    EXPECT_TRUE(saturation);
    EXPECT_TRUE(spikes);
    EXPECT_TRUE(near);
    EXPECT_EQ(s.overflow, 1u);
    EXPECT_GE(s.spikes, 8u);
    EXPECT_LT(s.progress, 100.0);
}

TEST(LiveSession, UnknownGainIsCountedNotCrashing) {
    LiveSessionSettings settings;
    settings.magGain = 9;
    LiveCalibrationSession session(settings);
    session.addRawImu(0, {100, 100, 100}, {0, 0, -256});
    const LiveStatus s = session.status();
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_EQ(s.warnings.front().warning, LiveWarning::InvalidGain);
    EXPECT_EQ(s.accepted, 0u);
}

}  // namespace
}  // namespace imu::calibration
