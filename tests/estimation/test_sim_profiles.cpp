// Estimator regression on the simulator's hard profiles (issue 12): the EKF with default EkfParams
// over the simulated GY-85 (calibrated magnetometer, the site's undisturbed earth field as its
// magnetic reference, as bench_estimation_accuracy runs it), scored against the truth after a
// 2 s settle. The MAX total attitude error is bounded, not only the RMS: a filter that diverges
// by tens of degrees for a few seconds and recovers has a fine RMS and is still useless.
//
// These bounds are what a sound estimator must meet on these motions; they were NOT chosen to
// pass with the EKF of the day (which fails some of them: see the printed figures). Do not widen
// them to make a filter pass.
//
// Common to every bound: each gyro sample is the mean rate over the interval that ends with it,
// as the ITG-3205 behind its 42 Hz low-pass and integrating IMUs report it (simulator.cpp). A
// filter that turns the attitude by the rate before it lags one sample (2.3 deg at 4 rad/s, 4 deg
// at 7 rad/s; the EKF did until session 19, Ekf::cycle); the bounds are what the motion's
// accelerometer or magnetometer trouble may cost.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "estimation/accuracy.hpp"
#include "estimation/filter_runner.hpp"
#include "math/units.hpp"
#include "sim/simulator.hpp"

using namespace imu;

namespace {

constexpr double kSettleS = 2.0;
constexpr std::uint64_t kSeeds[] = {1, 2, 3};

struct Figures {
    double maxDeg = 0, rmsDeg = 0;
};

Figures runEkf(sim::ProfileKind kind, double durationS, std::uint64_t seed) {
    sim::SimConfig config;  // default site, WMM-like default field, default GY-85 errors
    config.durationS = durationS;
    sim::Simulator simulator(kind, config, seed);
    std::vector<ImuSample<double>> samples;
    std::vector<estimation::AttitudeRecord> truth;
    sim::SimStep step;
    while (simulator.next(step)) {
        samples.push_back(step.imuMagCalibrated);
        truth.push_back({step.truth.t, step.truth.attitude});
    }
    estimation::RunOptions options;  // EKF, default EkfParams
    options.kind = estimation::FilterKind::Ekf;
    // The undisturbed field (what the WMM gives); magdisturbance's iron is not in it.
    options.magneticReference = config.earthFieldNedUt;
    const auto run = estimation::runFilter(samples, options);
    const auto report = estimation::compareAttitudes(truth, run.records, kSettleS);
    EXPECT_GT(report.compared, static_cast<std::size_t>((durationS - kSettleS - 1) * 100))
        << sim::profileName(kind);
    return {units::radToDeg(report.total.max), units::radToDeg(report.total.rms)};
}

// Runs every seed, prints and records the figures, checks the bounds on each seed.
// todayMaxDeg: the README's "Today" figure, the worst max over the seeds at one decimal.
void checkProfile(sim::ProfileKind kind, double durationS, double maxBoundDeg, double rmsBoundDeg,
                  double todayMaxDeg) {
    Figures worst;
    for (std::uint64_t seed : kSeeds) {
        const Figures f = runEkf(kind, durationS, seed);
        std::printf(
            "%s seed %llu: EKF total error max %.2f deg, RMS %.3f deg (bounds %.1f / %.2f)\n",
            sim::profileName(kind), static_cast<unsigned long long>(seed), f.maxDeg, f.rmsDeg,
            maxBoundDeg, rmsBoundDeg);
        EXPECT_LT(f.maxDeg, maxBoundDeg) << sim::profileName(kind) << " seed " << seed;
        EXPECT_LT(f.rmsDeg, rmsBoundDeg) << sim::profileName(kind) << " seed " << seed;
        worst.maxDeg = std::max(worst.maxDeg, f.maxDeg);
        worst.rmsDeg = std::max(worst.rmsDeg, f.rmsDeg);
    }
    ::testing::Test::RecordProperty("max_total_error_deg", std::to_string(worst.maxDeg));
    ::testing::Test::RecordProperty("rms_total_error_deg", std::to_string(worst.rmsDeg));
    EXPECT_NEAR(worst.maxDeg, todayMaxDeg, 0.05) << "the README's figure for today";
}

// Shaken at up to 3.4 g and pushed at 0.5-0.7 g for a second at a time, attitude within a few
// deg. The accelerometer is wrong by up to 70 deg of apparent tilt for seconds; a filter that
// stops trusting it (norm or innovation) coasts on the gyro (0.2 deg/s noise, bias known after
// the rest) and drifts well under 1 deg per burst. 5 deg max leaves room for the partial trust
// that is needed to recover; 1.5 deg RMS: most of the run is spent in or near bursts.
TEST(SimProfileAccuracy, TranslationStaysWithinFiveDegrees) {
    checkProfile(sim::ProfileKind::Translation, 60, 5.0, 1.5, 1.0);
}

// Swings and twists to 7 rad/s with 200-275 rad/s^2 stops, 0.1 m lever arm (up to 3 g). The
// 5 deg max is for the lever-arm acceleration during strokes of a third of a second; 1.5 deg RMS
// because half of the run is fast motion. Two cycles (60 s) so the second starts with whatever
// the first left. 2.2 deg max while the EKF lagged a sample and the simulator's gyro read the
// instantaneous rate (session 18).
TEST(SimProfileAccuracy, FastRotationStaysWithinFiveDegrees) {
    checkProfile(sim::ProfileKind::FastRotation, 60, 5.0, 1.5, 0.3);
}

// Gentle rotations (below 15 deg/s) while the field is distorted by 20-60 % and 10-40 deg for
// 6-8 s at a time, and once by 17 deg at the same strength. Rejecting the magnetometer for 8 s
// costs heading drift of bias error x 8 s (well under 1 deg); following the distorted field costs
// up to the distortion (10-40 deg). 5 deg max allows the ramps' first second to leak in a little;
// 1 deg RMS because most of the time the field is clean or clearly wrong.
TEST(SimProfileAccuracy, MagDisturbanceStaysWithinFiveDegrees) {
    checkProfile(sim::ProfileKind::MagDisturbance, 60, 5.0, 1.0, 1.4);
}

// A level-ish, nearly still board on a support vibrating at 20-45 Hz and 0.5-2 g (zero mean),
// then taps of 3-8 g for 10-30 ms. The vibration averages out over a filter's time constant and a
// tap lasts one or two samples, so a sound filter barely moves: 5 deg max is generous (it
// catches a filter thrown off by a spike or by the de-weighting giving up the tilt); 1 deg RMS.
TEST(SimProfileAccuracy, VibrationStaysWithinFiveDegrees) {
    // Was 5.5 deg on seed 2 (heading): the slow yaw swing of the taps section (1 deg/s) was
    // taken for rest and the zero-rate updates turned it into gyro bias (EkfParams::restMagTurn).
    checkProfile(sim::ProfileKind::Vibration, 60, 5.0, 1.0, 1.8);
}

// The drive loop now starts like a car pulling away (3 m/s^2 for 2 s: 17 deg of apparent tilt)
// and turns with up to 0.2 g of centripetal acceleration for 6 s at every corner. A filter that
// treats that as tilt is off by up to 17 deg; one that knows it is accelerating stays within a few
// deg. 5 deg max, 1.5 deg RMS (the turns take a quarter of the loop). 120 s: the start and 4
// corners.
TEST(SimProfileAccuracy, DriveStaysWithinFiveDegrees) {
    // Before issue 12's fix: 5.1-5.4 deg max and 2.4 deg RMS.
    checkProfile(sim::ProfileKind::Drive, 120, 5.0, 1.5, 1.4);
}

// EkfParams::accelFilterBiasCoupling. The accelerometer's low-pass holds readings turned by the
// strapdown frame, which turns with the bias estimate: a bias error makes the held readings lag
// the attitude, and a filter that takes that lag for a tilt settles its bias where the lag and its
// own drift cancel, not at the truth. Tumble at 286 Hz, seed 3, has a 3 deg/s bias to learn while
// the board never rests. With the lag in the accelerometer's model: bias 0.016 deg/s off at the
// end, inclination 0.05 deg RMS; left out: 0.059 deg/s and 0.21 deg (0.023 / 0.08 and 0.059 /
// 0.24 before session 19's gyro timing; with session 14's 3 s window the bias stayed 0.4 deg/s
// off, 0.76 deg).
TEST(SimProfileAccuracy, TheAccelerometerLowPassDoesNotPullTheBiasOff) {
    sim::SimConfig config;
    config.durationS = 60;
    config.rateHz = 286;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 3);
    std::vector<ImuSample<double>> samples;
    std::vector<estimation::AttitudeRecord> truth;
    quat::Vec3<double> trueBias = quat::Vec3<double>::Zero();
    sim::SimStep step;
    while (simulator.next(step)) {
        samples.push_back(step.imuMagCalibrated);
        truth.push_back({step.truth.t, step.truth.attitude});
        trueBias = step.gyroBiasRadS;
    }
    struct Result {
        double biasErrorDegS, inclinationRmsDeg;
    };
    auto runWith = [&](double coupling) {
        estimation::RunOptions options;
        options.ekf.accelFilterBiasCoupling = coupling;
        options.magneticReference = config.earthFieldNedUt;
        const auto run = estimation::runFilter(samples, options);
        const auto report = estimation::compareAttitudes(truth, run.records, kSettleS);
        return Result{units::radToDeg((run.finalGyroBias - trueBias).cwiseAbs().maxCoeff()),
                      units::radToDeg(report.inclination.rms)};
    };
    const Result modelled = runWith(EkfParams<double>{}.accelFilterBiasCoupling);
    const Result left = runWith(0);
    std::printf(
        "tumble, 286 Hz, seed 3: bias error %.3f deg/s, inclination RMS %.2f deg with the lag "
        "modelled; %.3f deg/s, %.2f deg without\n",
        modelled.biasErrorDegS, modelled.inclinationRmsDeg, left.biasErrorDegS,
        left.inclinationRmsDeg);
    EXPECT_LT(modelled.biasErrorDegS, 0.04);
    EXPECT_LT(modelled.inclinationRmsDeg, 0.12);
    EXPECT_GT(left.inclinationRmsDeg, 0.18);  // the failure it prevents
}

}  // namespace
