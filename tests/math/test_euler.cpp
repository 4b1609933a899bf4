#include <gtest/gtest.h>

#include <random>

#include "math/euler.hpp"
#include "math/units.hpp"

using namespace imu;
using Q = quat::Quat<double>;
using V = quat::Vec3<double>;

TEST(Euler, RoundTripAwayFromGimbalLock) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 500; ++i) {
        const Euler<double> e{u(rng) * M_PI * 0.999, u(rng) * units::degToRad(89.0),
                              u(rng) * M_PI * 0.999};
        const Euler<double> back = quat::toEuler(quat::fromEuler(e));
        EXPECT_NEAR(back.roll, e.roll, 1e-9);
        EXPECT_NEAR(back.pitch, e.pitch, 1e-9);
        EXPECT_NEAR(back.yaw, e.yaw, 1e-9);
    }
}

TEST(Euler, NearNinetyDegreesPitchReproducesTheAttitude) {
    for (double pitch : {90.0, -90.0, 89.99999, -89.99999}) {
        for (double roll : {-170.0, -30.0, 0.0, 45.0}) {
            const Q q = quat::fromEuler(units::degToRad(roll), units::degToRad(pitch),
                                        units::degToRad(20.0));
            const Euler<double> e = quat::toEuler(q);
            EXPECT_TRUE(std::isfinite(e.roll) && std::isfinite(e.yaw));
            EXPECT_NEAR(quat::angleBetween(quat::fromEuler(e), q), 0, 1e-5)
                << "roll " << roll << " pitch " << pitch;
        }
    }
}

TEST(Euler, ZyxOrderMatchesElementaryRotations) {
    const double r = 0.3, p = -0.4, y = 1.1;
    const Q qx(std::cos(r / 2), std::sin(r / 2), 0, 0);
    const Q qy(std::cos(p / 2), 0, std::sin(p / 2), 0);
    const Q qz(std::cos(y / 2), 0, 0, std::sin(y / 2));
    const Q expected = quat::multiply(quat::multiply(qz, qy), qx);
    EXPECT_NEAR(quat::angleBetween(quat::fromEuler(r, p, y), expected), 0, 1e-12);
}

// Paper eq. (7) against quaternion kinematics: integrate q' = 0.5 q * [0 w] and compare the
// numerical derivative of the Euler angles with eq. (7).
TEST(Euler, PaperEquation7MatchesQuaternionKinematics) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 200; ++i) {
        const Euler<double> e{u(rng) * 3.0, u(rng) * 1.4, u(rng) * 3.0};
        const V w(u(rng), u(rng), u(rng));
        const double h = 1e-6;
        const Q q0 = quat::fromEuler(e);
        const Q qp = quat::multiply(q0, quat::fromRotationVector<double>(w * h));
        const Q qm = quat::multiply(q0, quat::fromRotationVector<double>(-w * h));
        const Euler<double> ep = quat::toEuler(qp), em = quat::toEuler(qm);
        const V numeric(wrapPi(ep.roll - em.roll) / (2 * h), (ep.pitch - em.pitch) / (2 * h),
                        wrapPi(ep.yaw - em.yaw) / (2 * h));
        EXPECT_NEAR((eulerRates(e, w) - numeric).norm(), 0, 1e-5);
    }
}

TEST(Euler, WrapPi) {
    EXPECT_NEAR(wrapPi(3 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapPi(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
    EXPECT_NEAR(wrapPi(0.5), 0.5, 1e-15);
}
