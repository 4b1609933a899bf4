// units.hpp and the GY-85 description (sensors/gy85.hpp) against the datasheet numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "math/units.hpp"
#include "sensors/gy85.hpp"

using namespace imu;

// Every constant is usable at compile time (the firmware needs them so).
static_assert(units::kStandardGravity == 9.80665);
static_assert(units::standardGravity<float> == 9.80665f);
static_assert(units::radPerDeg<float> == float(units::kRadPerDeg));
static_assert(units::kRadPerDeg * 180.0 == M_PI);
static_assert(gy85::hmc5883l::lsbPerGauss(1) == 1090);

TEST(Units, DegreesAndRadians) {
    EXPECT_DOUBLE_EQ(units::degToRad(180.0), M_PI);
    EXPECT_DOUBLE_EQ(units::radToDeg(M_PI / 2), 90.0);
    EXPECT_DOUBLE_EQ(units::degToRad(90), M_PI / 2);  // whole degrees convert in double
    EXPECT_FLOAT_EQ(units::degToRad(30.0f), float(M_PI / 6));
    EXPECT_NEAR(units::kDegPerRad, 57.295779513, 1e-9);
    EXPECT_NEAR(units::kRadPerDeg, 0.0174532925199, 1e-13);
    EXPECT_DOUBLE_EQ(units::kRadPerDeg * units::kDegPerRad, 1.0);
    EXPECT_NEAR(units::centidegPerRad<double>, 18000.0 / M_PI, 1e-9);
    for (double deg : {-720.0, -45.0, 0.0, 1e-3, 359.99})
        EXPECT_NEAR(units::radToDeg(units::degToRad(deg)), deg, 1e-12);
}

TEST(Units, GravityAndField) {
    EXPECT_EQ(units::kStandardGravity, 9.80665);   // m/s^2 (CGPM 1901)
    EXPECT_EQ(units::kMicroTeslaPerGauss, 100.0);  // 1 G = 1e-4 T
    EXPECT_EQ(units::kNanoTeslaPerMicroTesla, 1000.0);
    EXPECT_EQ(units::kMicroTeslaPerNanoTesla * units::kNanoTeslaPerMicroTesla, 1.0);
    EXPECT_EQ(units::kMilliGPerG, 1000.0);
}

TEST(Gy85, Itg3205) {
    EXPECT_EQ(gy85::itg3205::kLsbPerDegPerSecond, 14.375);
    EXPECT_EQ(gy85::itg3205::kRangeDegPerSecond, 2000.0);
    // The full scale fits the 16-bit output: 2000 * 14.375 = 28750 counts.
    EXPECT_LT(gy85::itg3205::kRangeDegPerSecond * gy85::itg3205::kLsbPerDegPerSecond,
              gy85::itg3205::kMaxCount);
    EXPECT_NEAR(gy85::itg3205::kRadPerSecondPerLsb<double>, 0.00121414208834388, 1e-17);
    EXPECT_EQ(gy85::itg3205::kRadPerSecondPerLsb<float>,
              float(gy85::itg3205::kRadPerSecondPerLsb<double>));
    EXPECT_NEAR(gy85::itg3205::kLsbPerRadPerSecond * gy85::itg3205::kRadPerSecondPerLsb<double>,
                1.0, 1e-15);
    // Datasheet temperature formula: 35 deg C at raw -13200; 280 LSB per deg C.
    EXPECT_EQ(gy85::itg3205::kTempOffsetC, 35.0);
    EXPECT_EQ(gy85::itg3205::kTempRawOffset, 13200.0);
    EXPECT_EQ(gy85::itg3205::kTempLsbPerC, 280.0);
}

TEST(Gy85, Adxl345) {
    using namespace gy85::adxl345;
    EXPECT_EQ(kLsbPerG, 256.0);
    EXPECT_NEAR(1000.0 / kLsbPerG, kMilliGPerLsb, 0.01);  // 3.90625 mg, "3.9 mg/LSB"
    EXPECT_DOUBLE_EQ(kMetresPerSecond2PerLsb<double>, 9.80665 / 256);
    const int ranges[] = {2, 4, 8, 16};
    for (int r = 0; r < kRangeCount; ++r) {
        EXPECT_EQ(kRangeG[r], ranges[r]);
        // Full resolution: 256 LSB/g and one more bit per range (10..13 bits), range in counts.
        EXPECT_EQ(lsbPerG(r, true), 256.0);
        EXPECT_EQ(maxCount(r, true) + 1, int(kRangeG[r] * lsbPerG(r, true)));
        EXPECT_EQ(minCount(r, true), -(maxCount(r, true) + 1));
        // Fixed 10 bits: 256, 128, 64, 32 LSB/g.
        EXPECT_EQ(lsbPerG(r, false), 256.0 / (1 << r));
        EXPECT_EQ(maxCount(r, false), 511);
    }
    EXPECT_EQ(kMinCount, -4096);
    EXPECT_EQ(kMaxCount, 4095);
}

TEST(Gy85, Hmc5883l) {
    using namespace gy85::hmc5883l;
    const int datasheet[] = {1370, 1090, 820, 660, 440, 390, 330, 230};
    const double rangeGauss[] = {0.88, 1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1};
    ASSERT_EQ(kGainCount, 8);
    for (int g = 0; g < kGainCount; ++g) {
        EXPECT_EQ(lsbPerGauss(g), datasheet[g]);
        EXPECT_EQ(kRangeGauss[g], rangeGauss[g]);
        EXPECT_EQ(kMicroTeslaPerLsb<double>[g], 100.0 / datasheet[g]);
        EXPECT_EQ(kMicroTeslaPerLsb<float>[g], float(100.0 / datasheet[g]));
        // Each range fits the 12-bit output (the chip says -4096 beyond it).
        EXPECT_LE(rangeGauss[g] * datasheet[g], kMaxCount + 1.0);
    }
    EXPECT_EQ(lsbPerGauss(-1), 0);
    EXPECT_EQ(lsbPerGauss(8), 0);
    EXPECT_EQ(kDefaultGain, 1);
    EXPECT_EQ(kLsbPerMicroTesla, 10.9);
    EXPECT_EQ(kMinCount, -2048);
    EXPECT_EQ(kMaxCount, 2047);
    EXPECT_EQ(kOverflow, -4096);
}
