// A filter that starts wrong must come back once the board is at rest. ekf_recovery's second
// fuzz finding (fuzz/corpus/ekf/shock_reinit_upside_down_ci_run_1) reinitialised the attitude
// from a 10 g accelerometer reading pointing up: upside down, where the accelerometer model has
// no slope, so the updates and the recoveries (which only raised the uncertainty) never moved
// it: 180.0 deg of tilt after 30 s at rest, 21 recoveries. The fix: no initialisation from a
// reading that is not gravity alone, and a recovery at rest sets the tilt from the
// accelerometer. Each case at rest, level, heading north, noise-free and with the GY-85's noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <utility>

#include "estimation/cycle_estimator.hpp"
#include "estimation/ekf.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"
#include "support/tilt_heading.hpp"

using namespace imu;

namespace {

constexpr float kG = units::standardGravity<float>;
const quat::Vec3<float> kField(20, 0, 45);  // uT NED: 49.2 uT, 66 deg dip
constexpr double kTiltBoundDeg = 1.0;

using testing_support::headingDeg;
using testing_support::tiltDeg;

// One 100 Hz sample at rest, level, heading north; with the GY-85's noise (gy85.hpp: gyro
// density at 100 Hz, accelerometer LSB noise per axis, magnetometer) when rng is given.
ImuSample<float> restSample(double t, std::mt19937* rng) {
    ImuSample<float> s;
    s.t = float(t);
    s.gyroValid = s.accelValid = s.magValid = true;
    s.accel = quat::Vec3<float>(0, 0, -kG);
    s.mag = kField;
    if (rng) {
        const double lsbMs2 = gy85::adxl345::kMilliGPerLsb / units::kMilliGPerG * kG;
        std::normal_distribution<float> gyro(0,
                                             float(gy85::itg3205::kNoiseDensityRadSPerRtHz * 10));
        std::normal_distribution<float> accelXY(0, float(gy85::adxl345::kNoiseLsbXY * lsbMs2));
        std::normal_distribution<float> accelZ(0, float(gy85::adxl345::kNoiseLsbZ * lsbMs2));
        std::normal_distribution<float> mag(0, float(gy85::hmc5883l::kNoiseMicroTesla));
        for (int i = 0; i < 3; ++i) {
            s.gyro[i] += gyro(*rng);
            s.accel[i] += i < 2 ? accelXY(*rng) : accelZ(*rng);
            s.mag[i] += mag(*rng);
        }
    }
    return s;
}

// Seconds at rest from startS until the tilt stays within kTiltBoundDeg (of `limitS`); -1 if
// never.
double secondsToLevel(Ekf<float>& ekf, double limitS, std::mt19937* rng, double startS = 1.0) {
    double levelSince = -1;
    for (int i = 0; i < int(limitS * 100); ++i) {
        const double t = startS + i * 0.01;
        ekf.step(restSample(t, rng));
        const bool level = tiltDeg(ekf.attitude()) <= kTiltBoundDeg;
        if (!level)
            levelSince = -1;
        else if (levelSince < 0)
            levelSince = i * 0.01;
    }
    return levelSince;
}

// Confident at rest and level, then the attitude turned by `turn` behind the filter's back.
void confidentAndOff(Ekf<float>& ekf, std::mt19937* noise, const quat::Quat<float>& turn) {
    ekf.setMagneticReference(kField);
    ekf.initialise(quat::Quat<float>(1, 0, 0, 0));
    for (int i = 0; i < 500; ++i) ekf.step(restSample(1.0 + i * 0.01, noise));  // confident
    ASSERT_LE(tiltDeg(ekf.attitude()), kTiltBoundDeg);
    EkfState<float> wrong = ekf.state();
    const quat::Quat<float> q = wrong.x.segment<4>(ekf::kQ);
    wrong.x.segment<4>(ekf::kQ) = quat::multiply(turn, q);
    ekf.setState(wrong);
}

class WrongStart : public ::testing::TestWithParam<bool> {};

TEST_P(WrongStart, UpsideDownLevelsAtRestKeepingHeading) {
    std::mt19937 rng(7);
    std::mt19937* noise = GetParam() ? &rng : nullptr;
    Ekf<float> ekf;
    ekf.setMagneticReference(kField);
    // Rolled 180 deg about north: the estimate is upside down, heading still north.
    ekf.initialise(quat::Quat<float>(0, 1, 0, 0));
    const double s = secondsToLevel(ekf, 20, noise);
    std::printf(
        "upside down (%s): level within %.1f deg after %.2f s at rest; tilt %.3f deg, "
        "heading %.2f deg, %u recoveries\n",
        noise ? "noise" : "noise-free", kTiltBoundDeg, s, tiltDeg(ekf.attitude()),
        headingDeg(ekf.attitude()), ekf.status().counters.recoveries);
    ASSERT_GE(s, 0.0) << "never levelled";
    EXPECT_LE(s, 5.0);
    EXPECT_LE(tiltDeg(ekf.attitude()), kTiltBoundDeg);
    EXPECT_LE(std::abs(headingDeg(ekf.attitude())), 3.0);
}

TEST_P(WrongStart, TiltedNinetyDegreesLevelsAtRest) {
    std::mt19937 rng(8);
    std::mt19937* noise = GetParam() ? &rng : nullptr;
    Ekf<float> ekf;
    ekf.setMagneticReference(kField);
    const float h = units::radPerDeg<float> * 45.0f;  // 90 deg of pitch
    ekf.initialise(quat::Quat<float>(std::cos(h), 0, std::sin(h), 0));
    const double s = secondsToLevel(ekf, 20, noise);
    std::printf("pitched 90 deg (%s): level after %.2f s at rest; tilt %.3f deg\n",
                noise ? "noise" : "noise-free", s, tiltDeg(ekf.attitude()));
    ASSERT_GE(s, 0.0) << "never levelled";
    EXPECT_LE(s, 5.0);
}

// ekf_recovery's third finding (fuzz/corpus/ekf/gated_tilt_21deg_at_rest_session7): the garbage
// left a confident filter 21 deg off, so the innovation gate refused every clean reading, and
// only the disagreement velocity (25 m/s at 3.5 m/s^2) brought it back: after 11 s. Now the
// recovery at rest (EkfParams::accelRecoveryRestS) levels it 1 s after rest is found.
TEST_P(WrongStart, ConfidentTwentyDegreesOffLevelsSoonAfterRest) {
    std::mt19937 rng(9);
    std::mt19937* noise = GetParam() ? &rng : nullptr;
    Ekf<float> ekf;
    const float h = units::radPerDeg<float> * 10.0f;  // 20 deg of roll
    confidentAndOff(ekf, noise, quat::Quat<float>(std::cos(h), std::sin(h), 0, 0));
    const double levelAfter = secondsToLevel(ekf, 15, noise, 6.0);
    std::printf(
        "confident, 20 deg off (%s): level after %.2f s at rest; tilt %.3f deg, %u "
        "recoveries\n",
        noise ? "noise" : "noise-free", levelAfter, tiltDeg(ekf.attitude()),
        ekf.status().counters.recoveries);
    ASSERT_GE(levelAfter, 0.0) << "never levelled";
    EXPECT_LE(levelAfter, 4.0);
}

// ekf_recovery's fourth finding (fuzz/corpus/ekf/gated_tilt_12deg_at_rest_session8): 12.6 deg
// off and confident. Under 14 deg the magnitude cannot rule out a horizontal acceleration, so
// without a second witness only the disagreement velocity brings it back (25 m/s at 2.1 m/s^2:
// 12 s). The field is that witness (EkfParams::accelRecoveryDipMargin): it levels a few
// seconds after rest is found. Tilted about east (the dip moves by the whole error) and about
// north (the field's own horizontal, where the dip moves least: 2.9 deg for 12 deg).
TEST_P(WrongStart, ConfidentTwelveDegreesOffLevelsSoonAfterRestByTheField) {
    const float h = units::radPerDeg<float> * 6.0f;  // 12 deg
    for (const auto& [axis, turn] :
         {std::pair{"east", quat::Quat<float>(std::cos(h), 0, std::sin(h), 0)},
          std::pair{"north", quat::Quat<float>(std::cos(h), std::sin(h), 0, 0)}}) {
        std::mt19937 rng(11);
        std::mt19937* noise = GetParam() ? &rng : nullptr;
        Ekf<float> ekf;
        confidentAndOff(ekf, noise, turn);
        const double levelAfter = secondsToLevel(ekf, 15, noise, 6.0);
        std::printf("confident, 12 deg off about %s (%s): level after %.2f s at rest\n", axis,
                    noise ? "noise" : "noise-free", levelAfter);
        ASSERT_GE(levelAfter, 0.0) << axis << ": never levelled";
        EXPECT_LE(levelAfter, 5.0) << axis;
    }
}

TEST(WrongStart, ConfidentTwelveDegreesOffWaitsForTheVelocityWithoutTheField) {
    EkfParams<float> params;
    params.accelRecoveryDipMargin = 0;
    Ekf<float> ekf(params);
    const float h = units::radPerDeg<float> * 6.0f;
    confidentAndOff(ekf, nullptr, quat::Quat<float>(std::cos(h), 0, std::sin(h), 0));
    const double levelAfter = secondsToLevel(ekf, 20, nullptr, 6.0);
    std::printf("confident, 12 deg off, no field witness: level after %.2f s at rest\n",
                levelAfter);
    EXPECT_GT(levelAfter, 10.0);
}

// The one error no reading at rest can tell from a steady acceleration: a tilt under 14 deg
// (|a| stays within accelRecoveryGravityTolerance of g) about magnetic north (the dip moves
// 0.5 deg for 6 deg, under the witness's margin) reads as gravity plus 1.0 m/s^2 along magnetic
// east. The filter holds it until that would have reached accelRecoveryVelocity (25 m/s: 24 s),
// as it must for a car pulling away; fuzz/ekf_garbage.hpp gives the fuzz bound that long.
TEST(WrongStart, ConfidentSixDegreesOffAboutNorthWaitsForTheVelocity) {
    Ekf<float> ekf;
    const float h = units::radPerDeg<float> * 3.0f;
    confidentAndOff(ekf, nullptr, quat::Quat<float>(std::cos(h), std::sin(h), 0, 0));
    const double levelAfter = secondsToLevel(ekf, 40, nullptr, 6.0);
    const double velocityS =
        ekf.params().accelRecoveryVelocity / (2 * kG * std::sin(units::radPerDeg<double> * 3.0));
    std::printf(
        "confident, 6 deg off about north: level after %.2f s at rest (the velocity's %.1f s)\n",
        levelAfter, velocityS);
    ASSERT_GE(levelAfter, 0.0) << "never levelled";
    EXPECT_GT(levelAfter, 10.0);
    EXPECT_LE(levelAfter, velocityS + 1.0);
}

// ekf_recovery's sixth finding (fuzz/corpus/ekf/confident_wrong_bias_2_3deg_session8): garbage left
// the gyro bias 0.02 rad/s off per axis while its covariance claimed 0.0008 rad/s. At rest the
// filter took the gyro's zero for a turn at -0.02 rad/s, the accelerometer held it back with
// the gain of a confident attitude, and the tilt stayed 2.3 deg off after 10 s. At rest the
// gyro's low-pass is the bias (EkfParams::restBiasMismatch): the filter recovers at once.
struct WrongBiasRun {
    double worstTiltAfterDeg = 0, worstHeadingAfterDeg = 0, biasErrorAt3s = 0;
    unsigned recoveries = 0;
};

// The bias made wrong behind a confident filter's back, then 10 s at rest; the worst errors
// from 2 s on (rest is found after restTimeS, 1.5 s, of the 10).
WrongBiasRun confidentWithWrongBias(const EkfParams<float>& params, std::mt19937* noise) {
    Ekf<float> ekf(params);
    confidentAndOff(ekf, noise, quat::Quat<float>(1, 0, 0, 0));
    EkfState<float> wrong = ekf.state();
    wrong.x.segment<3>(ekf::kB) += quat::Vec3<float>(0.02f, 0.02f, 0.02f);
    wrong.restTime = 0;  // as after the garbage: rest is found again
    ekf.setState(wrong);
    WrongBiasRun run;
    for (int i = 0; i < 1000; ++i) {
        ekf.step(restSample(6.0 + i * 0.01, noise));
        if (i == 299) run.biasErrorAt3s = ekf.state().x.segment<3>(ekf::kB).norm();
        if (i < 200) continue;
        run.worstTiltAfterDeg = std::max(run.worstTiltAfterDeg, tiltDeg(ekf.attitude()));
        run.worstHeadingAfterDeg =
            std::max(run.worstHeadingAfterDeg, std::abs(headingDeg(ekf.attitude())));
    }
    run.recoveries = ekf.status().counters.recoveries;
    return run;
}

TEST_P(WrongStart, ConfidentWrongBiasRecoversWhenRestContradictsIt) {
    std::mt19937 rng(12);
    std::mt19937* noise = GetParam() ? &rng : nullptr;
    const WrongBiasRun run = confidentWithWrongBias(EkfParams<float>(), noise);
    std::printf(
        "confident, bias 0.035 rad/s off (%s): from 2 s to 10 s at rest worst tilt %.3f deg, "
        "heading %.3f deg; bias %.5f rad/s off at 3 s; %u recoveries\n",
        noise ? "noise" : "noise-free", run.worstTiltAfterDeg, run.worstHeadingAfterDeg,
        run.biasErrorAt3s, run.recoveries);
    // With noise: the recovery learns the attitude anew from single readings, one ADXL345
    // reading's tilt noise is 0.17 deg and one HMC5883L reading's heading noise 0.57 deg (0.2 uT
    // across 20 uT); the bias is 1.5 s of the gyro's noise averaged (0.0008 rad/s).
    EXPECT_LE(run.worstTiltAfterDeg, 0.5);
    EXPECT_LE(run.worstHeadingAfterDeg, 1.5);
    EXPECT_LE(run.biasErrorAt3s, 0.002);
    EXPECT_EQ(run.recoveries, 1u);
}

TEST(WrongStart, ConfidentWrongBiasStaysOffWithoutTheRestTest) {
    EkfParams<float> params;
    params.restBiasMismatch = 0;
    const WrongBiasRun run = confidentWithWrongBias(params, nullptr);
    std::printf(
        "confident, bias off, no rest test: worst tilt %.3f deg from 2 s on, bias %.5f off at "
        "3 s\n",
        run.worstTiltAfterDeg, run.biasErrorAt3s);
    EXPECT_GT(run.worstTiltAfterDeg, 1.0);
    EXPECT_GT(run.biasErrorAt3s, 0.005);
}

// ekf_recovery's seventh finding (fuzz/corpus/ekf/gated_tilt_9deg_learned_reference_session9):
// with the field learned from the data, garbage left a confident filter 9.3 deg off while the
// reference was still averaged. The clean readings after it were gated, and the field samples
// it went on averaging, seen through the wrong tilt, moved the reference's dip by 1.4 deg:
// enough to hide the error from the field witness (accelRecoveryDipMargin), so only the
// velocity recovered it, after 16 s. The reference is now learned only while the
// accelerometer agrees with the attitude (EkfState::accelConsistent).
TEST_P(WrongStart, ConfidentTwelveDegreesOffWhileTheFieldIsLearnedKeepsItsReference) {
    std::mt19937 rng(13);
    std::mt19937* noise = GetParam() ? &rng : nullptr;
    Ekf<float> confident;
    confidentAndOff(confident, noise, quat::Quat<float>(1, 0, 0, 0));
    Ekf<float> ekf;  // no reference given: learned from the first magReferenceSamples
    for (int i = 0; i < 50; ++i) ekf.step(restSample(1.0 + i * 0.01, noise));
    ASSERT_FALSE(ekf.state().magReferenceFixed);
    EkfState<float> wrong = ekf.state();
    const float h = units::radPerDeg<float> * 6.0f;  // 12 deg about north: the dip moves 2.7 deg
    wrong.x.segment<4>(ekf::kQ) = quat::multiply(quat::Quat<float>(std::cos(h), std::sin(h), 0, 0),
                                                 quat::Quat<float>(wrong.x.segment<4>(ekf::kQ)));
    wrong.P = confident.state().P;
    ekf.setState(wrong);
    const double levelAfter = secondsToLevel(ekf, 15, noise, 1.5);
    const quat::Vec3<float>& ref = ekf.state().magReference;
    const double dipError =
        (std::atan2(double(ref[2]), std::hypot(double(ref[0]), double(ref[1]))) -
         std::atan2(double(kField[2]), double(kField[0]))) /
        units::radPerDeg<double>;
    std::printf(
        "confident, 12 deg off about north while the field is learned (%s): level after %.2f s "
        "at rest; the learned reference's dip %.3f deg off; %u recoveries\n",
        noise ? "noise" : "noise-free", levelAfter, dipError, ekf.status().counters.recoveries);
    ASSERT_GE(levelAfter, 0.0) << "never levelled";
    EXPECT_LE(levelAfter, 5.0);
    EXPECT_LE(std::abs(dipError), 0.3);
}

INSTANTIATE_TEST_SUITE_P(Noise, WrongStart, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Noisy" : "NoiseFree"; });

// A 10 g reading (a shock) cannot initialise the attitude, nor replace it during the
// initialisation check; the next reading of gravity alone does.
TEST(WrongStart, ShockReadingDoesNotInitialise) {
    Ekf<float> ekf;
    ImuSample<float> shock = restSample(1.0, nullptr);
    shock.accel = quat::Vec3<float>(0, 0, 10 * kG);  // pointing up, 10 g
    ekf.step(shock);
    EXPECT_FALSE(ekf.initialised());
    ekf.step(restSample(1.01, nullptr));
    ASSERT_TRUE(ekf.initialised());
    shock.t = 1.02f;
    ekf.step(shock);
    EXPECT_EQ(ekf.status().counters.reinitialisations, 0u);
    EXPECT_LE(tiltDeg(ekf.attitude()), 0.01);
}

}  // namespace
