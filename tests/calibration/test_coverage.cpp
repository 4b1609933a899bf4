// Equal-area cells and the coverage report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "calibration/sphere_coverage.hpp"
#include "math/units.hpp"
#include "synthetic_mag.hpp"

namespace imu::calibration {
namespace {

TEST(SphereCells, EqualAreaCells) {
    for (int n : {80, 100, 200}) {
        const SphereCells cells(n);
        ASSERT_EQ(cells.cellCount(), n);
        std::mt19937 rng(1);
        std::normal_distribution<double> g(0, 1);
        std::vector<int> counts(static_cast<std::size_t>(n), 0);
        const int samples = 400000;
        for (int i = 0; i < samples; ++i)
            ++counts[std::size_t(cells.cellOf(Eigen::Vector3d(g(rng), g(rng), g(rng))))];
        const double expected = double(samples) / n;
        double worst = 0;
        for (int c : counts) worst = std::max(worst, std::abs(c / expected - 1));
        std::printf("%d cells: worst cell area deviation %.2f %% (Monte Carlo, %d samples)\n", n,
                    100 * worst, samples);
        EXPECT_LT(worst, 4.5 / std::sqrt(expected));  // 4.5 sigma of the Monte Carlo count
        for (int c = 0; c < n; ++c) EXPECT_EQ(cells.cellOf(cells.cellCenter(c)), c);
    }
}

TEST(Coverage, FullSphereIsCovered) {
    const auto report = computeCoverage(testing::spiralDirections(3000));
    std::printf("full spiral: %.1f %% covered\n", 100 * report.coveredFraction);
    EXPECT_GT(report.coveredFraction, 0.97);
    EXPECT_TRUE(report.missing.empty());
}

TEST(Coverage, HalfSphereNamesTheMissingFaces) {
    // Directions with z >= 0: the field was never seen along the top (-z).
    const auto report =
        computeCoverage(testing::spiralDirections(3000, 0.5), {}, units::degToRad(31.9));
    std::printf("half sphere: %.1f %% covered, missing:\n", 100 * report.coveredFraction);
    for (const auto& m : report.missing)
        std::printf("  %s %.0f %%: %s\n", toString(m.face), 100 * m.missingFraction,
                    m.hint.c_str());
    EXPECT_LT(report.coveredFraction, 0.55);
    ASSERT_FALSE(report.missing.empty());
    EXPECT_EQ(report.missing.front().face, BodyFace::Top);
    EXPECT_NE(report.missing.front().hint.find("upside down"), std::string::npos);
    EXPECT_NE(report.missing.front().hint.find("32 deg below"), std::string::npos);
}

TEST(Coverage, OneAxisRotationHasNoSpreadAlongThatAxis) {
    std::vector<Eigen::Vector3d> ring;
    for (int i = 0; i < 1000; ++i)
        ring.emplace_back(0.85 * std::cos(i * 0.01), -0.85 * std::sin(i * 0.01), 0.53);
    const auto report = computeCoverage(ring);
    std::printf("level turn: %.1f %% covered, spread x %.2f y %.2f z %.2f\n",
                100 * report.coveredFraction, report.axisSpread.spread[0],
                report.axisSpread.spread[1], report.axisSpread.spread[2]);
    EXPECT_LT(report.axisSpread.spread[2], 1e-9);
    EXPECT_GT(report.axisSpread.spread[0], 0.5);
    EXPECT_LT(report.coveredFraction, 0.2);
}

}  // namespace
}  // namespace imu::calibration
