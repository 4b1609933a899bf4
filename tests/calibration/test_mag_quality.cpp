// The calibration run's verdicts: good data passes, every kind of poor data fails with a reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "calibration/mag_calibration.hpp"
#include "math/units.hpp"
#include "synthetic_mag.hpp"

namespace imu::calibration {
namespace {

constexpr double kField = 45.7;  // uT (WMM2025 near Hanoi)
const double kDip = units::degToRad(31.9);

void print(const char* label, const MagCalReport& r) {
    const MagQuality& q = r.quality();
    std::printf(
        "%s: verdict '%s', used %zu/%zu, spikes %zu, overflow %zu, coverage %.0f %%, "
        "residual %.3f uT (%.2f %%), F %.2f uT, predicted heading %.2f deg RMS\n",
        label, toString(r.verdict), r.usedSamples, r.totalSamples, r.spikeSamples,
        r.overflowSamples, 100 * r.coverage.coveredFraction, q.residualRmsMicroTesla,
        100 * q.residualRmsRelative, q.fieldStrengthMicroTesla,
        units::radToDeg(q.predictedHeadingError.rmsRad));
    for (const auto& issue : r.issues)
        std::printf("    %s: %s -> %s\n", toString(issue.verdict), issue.reason.c_str(),
                    issue.hint.c_str());
}

bool hasIssue(const MagCalReport& r, MagVerdict v) {
    for (const auto& i : r.issues)
        if (i.verdict == v) return true;
    return false;
}

MagCalInput tumbleInput(const testing::Distortion& d, int n = 3000) {
    const auto t = testing::tumble(n, kField, kDip, d, 0.2);
    MagCalInput in;
    in.mag = t.mag;
    in.accel = t.accel;
    in.expected = ExpectedField{kField, kDip};
    return in;
}

TEST(MagQuality, GoodDanceIsGood) {
    const auto r = calibrateMagnetometer(tumbleInput(testing::fullSoftIron()));
    print("good dance", r);
    EXPECT_TRUE(r.good());
    EXPECT_TRUE(r.issues.empty());
    ASSERT_TRUE(r.ellipsoidQuality.dip.has_value());
    std::printf("dip %.2f deg (WMM %.2f), spread %.3f deg over %zu static samples\n",
                units::radToDeg(r.ellipsoidQuality.dip->medianRad), units::radToDeg(kDip),
                units::radToDeg(r.ellipsoidQuality.dip->spreadRad),
                r.ellipsoidQuality.dip->samples);
    EXPECT_NEAR(r.ellipsoidQuality.dip->medianRad, kDip, units::degToRad(0.2));
    std::printf("diagonal model costs %.2f deg RMS heading (max %.2f)\n",
                units::radToDeg(r.diagonalCost.rmsRad), units::radToDeg(r.diagonalCost.maxAbsRad));
}

TEST(MagQuality, MinMaxOnFullSoftIronIsNotGood) {
    const auto r =
        calibrateMagnetometer(tumbleInput(testing::fullSoftIron()), MagCalMethod::MinMax);
    print("minmax, full soft iron", r);
    EXPECT_FALSE(r.good());
}

TEST(MagQuality, HalfCoveredDanceIsInsufficientCoverage) {
    const auto d = testing::fullSoftIron();
    MagCalInput in;
    in.mag = testing::distort(testing::spiralDirections(3000, 0.5), kField, d, 0.2);
    in.expected = ExpectedField{kField, kDip};
    const auto r = calibrateMagnetometer(in);
    print("half dance", r);
    EXPECT_FALSE(r.good());
    EXPECT_EQ(r.verdict, MagVerdict::InsufficientCoverage);
}

TEST(MagQuality, OneAxisRotationIsInsufficientCoverage) {
    const auto d = testing::fullSoftIron();
    MagCalInput in;
    const Eigen::Vector3d earth = testing::nedField(kField, kDip);
    for (int i = 0; i < 2000; ++i) {
        const double psi = 4 * std::numbers::pi * i / 2000;
        const Eigen::Matrix3d rot = quat::toRotationMatrix(quat::fromEuler(0.0, 0.0, psi));
        in.mag.push_back(d.apply(rot.transpose() * earth));
    }
    const auto r = calibrateMagnetometer(in);
    print("one-axis turn", r);
    EXPECT_FALSE(r.good());
    EXPECT_EQ(r.verdict, MagVerdict::InsufficientCoverage);
    bool axisReason = false;
    for (const auto& i : r.issues) axisReason |= i.reason.find("body z") != std::string::npos;
    EXPECT_TRUE(axisReason);
}

TEST(MagQuality, TooFewSamples) {
    const auto r = calibrateMagnetometer(tumbleInput(testing::fullSoftIron(), 60));
    print("60 samples", r);
    EXPECT_EQ(r.verdict, MagVerdict::TooFewSamples);
}

TEST(MagQuality, SaturationIsCountedAndFails) {
    MagCalInput in = tumbleInput(testing::fullSoftIron());
    in.magValid.assign(in.mag.size(), true);
    std::size_t flagged = 0;
    for (std::size_t i = 0; i < in.mag.size(); i += 20) {
        in.magValid[i] = false;
        ++flagged;
    }
    const auto r = calibrateMagnetometer(in);
    print("5 % overflow", r);
    EXPECT_EQ(r.overflowSamples, flagged);
    EXPECT_EQ(r.verdict, MagVerdict::Saturation);
}

TEST(MagQuality, FieldFarFromTheModel) {
    MagCalInput in = tumbleInput(testing::fullSoftIron());
    in.expected = ExpectedField{60.0, kDip};
    const auto r = calibrateMagnetometer(in);
    print("expected 60 uT", r);
    EXPECT_EQ(r.verdict, MagVerdict::FieldFarFromModel);
}

TEST(MagQuality, DipFarFromTheModel) {
    MagCalInput in = tumbleInput(testing::fullSoftIron());
    in.expected = ExpectedField{kField, units::degToRad(50)};
    const auto r = calibrateMagnetometer(in);
    print("expected dip 50 deg", r);
    EXPECT_EQ(r.verdict, MagVerdict::DipInconsistent);
}

TEST(MagQuality, ResidualTooHigh) {
    MagCalInput in = tumbleInput(testing::fullSoftIron());
    std::mt19937 rng(9);
    std::normal_distribution<double> noise(0.0, 2.5);  // a disturbed room: 2.5 uT per axis
    for (auto& m : in.mag) m += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    in.accel.clear();
    const auto r = calibrateMagnetometer(in);
    print("2.5 uT noise", r);
    EXPECT_FALSE(r.good());
    EXPECT_TRUE(hasIssue(r, MagVerdict::ResidualTooHigh));
}

TEST(MagQuality, SpikesDoNotSpoilTheRun) {
    MagCalInput in = tumbleInput(testing::fullSoftIron());
    const auto spikes = testing::injectSpikes(in.mag, 0.05, kField);
    std::size_t injected = 0;
    for (bool s : spikes) injected += s;
    const auto r = calibrateMagnetometer(in);
    print("5 % spikes", r);
    std::printf("spikes injected %zu, screened %zu, fit outliers %zu\n", injected, r.spikeSamples,
                r.ellipsoid.diagnostics.outliers);
    EXPECT_EQ(r.spikeSamples, injected) << "the README: all rejected";
    EXPECT_TRUE(r.good());
}

TEST(MagQuality, GarbageInputDoesNotCrash) {
    MagCalInput in;
    const auto empty = calibrateMagnetometer(in);
    EXPECT_EQ(empty.verdict, MagVerdict::TooFewSamples);
    in.mag.assign(500, Eigen::Vector3d(NAN, 1, 2));
    const auto nan = calibrateMagnetometer(in);
    EXPECT_EQ(nan.nonFiniteSamples, 500u);
    EXPECT_FALSE(nan.good());
    in.mag.assign(500, Eigen::Vector3d(1, 2, 3));
    EXPECT_FALSE(calibrateMagnetometer(in).good());
}

}  // namespace
}  // namespace imu::calibration
