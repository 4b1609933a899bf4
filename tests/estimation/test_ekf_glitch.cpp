// Issue 15: one bad sample must not cost the attitude. The firmware's estimator (CycleEstimator
// in float, default parameters, 100 Hz) at rest, level, heading north, fed glitchy samples the
// way a bad I2C read delivers them, then clean data. Once the clean data resumes the tilt must be
// back within kTiltBoundDeg after at most kTiltRecoveryS and the heading within kHeadingBoundDeg
// after at most kHeadingRecoveryS, and stay there; the implausible readings are refused and
// counted (EkfCounters::implausible). Each scenario of the issue is one test; the figures before
// the fix are in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "estimation/cycle_estimator.hpp"
#include "estimation/filter_runner.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"
#include "support/tilt_heading.hpp"

using namespace imu;

namespace {

constexpr double kTiltBoundDeg = 1.0;
constexpr double kTiltRecoveryS = 2.0;
constexpr double kHeadingBoundDeg = 3.0;
constexpr double kHeadingRecoveryS = 10.0;
constexpr float kG = units::standardGravity<float>;

// The GY-85's scale factors (as fuzz/ekf_garbage.hpp): counts to SI units.
constexpr float kGyroRadPerCount = gy85::itg3205::kRadPerSecondPerLsb<float>;
constexpr float kAccelMs2PerCount =
    float(gy85::adxl345::kMilliGPerLsb / units::kMilliGPerG) * units::standardGravity<float>;
constexpr float kMagUtPerCount = gy85::hmc5883l::kMicroTeslaPerLsb<float>[1];  // GN1

const quat::Vec3<float> kField(20, 0, 45);  // uT NED at the test site: 49.2 uT, 66 deg dip

struct Glitch {
    int cycle;  // 0 = the first sample after power-up
    CycleSample<float> s;
};

struct Recovery {
    double tiltRecoveredS = 0;     // after the last glitch, until the tilt stays in its bound
    double headingRecoveredS = 0;  // the same for the heading
    double finalTiltDeg = 0, finalHeadingDeg = 0, finalBiasDegS = 0;
    std::uint32_t implausible = 0;
};

using testing_support::headingDeg;
using testing_support::tiltDeg;

// At rest, level, heading north: a small turn-on gyro bias and white noise on every sensor.
struct CleanSource {
    std::mt19937 rng{7};
    std::normal_distribution<float> n{0.0f, 1.0f};
    quat::Vec3<float> noise(float sigma) {
        return sigma * quat::Vec3<float>(n(rng), n(rng), n(rng));
    }
    CycleSample<float> next() {
        CycleSample<float> s;
        s.gyro = quat::Vec3<float>(0.004f, -0.003f, 0.005f) + noise(0.0035f);
        s.accel = quat::Vec3<float>(0, 0, -kG) + noise(0.02f);
        s.mag = kField + noise(0.2f);
        s.gyroOk = s.accelOk = s.magOk = true;
        return s;
    }
};

Recovery runAtRest(const std::vector<Glitch>& glitches, bool fieldConfigured, double durationS,
                   const EkfParams<float>& params = EkfParams<float>{}) {
    CycleEstimator<float> est;
    est.setParams(params);
    MagneticSetup<float> m;
    if (fieldConfigured) {
        m.fieldUt = kField.norm();
        m.inclinationRad = std::atan2(kField[2], kField[0]);
    }
    est.setMagnetic(m);
    CleanSource clean;
    int lastGlitch = -1;
    for (const auto& g : glitches) lastGlitch = std::max(lastGlitch, g.cycle);
    const int cycles = int(durationS * 100);
    int lastTiltOut = lastGlitch, lastHeadingOut = lastGlitch;
    Recovery r;
    for (int k = 0; k < cycles; ++k) {
        CycleSample<float> s = clean.next();
        for (const auto& g : glitches)
            if (g.cycle == k) s = g.s;
        est.update(s, 1000000 + std::uint64_t(k) * 10000);
        const quat::Quat<float> q = est.attitude();
        EXPECT_TRUE(q.allFinite());
        if (k <= lastGlitch) continue;
        if (tiltDeg(q) > kTiltBoundDeg) lastTiltOut = k;
        if (std::abs(headingDeg(q)) > kHeadingBoundDeg) lastHeadingOut = k;
    }
    r.tiltRecoveredS = (lastTiltOut - lastGlitch) * 0.01;
    r.headingRecoveredS = (lastHeadingOut - lastGlitch) * 0.01;
    r.finalTiltDeg = tiltDeg(est.attitude());
    r.finalHeadingDeg = headingDeg(est.attitude());
    r.finalBiasDegS = units::radToDeg(est.gyroBias().cast<double>().norm());
    r.implausible = est.ekf().status().counters.implausible;
    return r;
}

void expectRecovers(const char* what, const Recovery& r) {
    std::printf(
        "%s: tilt within %.1f deg after %.2f s, heading within %.1f deg after %.2f s; at the end "
        "tilt %.3f deg, heading %.3f deg, |bias| %.3f deg/s; %u implausible readings refused\n",
        what, kTiltBoundDeg, r.tiltRecoveredS, kHeadingBoundDeg, r.headingRecoveredS,
        r.finalTiltDeg, r.finalHeadingDeg, r.finalBiasDegS, r.implausible);
    EXPECT_LE(r.tiltRecoveredS, kTiltRecoveryS) << what;
    EXPECT_LE(r.headingRecoveredS, kHeadingRecoveryS) << what;
    EXPECT_LT(r.finalBiasDegS, 1.0) << what;
}

CycleSample<float> fromCounts(const std::int16_t (&c)[9], bool gyroOk = true, bool accelOk = true,
                              bool magOk = true) {
    CycleSample<float> s;
    s.gyro = kGyroRadPerCount * quat::Vec3<float>(c[0], c[1], c[2]);
    s.accel = kAccelMs2PerCount * quat::Vec3<float>(c[3], c[4], c[5]);
    s.mag = kMagUtPerCount * quat::Vec3<float>(c[6], c[7], c[8]);
    s.gyroOk = gyroOk;
    s.accelOk = accelOk;
    s.magOk = magOk;
    return s;
}

// Before: the tilt 7.2 deg off after 1 h.
TEST(EkfGlitch, OneGyroSpikeWithZeroAccelAndMagOverflowAtPowerUp) {
    // About 1400 deg/s, 0 g, the HMC5883L's overflow code on every axis (-4096 counts).
    const std::int16_t counts[9] = {14375, -10000, 10000, 0, 0, 0, -4096, -4096, -4096};
    for (bool configured : {true, false}) {
        for (bool magFlagged : {true, false}) {
            const Recovery r =
                runAtRest({{2, fromCounts(counts, true, true, !magFlagged)}}, configured, 3600);
            char what[160];
            std::snprintf(what, sizeof what, "1400 deg/s spike at 20 ms, field %s, overflow %s",
                          configured ? "configured" : "learned",
                          magFlagged ? "flagged" : "passed on as a reading");
            expectRecovers(what, r);
            EXPECT_GE(r.implausible, 1u) << what;
            EXPECT_LT(r.finalTiltDeg, 0.5) << what;
        }
    }
}

// Before: z bias -2.5 rad/s, the heading never settled.
TEST(EkfGlitch, OneFullScaleGyroSampleAtPowerUp) {
    const std::int16_t counts[9] = {0, 0, 32767, 0, 0, -256, 218, 0, 491};
    for (bool configured : {true, false}) {
        const Recovery r = runAtRest({{4, fromCounts(counts)}}, configured, 3600);
        expectRecovers(configured ? "32767 counts z at 40 ms, field configured"
                                  : "32767 counts z at 40 ms, field learned",
                       r);
        EXPECT_GE(r.implausible, 1u);
    }
}

// Before: a wrong heading of 37-150 deg for good with the field learned (MAG_F = 0); 1-18 s
// with it configured. Arbitrary counts on every channel (flags set) for a few cycles of the first
// 2 s, while the field reference is learned; cycle 0 (the initialisation sample) included. Odd
// seeds: any int16; even seeds: within each chip's output range (ITG-3205 full int16, ADXL345
// +-4096 at 16 g, HMC5883L +-2048), which the range test cannot refuse.
TEST(EkfGlitch, AFewGlitchesWhileTheFieldIsLearned) {
    int failures = 0;
    for (unsigned seed = 1; seed <= 24; ++seed) {
        std::mt19937 rng(seed);
        const bool inRange = seed % 2 == 0;
        std::uniform_int_distribution<int> gyroCount(-32768, 32767);
        std::uniform_int_distribution<int> accelCount(inRange ? -4096 : -32768,
                                                      inRange ? 4095 : 32767);
        std::uniform_int_distribution<int> magCount(inRange ? -2048 : -32768,
                                                    inRange ? 2047 : 32767);
        std::uniform_int_distribution<int> cycle(0, 199);
        std::vector<Glitch> glitches;
        const int n = 2 + int(seed % 5);
        for (int i = 0; i < n; ++i) {
            std::int16_t c[9];
            for (int k = 0; k < 9; ++k)
                c[k] = std::int16_t(k < 3   ? gyroCount(rng)
                                    : k < 6 ? accelCount(rng)
                                            : magCount(rng));
            glitches.push_back({i == 0 && seed % 3 == 0 ? 0 : cycle(rng), fromCounts(c)});
        }
        for (bool configured : {false, true}) {
            const Recovery r = runAtRest(glitches, configured, 60);
            char what[96];
            std::snprintf(what, sizeof what, "seed %u: %d glitches in the first 2 s, field %s",
                          seed, n, configured ? "configured" : "learned");
            expectRecovers(what, r);
            if (r.tiltRecoveredS > kTiltRecoveryS || r.headingRecoveredS > kHeadingRecoveryS)
                ++failures;
        }
    }
    EXPECT_EQ(failures, 0);
}

// Before: `imustation-cli ekf` on CSV rows near 1e30 left the bias near 1e29 and the tilt 44-69
// deg off. The same runner (estimation::runFilter, double), rows of 1e30 in every column.
TEST(EkfGlitch, CsvValuesNear1e30AreRefused) {
    std::vector<ImuSample<double>> samples;
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    const quat::Vec3<double> field = kField.cast<double>();
    for (int k = 0; k < 6000; ++k) {
        ImuSample<double> s;
        s.t = k * 0.01;
        s.gyro = 0.0035 * quat::Vec3<double>(n(rng), n(rng), n(rng));
        s.accel = quat::Vec3<double>(0, 0, -units::kStandardGravity) +
                  0.02 * quat::Vec3<double>(n(rng), n(rng), n(rng));
        s.mag = field + 0.2 * quat::Vec3<double>(n(rng), n(rng), n(rng));
        if (k == 3 || k == 50 || k == 51 || k == 120) {
            s.gyro = quat::Vec3<double>(1e30, -1e30, 3e29);
            s.accel = quat::Vec3<double>(-1e30, 2e30, 1e30);
            s.mag = quat::Vec3<double>(1e30, 1e30, -1e30);
        }
        samples.push_back(s);
    }
    estimation::RunOptions options;
    const estimation::RunResult run = estimation::runFilter(samples, options);
    ASSERT_FALSE(run.records.empty());
    double worstTiltAfter2s = 0;
    for (const auto& rec : run.records)
        if (rec.t > 1.2 + 2.0)
            worstTiltAfter2s = std::max(worstTiltAfter2s, tiltDeg(rec.q.cast<float>()));
    const double bias = units::radToDeg(run.finalGyroBias.norm());
    std::printf(
        "rows of 1e30: worst tilt from 2 s after the last %.3f deg, |bias| %.4f deg/s, %u "
        "implausible readings refused\n",
        worstTiltAfter2s, bias, run.ekfCounters.implausible);
    EXPECT_LT(worstTiltAfter2s, kTiltBoundDeg);
    EXPECT_LT(bias, 1.0);
    EXPECT_GE(run.ekfCounters.implausible, 12u);  // 4 rows, 3 sensors
}

// Each defence, switched off, lets the glitch it is for throw the attitude out of its bounds
// (with it, the attitude never leaves them): beyond-range readings, a gyro jump, an
// accelerometer jump, a glitch at the initialisation sample.
TEST(EkfGlitch, EachDefenceIsNeeded) {
    auto fails = [](const Recovery& r) { return r.tiltRecoveredS > 0 || r.headingRecoveredS > 0; };
    const std::int16_t spike[9] = {14375, -10000, 10000, 0, 0, -256, 218, 0, 491};
    const std::int16_t fullScale[9] = {0, 0, 32767, 0, 0, -256, 218, 0, 491};
    const std::int16_t accelGlitch[9] = {0, 0, 0, -44, 1095, -467, 218, 0, 491};  // 4.4 g off
    const std::int16_t tilted[9] = {0, 0, 0, 180, 0, -220, 218, 0, 491};  // 39 deg tilt at init
    struct Case {
        const char* what;
        void (*disable)(EkfParams<float>&);
        Glitch glitch;
    };
    const Case cases[] = {
        {"gyroJumpLimit 0: a 1400 deg/s spike",
         [](EkfParams<float>& p) { p.gyroJumpLimit = 0; },
         {2, fromCounts(spike)}},
        {"gyroRange and gyroJumpLimit 0: a full-scale gyro sample",
         [](EkfParams<float>& p) { p.gyroRange = p.gyroJumpLimit = 0; },
         {4, fromCounts(fullScale)}},
        {"accelJumpLimit 0: an accelerometer reading 4.4 g off",
         [](EkfParams<float>& p) { p.accelJumpLimit = 0; },
         {50, fromCounts(accelGlitch)}},
        {"initCheckSamples 0: a wrong accelerometer reading at initialisation",
         [](EkfParams<float>& p) { p.initCheckSamples = 0; },
         {0, fromCounts(tilted)}},
    };
    for (const Case& c : cases) {
        EkfParams<float> off;
        c.disable(off);
        const Recovery with = runAtRest({c.glitch}, false, 30);
        const Recovery without = runAtRest({c.glitch}, false, 30, off);
        std::printf(
            "%s: tilt back after %.2f s (%.2f s with the defence), heading after %.2f s "
            "(%.2f s)\n",
            c.what, without.tiltRecoveredS, with.tiltRecoveredS, without.headingRecoveredS,
            with.headingRecoveredS);
        EXPECT_FALSE(fails(with)) << c.what;
        EXPECT_TRUE(fails(without)) << c.what;
    }
}

}  // namespace
