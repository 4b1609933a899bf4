// Truth kinematics: the attitude's derivative matches the body rate, integration of the rate
// reproduces the attitude to 1e-6 rad, the profiles do what their names say.
#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstdio>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "sim/trajectory.hpp"

using namespace imu;
using namespace imu::sim;
using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

namespace {

Quat rateQuat(const Vec3& w) {
    return Quat(0, w[0], w[1], w[2]);
}

// dq/dt = 1/2 q (x) [0, w] for a body rate w.
Quat kinematics(const Quat& q, const Vec3& w) {
    return 0.5 * quat::multiply(q, rateQuat(w));
}

// Sign-consistent copy of b (q and -q are the same attitude).
Quat alignSign(const Quat& ref, const Quat& b) {
    return ref.dot(b) < 0 ? Quat(-b) : b;
}

class AllProfiles : public ::testing::TestWithParam<ProfileKind> {};

TEST_P(AllProfiles, QuaternionDerivativeMatchesBodyRate) {
    ProfileOptions o;
    o.rollRad = units::degToRad(20);
    o.pitchRad = units::degToRad(-35);
    o.yawRad = units::degToRad(100);
    const auto traj = makeTrajectory(GetParam(), o);
    const double h = 1e-5;
    double worst = 0;
    for (double t = 0.013; t < 120; t += 0.731) {
        const TruthState s = traj->at(t);
        const Quat qp = alignSign(s.attitude, traj->at(t + h).attitude);
        const Quat qm = alignSign(s.attitude, traj->at(t - h).attitude);
        const Quat numeric = (qp - qm) / (2 * h);
        worst = std::max(worst, (numeric - kinematics(s.attitude, s.bodyRate)).norm());
        EXPECT_NEAR(s.attitude.norm(), 1.0, 1e-12);
    }
    std::printf("%s: max |dq/dt - q w/2| = %.2e\n", profileName(GetParam()), worst);
    EXPECT_LT(worst, 1e-7);
}

// RK4 on the body rate over 60 s at 1 ms lands on the analytic attitude within 1e-6 rad.
TEST_P(AllProfiles, IntegratedRateReproducesAttitude) {
    const auto traj = makeTrajectory(GetParam(), ProfileOptions{});
    const double dt = 1e-3;
    Quat q = traj->at(0).attitude;
    double worst = 0;
    for (int k = 0; k < 60000; ++k) {
        const double t = k * dt;
        const Vec3 w1 = traj->at(t).bodyRate, w2 = traj->at(t + dt / 2).bodyRate,
                   w3 = traj->at(t + dt).bodyRate;
        const Quat k1 = kinematics(q, w1);
        const Quat k2 = kinematics(Quat(q + dt / 2 * k1), w2);
        const Quat k3 = kinematics(Quat(q + dt / 2 * k2), w2);
        const Quat k4 = kinematics(Quat(q + dt * k3), w3);
        q = (q + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)).normalized();
        if (k % 1000 == 999)
            worst =
                std::max(worst, quat::toRotationVector<double>(
                                    quat::multiply(quat::conjugate(q), traj->at(t + dt).attitude))
                                    .norm());
    }
    std::printf("%s: integrated vs analytic attitude after 60 s: %.2e rad max\n",
                profileName(GetParam()), worst);
    EXPECT_LT(worst, 1e-6);
}

TEST_P(AllProfiles, AngularAccelerationIsRateDerivative) {
    const auto traj = makeTrajectory(GetParam(), ProfileOptions{});
    const double h = 1e-4;
    for (double t = 0.3; t < 100; t += 1.7) {
        const Vec3 numeric = (traj->at(t + h).bodyRate - traj->at(t - h).bodyRate) / (2 * h);
        EXPECT_LT((numeric - traj->at(t).bodyAngularAccel).norm(), 1e-5) << "t = " << t;
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, AllProfiles,
                         ::testing::Values(ProfileKind::Static, ProfileKind::RateTable,
                                           ProfileKind::Tumble, ProfileKind::Drive,
                                           ProfileKind::OneAxis),
                         [](const auto& info) { return std::string(profileName(info.param)); });

TEST(StaticProfile, HoldsTheGivenOrientation) {
    ProfileOptions o;
    o.rollRad = units::degToRad(10);
    o.pitchRad = units::degToRad(80);
    o.yawRad = units::degToRad(-120);
    const auto traj = makeTrajectory(ProfileKind::Static, o);
    const Euler<double> e = quat::toEuler(traj->at(42).attitude);
    EXPECT_NEAR(e.roll, o.rollRad, 1e-9);
    EXPECT_NEAR(e.pitch, o.pitchRad, 1e-9);
    EXPECT_NEAR(e.yaw, o.yawRad, 1e-9);
    EXPECT_EQ(traj->at(3).bodyRate, Vec3::Zero());
    EXPECT_NEAR(traj->at(0).latDeg, 21.0285, 1e-12);
}

TEST(RateTableProfile, SwingsFromZeroToSixtyDegreesAtTenDegreesPerSecond) {
    const auto traj = makeTrajectory(ProfileKind::RateTable);
    double minYaw = 1e9, maxYaw = -1e9, maxRate = 0, maxTilt = 0;
    for (double t = 0; t < 60; t += 0.01) {
        const TruthState s = traj->at(t);
        const Euler<double> e = quat::toEuler(s.attitude);
        minYaw = std::min(minYaw, e.yaw);
        maxYaw = std::max(maxYaw, e.yaw);
        maxRate = std::max(maxRate, s.bodyRate.norm());
        maxTilt = std::max(maxTilt, std::abs(e.roll) + std::abs(e.pitch));
    }
    std::printf("ratetable: yaw %.4f..%.4f deg, peak rate %.4f deg/s\n", units::radToDeg(minYaw),
                units::radToDeg(maxYaw), units::radToDeg(maxRate));
    EXPECT_NEAR(minYaw, 0.0, 1e-9);
    EXPECT_NEAR(maxYaw, units::degToRad(60), 1e-4);
    EXPECT_NEAR(maxRate, units::degToRad(10), 1e-5);
    EXPECT_LT(maxTilt, 1e-12);
}

// Equal-area cells: 10 bands equal in z times 10 sectors in longitude (100 cells of 4pi/100 sr).
int cellOf(const Vec3& dir) {
    const Vec3 d = dir.normalized();
    const int band = std::min(9, static_cast<int>((d[2] + 1) / 2 * 10));
    const double lon = std::atan2(d[1], d[0]) + 3.14159265358979323846;
    const int sector = std::min(9, static_cast<int>(lon / (2 * 3.14159265358979323846) * 10));
    return band * 10 + sector;
}

double coverage(ProfileKind kind, const Vec3& earthDir, double seconds) {
    const auto traj = makeTrajectory(kind);
    std::vector<bool> seen(100, false);
    for (double t = 0; t < seconds; t += 0.01)
        seen[cellOf(quat::rotateEarthToBody(traj->at(t).attitude, earthDir))] = true;
    return std::count(seen.begin(), seen.end(), true) / 100.0;
}

TEST(TumbleProfile, CoversTheSphereOfDirectionsWithin60s) {
    const Vec3 down(0, 0, 1), field(38.77, -1.18, 24.15);  // gravity and Hanoi's field
    const double g = coverage(ProfileKind::Tumble, down, 60);
    const double m = coverage(ProfileKind::Tumble, field, 60);
    const double m30 = coverage(ProfileKind::Tumble, field, 30);
    std::printf(
        "tumble coverage of 100 equal-area cells: gravity %.0f%%, field %.0f%% (60 s), "
        "field %.0f%% (30 s)\n",
        100 * g, 100 * m, 100 * m30);
    EXPECT_GE(g, 0.9);
    EXPECT_GE(m, 0.9);
    // The README: 100 % of gravity directions and 96 % of field directions in 60 s.
    EXPECT_NEAR(g, 1.00, 0.005);
    EXPECT_NEAR(m, 0.96, 0.005);
}

TEST(OneAxisProfile, CoversOnlyABand) {
    const double m = coverage(ProfileKind::OneAxis, Vec3(38.77, -1.18, 24.15), 60);
    std::printf("oneaxis coverage of the field directions: %.0f%%\n", 100 * m);
    EXPECT_LT(m, 0.25);
}

TEST(DriveProfile, KinematicsAreConsistentAndTheLoopCloses) {
    ProfileOptions o;
    const auto traj = makeTrajectory(ProfileKind::Drive, o);
    GeographicLib::LocalCartesian lc(o.site.latDeg, o.site.lonDeg, o.site.altM);
    auto ned = [&](const TruthState& s) {
        double e, n, u;
        lc.Forward(s.latDeg, s.lonDeg, s.altM, e, n, u);
        return Vec3(n, e, -u);
    };
    const double h = 1e-3;
    double maxSpeed = 0, maxAccel = 0, maxRate = 0;
    for (double t = 0.05; t < 300; t += 0.37) {
        const TruthState s = traj->at(t);
        const Vec3 v = (ned(traj->at(t + h)) - ned(traj->at(t - h))) / (2 * h);
        EXPECT_LT((v - s.velocityNed).head<2>().norm(), 1e-4) << "t = " << t;
        const double ha = 1e-5;  // the jerk steps where a turn begins
        const Vec3 a = (traj->at(t + ha).velocityNed - traj->at(t - ha).velocityNed) / (2 * ha);
        EXPECT_LT((a - s.linearAccelNed).norm(), 1e-5) << "t = " << t;
        // Level (but for the suspension's pitch while pulling away), heading along the velocity.
        const Euler<double> e = quat::toEuler(s.attitude);
        EXPECT_NEAR(e.roll, 0, 1e-12);
        const double along = s.linearAccelNed.dot(s.velocityNed.normalized());
        const double moving = t - o.driveStartDelayS;
        EXPECT_NEAR(
            e.pitch,
            moving >= 0 && moving < o.driveStartRampS ? o.driveStartPitchPerAccel * along : 0.0,
            1e-12);
        if (s.velocityNed.norm() > 0.5) {
            EXPECT_NEAR(wrapPi(e.yaw - std::atan2(s.velocityNed[1], s.velocityNed[0])), 0, 1e-9);
        }
        maxSpeed = std::max(maxSpeed, s.velocityNed.norm());
        maxAccel = std::max(maxAccel, s.linearAccelNed.norm());
        maxRate = std::max(maxRate, s.bodyRate.norm());
    }
    const double lap = 4 * (o.driveStraightS + o.driveTurnS);
    // The velocity integrated over one lap (trapezoid, 1 ms) brings the car back where it started.
    const double t0 = o.driveStartDelayS + o.driveStartRampS + 3;
    Vec3 travelled = Vec3::Zero();
    for (double t = t0; t < t0 + lap - 1e-9; t += 1e-3)
        travelled += 0.5e-3 * (traj->at(t).velocityNed + traj->at(t + 1e-3).velocityNed);
    const Vec3 p1 = ned(traj->at(t0)), p2 = ned(traj->at(t0 + lap));
    EXPECT_LT(travelled.norm(), 1e-3);
    EXPECT_LT((ned(traj->at(t0 + 37)) - ned(traj->at(t0)) -
               [&] {
                   Vec3 d = Vec3::Zero();
                   for (double t = t0; t < t0 + 37 - 1e-9; t += 1e-3)
                       d += 0.5e-3 * (traj->at(t).velocityNed + traj->at(t + 1e-3).velocityNed);
                   return d;
               }())
                  .head<2>()
                  .norm(),
              1e-3);
    std::printf(
        "drive: lap %.0f s, max speed %.2f m/s, max accel %.2f m/s^2, max yaw rate %.1f "
        "deg/s, loop closure %.2e m\n",
        lap, maxSpeed, maxAccel, units::radToDeg(maxRate), travelled.norm());
    EXPECT_LT((p1 - p2).norm(), 1e-6);
    EXPECT_NEAR(maxSpeed, o.driveCruiseSpeedMps, 1e-9);
    EXPECT_GT(maxAccel, 0.5);
    EXPECT_NEAR(traj->at(0).latDeg, 21.0285, 1e-9);
    // Stays near Hanoi.
    EXPECT_LT((ned(traj->at(250))).norm(), 500);
}

// Stands still, then pulls away like a car: about 3 m/s^2 for 2 s, pitching 1.5 deg nose-up.
TEST(DriveProfile, PullsAwayLikeACar) {
    ProfileOptions o;
    const auto traj = makeTrajectory(ProfileKind::Drive, o);
    const double dt = 0.001;
    double above29 = 0, maxAccel = 0, maxPitch = 0;
    for (double t = 0; t < o.driveStartDelayS + o.driveStartRampS + 1; t += dt) {
        const TruthState s = traj->at(t);
        if (t < o.driveStartDelayS) {
            EXPECT_EQ(s.velocityNed.norm() + s.linearAccelNed.norm() + s.bodyRate.norm(), 0.0);
        }
        const double a = s.linearAccelNed.norm();
        maxAccel = std::max(maxAccel, a);
        if (a >= 2.9) above29 += dt;
        maxPitch = std::max(maxPitch, quat::toEuler(s.attitude).pitch);
    }
    const TruthState atCruise = traj->at(o.driveStartDelayS + o.driveStartRampS);
    std::printf(
        "drive start: max %.2f m/s^2, %.2f s at >= 2.9 m/s^2, pitch up to %.2f deg, "
        "%.3f m/s at %.1f s\n",
        maxAccel, above29, units::radToDeg(maxPitch), atCruise.velocityNed.norm(),
        o.driveStartDelayS + o.driveStartRampS);
    EXPECT_NEAR(maxAccel, 3.0, 1e-9);
    EXPECT_GE(above29, 1.5);
    EXPECT_NEAR(maxPitch, units::degToRad(1.5), 1e-9);
    EXPECT_NEAR(atCruise.velocityNed.norm(), o.driveCruiseSpeedMps, 1e-9);
    EXPECT_LT(atCruise.bodyRate.norm(), 1e-9);
}

}  // namespace
