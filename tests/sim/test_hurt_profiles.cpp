// The profiles made to hurt the filter (translation, fastrotation, magdisturbance, vibration):
// exact kinematics over a whole cycle (attitude vs body rate, rate vs angular acceleration,
// position vs velocity vs linear acceleration), and the advertised magnitudes are reached.
#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "sim/simulator.hpp"
#include "sim/trajectory.hpp"

using namespace imu;
using namespace imu::sim;
using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

namespace {
constexpr double kG = units::kStandardGravity;

Quat kinematics(const Quat& q, const Vec3& w) {
    return 0.5 * quat::multiply(q, Quat(0, w[0], w[1], w[2]));
}
Quat alignSign(const Quat& ref, const Quat& b) {
    return ref.dot(b) < 0 ? Quat(-b) : b;
}
double cycleOf(ProfileKind kind) {
    return kind == ProfileKind::FastRotation ? 30.0 : 60.0;
}

// Angle between the attitude and a reference, rad.
double angleTo(const Quat& q, const Quat& ref) {
    return quat::toRotationVector<double>(quat::multiply(quat::conjugate(ref), q)).norm();
}

class HurtProfiles : public ::testing::TestWithParam<ProfileKind> {};

// Central differences over a dense grid through the whole cycle (every 2.9 ms, so every stroke,
// tap and ramp is sampled many times). Tolerances are far below any formula error (which would be
// of the order of the quantity itself) and above the difference quotients' own error.
TEST_P(HurtProfiles, DerivativesAreExactOverTheCycle) {
    ProfileOptions o;
    o.rollRad = units::degToRad(20);
    o.pitchRad = units::degToRad(-35);
    o.yawRad = units::degToRad(100);
    const auto traj = makeTrajectory(GetParam(), o);
    GeographicLib::LocalCartesian lc(o.site.latDeg, o.site.lonDeg, o.site.altM);
    auto ned = [&](const TruthState& s) {
        double e, n, u;
        lc.Forward(s.latDeg, s.lonDeg, s.altM, e, n, u);
        return Vec3(n, e, -u);
    };
    const double cycle = cycleOf(GetParam());
    double peakW = 0, peakAlpha = 0, peakV = 0, peakA = 0;
    for (double t = 0; t < cycle; t += 0.0029) {
        const TruthState s = traj->at(t);
        peakW = std::max(peakW, s.bodyRate.norm());
        peakAlpha = std::max(peakAlpha, s.bodyAngularAccel.norm());
        peakV = std::max(peakV, s.velocityNed.norm());
        peakA = std::max(peakA, s.linearAccelNed.norm());
    }
    double errQ = 0, errAlpha = 0, errA = 0, errV = 0;
    const double h = 1e-6, hp = 3e-5;
    for (double t = 0.0013; t < cycle; t += 0.0029) {
        const TruthState s = traj->at(t), sp = traj->at(t + h), sm = traj->at(t - h);
        EXPECT_NEAR(s.attitude.norm(), 1.0, 1e-12);
        const Quat dq =
            (alignSign(s.attitude, sp.attitude) - alignSign(s.attitude, sm.attitude)) / (2 * h);
        errQ = std::max(errQ, (dq - kinematics(s.attitude, s.bodyRate)).norm());
        errAlpha =
            std::max(errAlpha, ((sp.bodyRate - sm.bodyRate) / (2 * h) - s.bodyAngularAccel).norm());
        errA =
            std::max(errA, ((sp.velocityNed - sm.velocityNed) / (2 * h) - s.linearAccelNed).norm());
        const Vec3 v = (ned(traj->at(t + hp)) - ned(traj->at(t - hp))) / (2 * hp);
        errV = std::max(errV, (v - s.velocityNed).norm());
    }
    std::printf(
        "%s: peaks |w| %.2f rad/s, |dw/dt| %.0f rad/s^2, |v| %.3f m/s, |a| %.2f g; worst "
        "|dq/dt - q w/2| %.1e, |dw/dt| %.1e, |dv/dt - a| %.1e, |dp/dt - v| %.1e\n",
        profileName(GetParam()), peakW, peakAlpha, peakV, peakA / kG, errQ, errAlpha, errA, errV);
    EXPECT_LT(errQ, 1e-6);
    EXPECT_LT(errAlpha, 1e-5 * std::max(1.0, peakAlpha));
    EXPECT_LT(errA, 1e-5 * std::max(1.0, peakA));
    EXPECT_LT(errV, 1e-3 * peakV + 2e-4);
}

// RK4 on the body rate over one cycle at 0.25 ms lands on the analytic attitude within 1e-6 rad.
TEST_P(HurtProfiles, IntegratedRateReproducesAttitude) {
    const auto traj = makeTrajectory(GetParam(), ProfileOptions{});
    const double dt = 2.5e-4, cycle = cycleOf(GetParam());
    Quat q = traj->at(0).attitude;
    double worst = 0;
    const long n = static_cast<long>(cycle / dt + 0.5);
    Vec3 w1 = traj->at(0).bodyRate;
    for (long k = 0; k < n; ++k) {
        const double t = k * dt;
        const Vec3 w2 = traj->at(t + dt / 2).bodyRate, w3 = traj->at(t + dt).bodyRate;
        const Quat k1 = kinematics(q, w1);
        const Quat k2 = kinematics(Quat(q + dt / 2 * k1), w2);
        const Quat k3 = kinematics(Quat(q + dt / 2 * k2), w2);
        const Quat k4 = kinematics(Quat(q + dt * k3), w3);
        q = (q + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)).normalized();
        w1 = w3;
        if (k % 400 == 399) worst = std::max(worst, angleTo(q, traj->at(t + dt).attitude));
    }
    std::printf("%s: integrated vs analytic attitude over %.0f s: %.2e rad max\n",
                profileName(GetParam()), cycle, worst);
    EXPECT_LT(worst, 1e-6);
}

// At rest and back where it started at the end of every cycle (position bounded, periodic).
TEST_P(HurtProfiles, CycleStartsAndEndsAtRest) {
    const auto traj = makeTrajectory(GetParam(), ProfileOptions{});
    const double cycle = cycleOf(GetParam());
    for (double t : {0.0, cycle, 2 * cycle}) {
        const TruthState s = traj->at(t);
        EXPECT_LT(s.velocityNed.norm(), 1e-9) << t;
        EXPECT_LT(s.linearAccelNed.norm(), 1e-9) << t;
        if (GetParam() == ProfileKind::FastRotation) {  // the others never stop wobbling gently
            EXPECT_LT(s.bodyRate.norm(), 1e-9) << t;
        }
        EXPECT_NEAR(s.latDeg, 21.0285, 1e-9);
        EXPECT_NEAR(s.lonDeg, 105.8542, 1e-9);
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, HurtProfiles,
                         ::testing::Values(ProfileKind::Translation, ProfileKind::FastRotation,
                                           ProfileKind::MagDisturbance, ProfileKind::Vibration),
                         [](const auto& info) { return std::string(profileName(info.param)); });

TEST(HurtProfileNames, ParseAndPrintRoundTrip) {
    for (ProfileKind k : allProfileKinds()) {
        const auto parsed = parseProfileKind(profileName(k));
        ASSERT_TRUE(parsed.has_value()) << profileName(k);
        EXPECT_EQ(*parsed, k);
    }
    EXPECT_EQ(allProfileKinds().size(), 9u);
}

TEST(TranslationProfile, SustainedLinearAccelerationAtNearlyConstantAttitude) {
    const auto traj = makeTrajectory(ProfileKind::Translation);
    GeographicLib::LocalCartesian lc(21.0285, 105.8542, 10);
    const Quat q0 = traj->at(0).attitude;
    const double dt = 0.001;
    double maxA = 0, above05 = 0, maxTilt = 0, maxPos = 0, longestPush = 0, run = 0;
    Vec3 runDir = Vec3::Zero();
    for (double t = 0; t < 60; t += dt) {
        const TruthState s = traj->at(t);
        const double a = s.linearAccelNed.norm();
        maxA = std::max(maxA, a);
        if (a >= 0.5 * kG) above05 += dt;
        // A push: >= 0.5 g held without reversing (the acceleration direction stays within
        // 10 deg of where the run began).
        if (a >= 0.5 * kG && (run == 0 || s.linearAccelNed.normalized().dot(runDir) > 0.985)) {
            if (run == 0) runDir = s.linearAccelNed.normalized();
            run += dt;
        } else {
            run = 0;
        }
        longestPush = std::max(longestPush, run);
        maxTilt = std::max(maxTilt, angleTo(s.attitude, q0));
        double e, n, u;
        lc.Forward(s.latDeg, s.lonDeg, s.altM, e, n, u);
        maxPos = std::max(maxPos, Vec3(n, e, u).norm());
    }
    std::printf(
        "translation: max |a_lin| %.2f g, %.1f s of 60 at >= 0.5 g, longest push at >= 0.5 g "
        "%.2f s, attitude within %.1f deg of the start, position within %.1f m\n",
        maxA / kG, above05, longestPush, units::radToDeg(maxTilt), maxPos);
    EXPECT_GE(maxA, 2.5 * kG);
    EXPECT_LE(maxA, 3.5 * kG);  // the ADXL345's +-16 g is far away even with gravity
    EXPECT_GE(above05, 10.0);
    EXPECT_GE(longestPush, 0.5);
    EXPECT_LT(maxTilt, units::degToRad(6));  // "a small wobble of a few degrees"
    EXPECT_LT(maxPos, 10.0);
}

TEST(FastRotationProfile, FastSwingsAboutChangingAxesWithRestsBetween) {
    const auto traj = makeTrajectory(ProfileKind::FastRotation);
    const double dt = 0.0005;
    double maxW = 0, maxAlpha = 0, rest = 0, maxA = 0;
    std::vector<Vec3> fastAxes;  // rate directions where |w| > 5 rad/s
    for (double t = 0; t < 30; t += dt) {
        const TruthState s = traj->at(t);
        const double w = s.bodyRate.norm();
        maxW = std::max(maxW, w);
        maxAlpha = std::max(maxAlpha, s.bodyAngularAccel.norm());
        maxA = std::max(maxA, s.linearAccelNed.norm());
        if (w < 1e-9) rest += dt;
        if (w > 5) {
            const Vec3 d = s.bodyRate / w;
            bool known = false;
            for (const Vec3& k : fastAxes)
                known = known || std::abs(k.dot(d)) > std::cos(units::degToRad(30));
            if (!known) fastAxes.push_back(d);
        }
    }
    std::printf(
        "fastrotation: max |w| %.2f rad/s, max |dw/dt| %.0f rad/s^2, %zu distinct fast axes, "
        "%.1f s of 30 at rest, lever-arm acceleration up to %.1f g\n",
        maxW, maxAlpha, fastAxes.size(), rest, maxA / kG);
    EXPECT_GE(maxW, 6.5);
    EXPECT_LE(maxW, 7.5);  // ITG-3205: +-2000 deg/s = 34.9 rad/s
    EXPECT_GE(maxAlpha, 200.0);
    EXPECT_GE(fastAxes.size(), 4u);
    EXPECT_GE(rest, 10.0);
    EXPECT_LT(maxA, 10 * kG);  // stays inside the ADXL345's +-16 g with gravity
}

TEST(MagDisturbanceProfile, IronVisitsChangeStrengthAndDirection) {
    const Vec3 earth(38.77, -1.18, 24.15);
    const auto traj = makeTrajectory(ProfileKind::MagDisturbance);
    const auto list = traj->magDisturbances(earth);
    ASSERT_EQ(list.size(), 5u);
    auto dip = [](const Vec3& m) { return std::asin(m[2] / m.norm()); };
    int strongChanges = 0, hardCases = 0;
    for (const auto& d : list) {
        // Over the whole episode, ramps included.
        double minRatio = 1e9, maxRatio = 0, maxAngle = 0, maxDip = 0;
        for (double t = d.startS; t < d.endS; t += 0.01) {
            const Vec3 m = earth + magDisturbanceWeight(d, t) * d.fieldNedUt;
            minRatio = std::min(minRatio, m.norm() / earth.norm());
            maxRatio = std::max(maxRatio, m.norm() / earth.norm());
            maxAngle = std::max(maxAngle, std::acos(m.normalized().dot(earth.normalized())));
            maxDip = std::max(maxDip, std::abs(dip(m) - dip(earth)));
        }
        std::printf(
            "magdisturbance %4.1f-%4.1f s (ramp %.1f s): strength %.0f..%.0f %%, direction %.1f "
            "deg, dip %.1f deg\n",
            d.startS, d.endS, d.rampS, 100 * minRatio, 100 * maxRatio, units::radToDeg(maxAngle),
            units::radToDeg(maxDip));
        EXPECT_GE(d.endS - d.startS, 5.0);
        EXPECT_NEAR(d.rampS, 1.0, 1e-12);
        EXPECT_EQ(d.periodS, 60.0);  // again in every cycle
        EXPECT_EQ(magDisturbanceWeight(d, d.startS + 3 + 600),
                  magDisturbanceWeight(d, d.startS + 3));
        EXPECT_GE(maxAngle, units::degToRad(9.5));
        EXPECT_LE(maxAngle, units::degToRad(40));
        const double change = std::max(maxRatio - 1, 1 - minRatio);
        if (change >= 0.2 && change <= 0.6 + 1e-9) ++strongChanges;
        if (change <= 0.05 && maxAngle >= units::degToRad(15) && maxDip < units::degToRad(5))
            ++hardCases;
    }
    EXPECT_EQ(strongChanges, 4);
    EXPECT_EQ(hardCases, 1);

    // The rotations are gentle.
    double maxW = 0;
    for (double t = 0; t < 60; t += 0.01) maxW = std::max(maxW, traj->at(t).bodyRate.norm());
    EXPECT_LT(maxW, units::degToRad(15));

    // The Simulator applies them: the magnetometer's strength follows (ideal sensor).
    SimConfig cfg;
    cfg.durationS = 90;
    cfg.earthFieldNedUt = earth;
    cfg.sensor = Gy85Config::ideal();
    Simulator sim(ProfileKind::MagDisturbance, cfg, 1);
    EXPECT_EQ(sim.config().sensor.magDisturbances.size(), 5u);
    SimStep step;
    double at8 = 0, at2 = 0, at28 = 0, at88 = 0;
    while (sim.next(step)) {
        const double ratio = step.imuMagCalibrated.mag.norm() / earth.norm();
        if (std::abs(step.truth.t - 2) < 1e-9) at2 = ratio;
        if (std::abs(step.truth.t - 8) < 1e-9) at8 = ratio;
        if (std::abs(step.truth.t - 28) < 1e-9) at28 = ratio;
        if (std::abs(step.truth.t - 88) < 1e-9) at88 = ratio;
    }
    EXPECT_NEAR(at2, 1.0, 0.01);
    EXPECT_NEAR(at8, 1.4, 0.01);
    EXPECT_NEAR(at28, 1.6, 0.01);
    EXPECT_NEAR(at88, 1.6, 0.01);  // the second cycle
}

// Dominant frequency of a signal from its zero crossings.
double zeroCrossingHz(const std::vector<double>& x, double dt) {
    int n = 0;
    for (size_t i = 1; i < x.size(); ++i) n += (x[i - 1] < 0) != (x[i] < 0);
    return n / 2.0 / (x.size() * dt);
}

TEST(VibrationProfile, HighFrequencyVibrationAndTapsOnALevelishBoard) {
    const auto traj = makeTrajectory(ProfileKind::Vibration);
    const double dt = 0.0002;
    double maxTilt = 0, maxW = 0, sweepMin = 1e9, sweepMax = 0, tapMax = 0, above05 = 0, peak = 0;
    std::vector<double> early, late;
    for (double t = 0; t < 60; t += dt) {
        const TruthState s = traj->at(t);
        const Euler<double> e = quat::toEuler(s.attitude);
        maxTilt = std::max(maxTilt, std::max(std::abs(e.roll), std::abs(e.pitch)));
        maxW = std::max(maxW, s.bodyRate.norm());
        const double a = s.linearAccelNed.norm();
        if (a >= 0.5 * kG) above05 += dt;
        if (t >= 5.5 && t < 6.5) early.push_back(s.linearAccelNed[2]);
        if (t >= 14 && t < 15) late.push_back(s.linearAccelNed[2]);
        if (t >= 5 && t < 15) {  // the sweep's envelope, per 50 ms
            peak = std::max(peak, std::abs(s.linearAccelNed[2]));
            if (std::fmod(t - 5, 0.05) < dt) {
                sweepMin = std::min(sweepMin, peak);
                sweepMax = std::max(sweepMax, peak);
                peak = 0;
            }
        }
        if (t >= 33) tapMax = std::max(tapMax, a);
    }
    const double fEarly = zeroCrossingHz(early, dt), fLate = zeroCrossingHz(late, dt);
    std::printf(
        "vibration: sweep %.1f Hz at 6 s, %.1f Hz at 14.5 s, envelope %.2f..%.2f g, taps up to "
        "%.1f g, %.1f s at >= 0.5 g, tilt <= %.1f deg, |w| <= %.2f rad/s\n",
        fEarly, fLate, sweepMin / kG, sweepMax / kG, tapMax / kG, above05, units::radToDeg(maxTilt),
        maxW);
    EXPECT_NEAR(fEarly, 20 + 20 * 2.0 / 12, 1.0);  // 23.3 Hz at 6 s (20 -> 40 Hz over 4-16 s)
    EXPECT_NEAR(fLate, 20 + 20 * 10.5 / 12, 1.0);  // 37.5 Hz at 14.5 s
    EXPECT_GE(sweepMin, 0.45 * kG);
    EXPECT_LE(sweepMax, 2.1 * kG);
    EXPECT_GE(tapMax, 7.5 * kG);
    EXPECT_LE(tapMax, 14 * kG);  // the ADXL345 saturates at 16 g (gravity included)
    EXPECT_GE(above05, 10.0);
    EXPECT_LT(maxTilt, units::degToRad(5));  // level-ish
    EXPECT_LT(maxW, 3.0);                    // small angular vibration and jolts
}

}  // namespace
