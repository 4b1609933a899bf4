// Ellipsoid and diagonal fits against known distortions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "calibration/ellipsoid_fit.hpp"
#include "calibration/heading_error.hpp"
#include "math/units.hpp"
#include "synthetic_mag.hpp"

namespace imu::calibration {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kField = 45.7;  // uT

struct Errors {
    double softIron;  // relative Frobenius error of W
    double offset;    // |b error| / F
    double field;     // relative error of F
};

Errors compare(const EllipsoidModel& fit, const EllipsoidModel& truth, const char* label) {
    Errors e;
    e.softIron = (fit.softIron - truth.softIron).norm() / truth.softIron.norm();
    e.offset = (fit.offset - truth.offset).norm() / truth.fieldStrength;
    e.field = std::abs(fit.fieldStrength / truth.fieldStrength - 1);
    std::printf("%s: soft-iron error %.3f %%, offset error %.3f %% of F, field error %.3f %%\n",
                label, 100 * e.softIron, 100 * e.offset, 100 * e.field);
    return e;
}

TEST(EllipsoidFit, RecoversFullSoftIronWithOnePercentNoiseAndSeventyPercentCoverage) {
    const auto d = testing::fullSoftIron();
    const auto raw =
        testing::distort(testing::spiralDirections(3000, 0.70), kField, d, 0.01 * kField);
    const auto fit = fitEllipsoid(raw);
    ASSERT_TRUE(fit.diagnostics.ok()) << fit.diagnostics.message;
    std::printf(
        "iterations %d, outlier rounds %d, inliers %zu/%zu, residual %.3f uT (%.2f %%), "
        "conditioning %.2e\n",
        fit.diagnostics.iterations, fit.diagnostics.outlierRounds, fit.diagnostics.inliers,
        raw.size(), fit.diagnostics.residualRmsMicroTesla,
        100 * fit.diagnostics.residualRmsRelative, fit.diagnostics.conditioning);
    const Errors e = compare(fit.model, d.truthModel(kField), "70 % coverage, 1 % noise");
    // The README's figures, at the precision printed: W within 0.12 %, b within 0.17 % of F.
    EXPECT_LT(e.softIron, 0.00125);
    EXPECT_LT(e.offset, 0.00175);
    EXPECT_LT(e.field, 0.005);
    EXPECT_TRUE(fit.model.softIron.isApprox(fit.model.softIron.transpose(), 1e-12));
    EXPECT_NEAR(fit.model.softIron.determinant(), 1.0, 1e-9);
}

TEST(EllipsoidFit, AlgebraicStartIsCloseAndRefinementImprovesIt) {
    const auto d = testing::fullSoftIron();
    const auto raw =
        testing::distort(testing::spiralDirections(3000, 0.70), kField, d, 0.01 * kField);
    EllipsoidModel start;
    ASSERT_TRUE(algebraicEllipsoidFit(raw, start));
    const Errors a = compare(start, d.truthModel(kField), "algebraic only");
    const Errors g = compare(fitEllipsoid(raw).model, d.truthModel(kField), "refined");
    // Both are well inside 0.5 %; the geometric fit minimises the calibrated-norm residual, which
    // the algebraic fit does not (the truth may still sit a little closer to either).
    EXPECT_LT(a.softIron, 0.005);
    EXPECT_LT(g.softIron, 0.005);
    double algebraicSq = 0, refinedSq = 0;
    const auto refined = fitEllipsoid(raw).model;
    for (const auto& m : raw) {
        algebraicSq += std::pow(start.apply(m).norm() / start.fieldStrength - 1, 2);
        refinedSq += std::pow(refined.apply(m).norm() / refined.fieldStrength - 1, 2);
    }
    std::printf("calibrated-norm RMS: algebraic %.5f %%, refined %.5f %%\n",
                100 * std::sqrt(algebraicSq / raw.size()), 100 * std::sqrt(refinedSq / raw.size()));
    EXPECT_LE(refinedSq, algebraicSq);
}

TEST(EllipsoidFit, FivePercentSpikesAreRejectedAsOutliers) {
    const auto d = testing::fullSoftIron();
    auto raw = testing::distort(testing::spiralDirections(3000), kField, d, 0.01 * kField);
    const auto spikes = testing::injectSpikes(raw, 0.05, kField);
    const auto fit = fitEllipsoid(raw);
    ASSERT_TRUE(fit.diagnostics.ok()) << fit.diagnostics.message;
    std::size_t injected = 0, caught = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        injected += spikes[i];
        caught += spikes[i] && !fit.diagnostics.inlier[i];
    }
    std::printf("spikes injected %zu, rejected as outliers %zu, all outliers %zu\n", injected,
                caught, fit.diagnostics.outliers);
    EXPECT_GE(double(caught), 0.95 * double(injected));  // the rest lie near the ellipsoid
    EXPECT_LT(fit.diagnostics.outliers, injected + raw.size() / 100);
    const Errors e = compare(fit.model, d.truthModel(kField), "5 % spikes");
    EXPECT_LT(e.softIron, 0.005);
    EXPECT_LT(e.offset, 0.005);
}

TEST(EllipsoidFit, HeadingErrorAfterCalibrationOverALevelTurn) {
    const auto d = testing::fullSoftIron();
    const double inclination = units::degToRad(31.9);
    const auto dance = testing::tumble(4000, kField, inclination, d, 0.2);
    const auto fit = fitEllipsoid(dance.mag);
    ASSERT_TRUE(fit.diagnostics.ok());
    // A level 360 deg turn, measured with noise, corrected with the fit.
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.2);
    const Vector3d earth = testing::nedField(kField, inclination);
    double sumSq = 0, sumSqRaw = 0;
    const int steps = 720;
    for (int k = 0; k < steps; ++k) {
        const double psi = 2 * std::numbers::pi * k / steps;
        const Matrix3d r = quat::toRotationMatrix(quat::fromEuler(0.0, 0.0, psi));
        const Vector3d raw =
            d.apply(r.transpose() * earth) + Vector3d(noise(rng), noise(rng), noise(rng));
        const double e =
            std::remainder(levelHeading(fit.model.apply(raw)) - psi, 2 * std::numbers::pi);
        const double eRaw = std::remainder(levelHeading(raw) - psi, 2 * std::numbers::pi);
        sumSq += e * e;
        sumSqRaw += eRaw * eRaw;
    }
    const double rms = units::radToDeg(std::sqrt(sumSq / steps));
    const double rmsRaw = units::radToDeg(std::sqrt(sumSqRaw / steps));
    std::printf("level turn heading error: %.4f deg RMS calibrated, %.4f deg RMS raw\n", rms,
                rmsRaw);
    // The README: 0.30 deg RMS after calibration, 18.2 deg uncalibrated.
    EXPECT_NEAR(rms, 0.30, 0.005);
    EXPECT_NEAR(rmsRaw, 18.2, 0.05);
}

TEST(DiagonalFit, RecoversADiagonalDistortionInEquationOneForm) {
    testing::Distortion d;
    d.softIron = Vector3d(1.06, 0.94, 1.01).asDiagonal();
    d.hardIron = Vector3d(-8, 14, 5);
    const auto raw = testing::distort(testing::spiralDirections(3000), kField, d, 0.01 * kField);
    const auto fit = fitDiagonal(raw);
    ASSERT_TRUE(fit.diagnostics.ok()) << fit.diagnostics.message;
    const EllipsoidModel truth = d.truthModel(kField);
    const Vector3d scaleTruth = truth.softIron.diagonal();
    const Vector3d offsetTruth = -scaleTruth.cwiseProduct(d.hardIron);
    const double sErr =
        (fit.model.scale - scaleTruth).cwiseQuotient(scaleTruth).cwiseAbs().maxCoeff();
    const double bErr = (fit.model.offset - offsetTruth).norm() / kField;
    std::printf("diagonal fit: S = (%.4f %.4f %.4f), S error %.3f %%, B error %.3f %% of F\n",
                fit.model.scale[0], fit.model.scale[1], fit.model.scale[2], 100 * sErr, 100 * bErr);
    EXPECT_LT(sErr, 0.005);
    EXPECT_LT(bErr, 0.005);
    // Eq. 1 form and the W (raw - b) form agree.
    const Vector3d m(10, 20, -30);
    EXPECT_TRUE(
        fit.model.apply(m).isApprox(asEllipsoid(fit.model, fit.fieldStrength).apply(m), 1e-12));
}

TEST(DiagonalFit, CostOfDroppingTheOffDiagonalTerms) {
    const auto d = testing::fullSoftIron();
    const auto raw = testing::distort(testing::spiralDirections(3000), kField, d, 0.002 * kField);
    const auto full = fitEllipsoid(raw);
    ASSERT_TRUE(full.diagnostics.ok());
    const auto diag = fitDiagonal(raw, {}, &full.model);
    ASSERT_TRUE(diag.diagnostics.ok());
    // The README: 2.4, 2.9 and 5.2 deg RMS at dips of 0, 31.9 and 60 deg.
    const double readmeDeg[] = {2.4, 2.9, 5.2};
    int k = 0;
    for (double dipDeg : {0.0, 31.9, 60.0}) {
        const auto fullErr = levelTurnHeadingError(
            full.model, [&](const Vector3d& m) { return full.model.apply(m); },
            units::degToRad(dipDeg));
        const auto diagErr = levelTurnHeadingError(
            full.model, [&](const Vector3d& m) { return diag.model.apply(m); },
            units::degToRad(dipDeg));
        std::printf(
            "dip %4.1f deg: heading error full %.4f deg RMS, diagonal %.3f deg RMS "
            "(max %.3f deg); residual diagonal %.2f %% vs full %.2f %%\n",
            dipDeg, units::radToDeg(fullErr.rmsRad), units::radToDeg(diagErr.rmsRad),
            units::radToDeg(diagErr.maxAbsRad), 100 * diag.diagnostics.residualRmsRelative,
            100 * full.diagnostics.residualRmsRelative);
        EXPECT_LT(units::radToDeg(fullErr.rmsRad), 1e-6);
        EXPECT_GT(units::radToDeg(diagErr.rmsRad),
                  0.5);  // 6 % off-diagonal soft iron costs degrees
        EXPECT_NEAR(units::radToDeg(diagErr.rmsRad), readmeDeg[k++], 0.05) << "dip " << dipDeg;
    }
}

TEST(EllipsoidFit, DegenerateInputIsReportedNotCrashed) {
    std::vector<Vector3d> planar;
    for (int i = 0; i < 500; ++i)
        planar.emplace_back(40 * std::cos(i * 0.05), 40 * std::sin(i * 0.05), 5.0);
    const auto fit = fitEllipsoid(planar);
    std::printf("planar data: status %s (%s), conditioning %.2e\n",
                toString(fit.diagnostics.status), fit.diagnostics.message.c_str(),
                fit.diagnostics.conditioning);
    EXPECT_EQ(fit.diagnostics.status, FitStatus::Degenerate);
    EXPECT_TRUE(fit.model.softIron.allFinite());
    const auto few = fitEllipsoid(std::vector<Vector3d>(5, Vector3d(1, 2, 3)));
    EXPECT_EQ(few.diagnostics.status, FitStatus::TooFewSamples);
    const auto empty = fitEllipsoid({});
    EXPECT_FALSE(empty.diagnostics.ok());
}

}  // namespace
}  // namespace imu::calibration
