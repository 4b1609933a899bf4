// The Cortex-M images' sinf and cosf (port/cortexm/float_trig.hpp) against double precision:
// within 1.5e-7 (about 2.5 float ulp at 1) wherever the filter's angles are, within 1e-6 up to
// the reduction's bound, and defined beyond it and for NaN and infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "port/cortexm/float_trig.hpp"

namespace {

using imu::fw::cortexm::cosFloat;
using imu::fw::cortexm::kTrigLargestArgument;
using imu::fw::cortexm::sinFloat;

// The larger |error| of sinFloat(x) and cosFloat(x) against std::sin / std::cos in double.
double errorAt(float x) {
    return std::max(std::abs(double(sinFloat(x)) - std::sin(double(x))),
                    std::abs(double(cosFloat(x)) - std::cos(double(x))));
}

// Largest errorAt over `samples` uniform arguments in [-limit, limit].
double worstError(float limit, int samples, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> argument(-limit, limit);
    double worst = 0;
    for (int i = 0; i < samples; ++i) worst = std::max(worst, errorAt(argument(rng)));
    return worst;
}

TEST(FloatTrig, MatchesDoublePrecisionWhereTheFilterWorks) {
    for (const float limit : {1.0f, 10.0f, 1000.0f}) {
        const double worst = worstError(limit, 200000, 1);
        std::printf("|x| <= %g rad: worst error %.1e\n", limit, worst);
        EXPECT_LE(worst, 1.5e-7) << limit;
    }
    // Every float step near the quadrant edges, where the reduction picks k.
    double worst = 0;
    for (float x = -7.0f; x <= 7.0f; x += 1e-4f) worst = std::max(worst, errorAt(x));
    std::printf("sweep over [-7, 7] rad: worst error %.1e\n", worst);
    EXPECT_LE(worst, 1.5e-7);
}

TEST(FloatTrig, StaysCloseUpToTheReductionsBound) {
    const double worst = worstError(kTrigLargestArgument, 200000, 2);
    std::printf("|x| <= %g rad: worst error %.1e\n", kTrigLargestArgument, worst);
    EXPECT_LE(worst, 1e-6);
}

TEST(FloatTrig, OddEvenAndExactAtZero) {
    for (const float x : {1e-30f, 0.3f, 2.0f, 100.0f}) {
        EXPECT_EQ(sinFloat(-x), -sinFloat(x)) << x;
        EXPECT_EQ(cosFloat(-x), cosFloat(x)) << x;
    }
    EXPECT_EQ(sinFloat(0.0f), 0.0f);
    EXPECT_EQ(cosFloat(0.0f), 1.0f);
    EXPECT_EQ(sinFloat(1e-30f), 1e-30f);
}

TEST(FloatTrig, BeyondTheBoundAndNonFiniteAreDefined) {
    for (const float x : {1e5f, -3e7f, 1e30f, std::numeric_limits<float>::max()}) {
        EXPECT_EQ(sinFloat(x), 0.0f) << x;
        EXPECT_EQ(cosFloat(x), 1.0f) << x;
    }
    constexpr float inf = std::numeric_limits<float>::infinity();
    for (const float x : {inf, -inf, std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_TRUE(std::isnan(sinFloat(x))) << x;
        EXPECT_TRUE(std::isnan(cosFloat(x))) << x;
    }
}

}  // namespace
