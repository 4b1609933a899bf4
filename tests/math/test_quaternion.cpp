#include <gtest/gtest.h>

#include <random>

#include "math/frames.hpp"
#include "math/quaternion.hpp"

using namespace imu;
using Q = quat::Quat<double>;
using V = quat::Vec3<double>;

namespace {
Q randomQuat(std::mt19937& rng) {
    std::normal_distribution<double> n(0, 1);
    return quat::normalized(Q(n(rng), n(rng), n(rng), n(rng)));
}
}  // namespace

TEST(Quaternion, RotationMatrixMatchesSandwichProduct) {
    std::mt19937 rng(1);
    for (int i = 0; i < 100; ++i) {
        const Q q = randomQuat(rng);
        const V v(0.3, -1.2, 2.0);
        const Q p(0, v[0], v[1], v[2]);
        const Q r = quat::multiply(quat::multiply(q, p), quat::conjugate(q));
        EXPECT_NEAR((quat::rotateBodyToEarth(q, v) - V(r[1], r[2], r[3])).norm(), 0, 1e-12);
    }
}

TEST(Quaternion, PaperTIsTransposeOfBodyToEarth) {
    std::mt19937 rng(2);
    for (int i = 0; i < 100; ++i) {
        const Q q = randomQuat(rng);
        EXPECT_NEAR((quat::paperEarthToBody(q) - quat::toRotationMatrix(q).transpose()).norm(), 0,
                    1e-12);
    }
}

TEST(Quaternion, RotationVectorRoundTrip) {
    std::mt19937 rng(3);
    for (int i = 0; i < 100; ++i) {
        const Q q = randomQuat(rng);
        EXPECT_NEAR(quat::angleBetween(quat::fromRotationVector(quat::toRotationVector(q)), q), 0,
                    1e-9);
    }
    EXPECT_NEAR(
        quat::angleBetween(quat::fromRotationVector(V(1e-10, 0, 0)), quat::identity<double>()), 0,
        1e-9);
}

TEST(Quaternion, MatrixRoundTrip) {
    std::mt19937 rng(4);
    for (int i = 0; i < 200; ++i) {
        const Q q = randomQuat(rng);
        EXPECT_NEAR(quat::angleBetween(quat::fromRotationMatrix(quat::toRotationMatrix(q)), q), 0,
                    1e-9);
    }
}

TEST(Quaternion, AngleBetweenVectorsExactNearZeroAndPi) {
    const V a(0, 0, 2);
    EXPECT_NEAR(quat::angleBetweenVectors(a, V(1e-9, 0, 1)), 1e-9, 1e-18);
    EXPECT_NEAR(quat::angleBetweenVectors(a, V(1e-9, 0, -1)), M_PI - 1e-9, 1e-15);
    EXPECT_NEAR(quat::angleBetweenVectors(a, V(0, 3, 0)), M_PI / 2, 1e-15);
    std::mt19937 rng(5);
    for (int i = 0; i < 100; ++i) {
        const Q q = randomQuat(rng);
        // A rotation turns no direction further than its own angle.
        EXPECT_LE(quat::angleBetweenVectors(a, quat::rotateBodyToEarth(q, a)),
                  quat::angleBetween(q, quat::identity<double>()) + 1e-12);
    }
}

TEST(Quaternion, WithinAngleAgreesWithTheAngle) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
        const V a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        const double limit = 0.05 + 1.4 * (u(rng) + 1) / 2;  // 3 to 83 deg
        const double angle = quat::angleBetweenVectors(a, b);
        if (std::abs(angle - limit) < 1e-9) continue;
        EXPECT_EQ(quat::withinAngle(a, b, limit), angle < limit) << angle << " " << limit;
        inside += angle < limit;
    }
    EXPECT_GT(inside, 1000);
    EXPECT_FALSE(quat::withinAngle(V(0, 0, 1), V(0, 0, -1), 0.1));  // opposite: not within
    EXPECT_FALSE(quat::withinAngle(V(0, 0, 0), V(0, 0, 1), 0.1));   // no direction
}

TEST(Frames, EnuFluOfLevelNorthIsYawNinety) {
    // Level, nose north in NED/FRD is level, nose north in ENU/FLU: a +90 deg ENU yaw.
    const Q enu = frames::nedFrdToEnuFlu(quat::identity<double>());
    const V noseEnu = quat::rotateBodyToEarth(enu, V(1, 0, 0));
    EXPECT_NEAR((noseEnu - V(0, 1, 0)).norm(), 0, 1e-12);
    const V upBodyFlu = quat::rotateBodyToEarth(enu, V(0, 0, 1));
    EXPECT_NEAR((upBodyFlu - V(0, 0, 1)).norm(), 0, 1e-12);
}
