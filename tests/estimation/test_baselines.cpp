// Madgwick and Mahony baselines: same conventions as the EKF, converge on synthetic data.
#include <gtest/gtest.h>

#include <cstdio>

#include "estimation/accuracy.hpp"
#include "math/units.hpp"
#include "synthetic.hpp"

namespace {

using namespace imu;

test::SyntheticRun rotatingRun() {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.3, -0.2, 2.5);
    c.durationS = 60;
    c.bodyRate = [](double t) {
        return quat::Vec3<double>(0.3 * std::sin(0.7 * t), 0.25 * std::cos(0.5 * t),
                                  0.4 * std::sin(0.3 * t + 1.0));
    };
    c.gyroBias = quat::Vec3<double>(0.5, -0.3, 0.2) * units::kRadPerDeg;
    return test::makeSynthetic(c);
}

class Baselines : public ::testing::TestWithParam<estimation::FilterKind> {};

TEST_P(Baselines, TrackARotatingBody) {
    const auto run = rotatingRun();
    estimation::RunOptions o;
    o.kind = GetParam();
    o.magneticReference = quat::Vec3<double>(38.77, -1.18, 24.15);
    const auto est = estimation::runFilter(run.samples, o);
    ASSERT_EQ(est.records.size(), run.samples.size());
    const auto rep = estimation::compareAttitudes(run.truth, est.records, 20.0);
    std::printf("%s", estimation::formatAccuracyTable(
                          {{std::string(estimation::filterName(o.kind)) + " rotating", rep}})
                          .c_str());
    EXPECT_LT(units::radToDeg(rep.total.rms), 2.0);
    EXPECT_LT(units::radToDeg(rep.total.max), 5.0);
}

TEST_P(Baselines, WithoutReferenceYawIsMagnetic) {
    test::SyntheticConfig c;
    c.durationS = 30;
    const auto run = test::makeSynthetic(c);
    estimation::RunOptions o;
    o.kind = GetParam();
    const auto est = estimation::runFilter(run.samples, o);
    const double declination = std::atan2(c.earthField[1], c.earthField[0]);
    EXPECT_NEAR(quat::toEuler(est.records.back().q).yaw, -declination, units::degToRad(0.5));
    EXPECT_NEAR(quat::toEuler(est.records.back().q).roll, 0.0, units::degToRad(0.3));
}

INSTANTIATE_TEST_SUITE_P(Filters, Baselines,
                         ::testing::Values(estimation::FilterKind::Ekf,
                                           estimation::FilterKind::Madgwick,
                                           estimation::FilterKind::Mahony),
                         [](const auto& info) {
                             return std::string(estimation::filterName(info.param));
                         });

TEST(Accuracy, KnownOffsetsAndInterpolation) {
    std::vector<estimation::AttitudeRecord> truth, est;
    for (int k = 0; k <= 100; ++k) {
        const double t = k * 0.1;
        truth.push_back({t, quat::fromEuler(0.0, 0.0, 0.1 * t)});
    }
    // Estimates between truth samples, 1 deg roll and 2 deg yaw off.
    for (int k = 0; k < 99; ++k) {
        const double t = k * 0.1 + 0.05;
        est.push_back({t, quat::fromEuler(units::degToRad(1), 0.0, 0.1 * t + units::degToRad(2))});
    }
    const auto rep = estimation::compareAttitudes(truth, est, 1.0);
    EXPECT_EQ(rep.compared, 89u);
    EXPECT_NEAR(units::radToDeg(rep.roll.rms), 1.0, 1e-6);
    EXPECT_NEAR(units::radToDeg(rep.roll.mean), 1.0, 1e-6);
    EXPECT_NEAR(units::radToDeg(rep.yaw.mean), 2.0, 1e-6);
    EXPECT_NEAR(units::radToDeg(rep.pitch.max), 0.0, 1e-6);
}

TEST(Accuracy, YawErrorIsWrapped) {
    std::vector<estimation::AttitudeRecord> truth{
        {0, quat::fromEuler(0.0, 0.0, units::degToRad(179))},
        {1, quat::fromEuler(0.0, 0.0, units::degToRad(179))}};
    std::vector<estimation::AttitudeRecord> est{
        {0.5, quat::fromEuler(0.0, 0.0, units::degToRad(-179))}};
    const auto rep = estimation::compareAttitudes(truth, est, 0.0);
    EXPECT_NEAR(units::radToDeg(rep.yaw.mean), 2.0, 1e-6);
}

TEST(Accuracy, FilterNames) {
    EXPECT_EQ(estimation::parseFilterKind("madgwick"), estimation::FilterKind::Madgwick);
    EXPECT_FALSE(estimation::parseFilterKind("kalman").has_value());
}

}  // namespace
