// GY-85 model: noise against the datasheet figures, quantisation, range limits, overflow,
// distortions, reproducibility.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "sim/gy85_model.hpp"
#include "sim/simulator.hpp"

using namespace imu;
using namespace imu::sim;
using Vec3 = quat::Vec3<double>;

namespace {

const Vec3 kField(38.77, -1.18, 24.15);

struct Stats {
    double mean[3] = {0, 0, 0}, rms[3] = {0, 0, 0};
};

template <typename Get>
Stats statsOf(Gy85Model& model, const TruthState& truth, int n, double dt, Get get) {
    std::vector<std::array<double, 3>> v;
    for (int k = 0; k < n; ++k) {
        TruthState s = truth;
        s.t = k * dt;
        const RawCounts c = model.sample(s, dt);
        v.push_back(get(c));
    }
    Stats st;
    for (int i = 0; i < 3; ++i) {
        for (const auto& x : v) st.mean[i] += x[i] / n;
        for (const auto& x : v) st.rms[i] += (x[i] - st.mean[i]) * (x[i] - st.mean[i]) / (n - 1);
        st.rms[i] = std::sqrt(st.rms[i]);
    }
    return st;
}

// White noise of sigma plus rounding to the nearest count: sqrt(sigma^2 + 1/12) counts rms.
double quantisedSigma(double sigmaCounts) {
    return std::sqrt(sigmaCounts * sigmaCounts + 1.0 / 12);
}

TEST(Gy85Noise, MatchesTheDatasheetFiguresAt100Hz) {
    Gy85Config cfg;
    cfg.gyroBiasRandomWalk = 0;  // pure white noise for the statistics
    Gy85Model model(cfg, kField, 7);
    const TruthState level;
    const int n = 40000;
    const double dt = 0.01;
    const Stats g = statsOf(model, level, n, dt, [](const RawCounts& c) {
        return std::array<double, 3>{double(c.gyro[0]), double(c.gyro[1]), double(c.gyro[2])};
    });
    const Stats a = statsOf(model, level, n, dt, [](const RawCounts& c) {
        return std::array<double, 3>{double(c.accel[0]), double(c.accel[1]), double(c.accel[2])};
    });
    const Stats m = statsOf(model, level, n, dt, [](const RawCounts& c) {
        return std::array<double, 3>{double(c.mag[0]), double(c.mag[1]), double(c.mag[2])};
    });
    const double gyroSigma = gy85::itg3205::kNoiseDensityRadSPerRtHz * std::sqrt(50.0) /
                             units::kRadPerDeg * gy85::itg3205::kLsbPerDegPerSecond;
    const double magSigma = gy85::hmc5883l::kNoiseMicroTesla * gy85::hmc5883l::kLsbPerMicroTesla;
    std::printf(
        "gyro  rms counts %.3f %.3f %.3f (= %.3f deg/s), model %.3f (datasheet 0.2 deg/s "
        "= %.2f LSB + quantisation)\n",
        g.rms[0], g.rms[1], g.rms[2], g.rms[0] / gy85::itg3205::kLsbPerDegPerSecond,
        quantisedSigma(gyroSigma), 0.2 * gy85::itg3205::kLsbPerDegPerSecond);
    std::printf("accel rms counts %.3f %.3f %.3f, model %.3f X/Y %.3f Z (datasheet 0.75 LSB X/Y)\n",
                a.rms[0], a.rms[1], a.rms[2], quantisedSigma(gy85::adxl345::kNoiseLsbXY),
                quantisedSigma(gy85::adxl345::kNoiseLsbZ));
    std::printf(
        "mag   rms counts %.3f %.3f %.3f (= %.3f uT), model %.3f (datasheet 2 mG = 0.2 uT)\n",
        m.rms[0], m.rms[1], m.rms[2], m.rms[0] / gy85::hmc5883l::kLsbPerMicroTesla,
        quantisedSigma(magSigma));
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(g.rms[i], quantisedSigma(gyroSigma), 0.03 * quantisedSigma(gyroSigma));
        const double az =
            quantisedSigma(i == 2 ? gy85::adxl345::kNoiseLsbZ : gy85::adxl345::kNoiseLsbXY);
        EXPECT_NEAR(a.rms[i], az, 0.03 * az);
        EXPECT_NEAR(m.rms[i], quantisedSigma(magSigma), 0.03 * quantisedSigma(magSigma));
    }
    // Per-sample gyro noise about 0.2 deg/s at 100 Hz.
    EXPECT_NEAR(g.rms[0] / gy85::itg3205::kLsbPerDegPerSecond, 0.2, 0.03);
    // Mean of the gyro is its turn-on bias.
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(g.mean[i] / gy85::itg3205::kLsbPerDegPerSecond * units::kRadPerDeg,
                    model.distortion().gyroBiasRadS[i], 2e-4);
}

TEST(Gy85Quantisation, IdealSensorGivesTheRoundedTruth) {
    Gy85Model model(Gy85Config::ideal(), kField, 1);
    TruthState s;
    s.attitude = quat::fromEuler(0.3, -0.2, 1.1);
    s.bodyRate = Vec3(0.1, -0.7, 2.5);
    const RawCounts c = model.sample(s, 0.01);
    const Vec3 f = quat::rotateEarthToBody(s.attitude, Vec3(0, 0, -units::kStandardGravity));
    const Vec3 m = quat::rotateEarthToBody(s.attitude, kField);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(c.gyro[i], std::lround(s.bodyRate[i] / units::kRadPerDeg *
                                         gy85::itg3205::kLsbPerDegPerSecond));
        EXPECT_EQ(c.accel[i],
                  std::lround(f[i] / units::kStandardGravity * gy85::adxl345::kLsbPerG));
        EXPECT_EQ(c.mag[i], std::lround(m[i] * gy85::hmc5883l::kLsbPerMicroTesla));
    }
    const ImuSample<double> si = Gy85Model::toSi(0, c);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(si.gyro[i], s.bodyRate[i],
                    0.5 / gy85::itg3205::kLsbPerDegPerSecond * units::kRadPerDeg + 1e-15);
        EXPECT_NEAR(si.accel[i], f[i],
                    0.5 / gy85::adxl345::kLsbPerG * units::kStandardGravity + 1e-12);
        EXPECT_NEAR(si.mag[i], m[i], 0.5 / gy85::hmc5883l::kLsbPerMicroTesla + 1e-12);
        // SI values are whole multiples of one LSB.
        const double lsbs = si.mag[i] * gy85::hmc5883l::kLsbPerMicroTesla;
        EXPECT_NEAR(lsbs, std::round(lsbs), 1e-9);
    }
    EXPECT_TRUE(si.magValid);
}

TEST(Gy85Quantisation, LevelAtRestReadsMinusG) {
    Gy85Model model(Gy85Config::ideal(), kField, 1);
    const RawCounts c = model.sample(TruthState{}, 0.01);
    EXPECT_EQ(c.accel[0], 0);
    EXPECT_EQ(c.accel[1], 0);
    EXPECT_EQ(c.accel[2], -256);
    EXPECT_NEAR(Gy85Model::toSi(0, c).accel[2], -units::kStandardGravity, 1e-12);
}

TEST(Gy85Range, MagnetometerOverflowReadsMinus4096) {
    // 300 uT north is 3270 counts on X: beyond 2047.
    Gy85Model model(Gy85Config::ideal(), Vec3(300, 0, 20), 1);
    const RawCounts c = model.sample(TruthState{}, 0.01);
    EXPECT_EQ(c.mag[0], gy85::hmc5883l::kOverflow);
    EXPECT_NE(c.mag[2], gy85::hmc5883l::kOverflow);
    EXPECT_TRUE(c.magOverflow());
    EXPECT_FALSE(Gy85Model::toSi(0, c).magValid);
    // Negative overflow too.
    Gy85Model neg(Gy85Config::ideal(), Vec3(0, -200, 20), 1);
    EXPECT_EQ(neg.sample(TruthState{}, 0.01).mag[1], gy85::hmc5883l::kOverflow);
}

TEST(Gy85Range, GyroAndAccelerometerSaturate) {
    Gy85Model model(Gy85Config::ideal(), kField, 1);
    TruthState s;
    s.bodyRate = Vec3(units::degToRad(3000), units::degToRad(-3000), 0);
    s.linearAccelNed = Vec3(200, -200, 0);  // 20 g
    const RawCounts c = model.sample(s, 0.01);
    EXPECT_EQ(c.gyro[0], 32767);
    EXPECT_EQ(c.gyro[1], -32768);
    EXPECT_EQ(c.accel[0], gy85::adxl345::kMaxCount);
    EXPECT_EQ(c.accel[1], gy85::adxl345::kMinCount);
}

TEST(Gy85Distortion, IronRemovalWithTheTruthRecoversTheField) {
    Gy85Config cfg;
    cfg.magNoiseUt = 0;
    Gy85Model model(cfg, kField, 11);
    const Gy85Distortion& d = model.distortion();
    EXPECT_TRUE(d.magSoftIron.isApprox(d.magSoftIron.transpose()));
    EXPECT_GT(d.magHardIronUt.norm(), 1.0);
    for (int k = 0; k < 50; ++k) {
        TruthState s;
        s.attitude = quat::fromEuler(0.1 * k, 0.05 * k - 1.2, 0.3 * k);
        const RawCounts c = model.sample(s, 0.01);
        const Vec3 cal = model.removeIron(Gy85Model::toSi(0, c).mag);
        const Vec3 truth = quat::rotateEarthToBody(s.attitude, kField);
        EXPECT_LT((cal - truth).norm(), 0.1);  // quantisation only (0.092 uT LSB)
        EXPECT_GT((Gy85Model::toSi(0, c).mag - truth).norm(), 1.0);  // the raw one is distorted
    }
}

TEST(Gy85Distortion, DatasheetWorstCaseStaysInsideTheLimits) {
    for (std::uint64_t seed = 1; seed < 30; ++seed) {
        Gy85Model model(Gy85Config::datasheetWorstCase(), kField, seed);
        const Gy85Distortion& d = model.distortion();
        for (int i = 0; i < 3; ++i) {
            EXPECT_LE(std::abs(d.gyroBiasRadS[i]), units::degToRad(40));
            EXPECT_LE(std::abs(d.gyroMisalignment(i, i) - 1), 0.06);
            for (int j = 0; j < 3; ++j) {
                if (i != j) {
                    EXPECT_LE(std::abs(d.gyroMisalignment(i, j)), 0.02);
                }
            }
        }
        EXPECT_LE(std::abs(d.accelOffset[0]), 0.150 * units::kStandardGravity);
        EXPECT_LE(std::abs(d.accelOffset[2]), 0.250 * units::kStandardGravity);
    }
}

TEST(Gy85Distortion, DisturbanceEpisodeAddsAFieldOnlyInItsWindow) {
    Gy85Config cfg = Gy85Config::ideal();
    cfg.magDisturbances.push_back({2.0, 3.0, Vec3(0, 30, 0)});
    Gy85Model model(cfg, kField, 1);
    TruthState s;
    s.t = 1.0;
    const RawCounts before = model.sample(s, 0.01);
    s.t = 2.5;
    const RawCounts during = model.sample(s, 0.01);
    s.t = 3.0;
    const RawCounts after = model.sample(s, 0.01);
    EXPECT_EQ(before.mag, after.mag);
    EXPECT_NEAR((during.mag[1] - before.mag[1]) / gy85::hmc5883l::kLsbPerMicroTesla, 30, 0.1);
}

TEST(Gy85Distortion, DisturbanceRampFadesInAndOut) {
    const MagDisturbance d{10, 20, Vec3(1, 2, 3), 2.0};
    EXPECT_EQ(magDisturbanceWeight(d, 9.99), 0.0);
    EXPECT_EQ(magDisturbanceWeight(d, 10.0), 0.0);
    EXPECT_NEAR(magDisturbanceWeight(d, 11.0), 0.5, 1e-12);
    EXPECT_EQ(magDisturbanceWeight(d, 15.0), 1.0);
    EXPECT_NEAR(magDisturbanceWeight(d, 19.0), 0.5, 1e-12);
    EXPECT_EQ(magDisturbanceWeight(d, 20.0), 0.0);
    const MagDisturbance step{10, 20, Vec3(1, 2, 3)};  // no ramp: the old step episode
    EXPECT_EQ(magDisturbanceWeight(step, 10.0), 1.0);
    EXPECT_EQ(magDisturbanceWeight(step, 19.999), 1.0);
    const MagDisturbance periodic{10, 20, Vec3(1, 2, 3), 2.0, 60.0};  // again every minute
    EXPECT_EQ(magDisturbanceWeight(periodic, 9.0), 0.0);
    EXPECT_NEAR(magDisturbanceWeight(periodic, 71.0), 0.5, 1e-9);
    EXPECT_EQ(magDisturbanceWeight(periodic, 6015.0), 1.0);
    EXPECT_EQ(magDisturbanceWeight(periodic, 6025.0), 0.0);
}

TEST(Gy85Bias, RandomWalkDriftsAtTheConfiguredRate) {
    Gy85Config cfg;
    cfg.gyroBiasRandomWalk = units::degToRad(0.01);
    double sq = 0;
    const int runs = 200, steps = 1000;  // 10 s at 100 Hz
    for (int r = 0; r < runs; ++r) {
        Gy85Model model(cfg, kField, 100 + r);
        const Vec3 b0 = model.currentGyroBias();
        for (int k = 0; k < steps; ++k) model.sample(TruthState{}, 0.01);
        sq += (model.currentGyroBias() - b0).squaredNorm() / 3;
    }
    const double measured = std::sqrt(sq / runs),
                 expected = units::degToRad(0.01) * std::sqrt(9.99);
    std::printf("bias random walk after 10 s: %.5f deg/s rms (expected %.5f)\n",
                units::radToDeg(measured), units::radToDeg(expected));
    EXPECT_NEAR(measured, expected, 0.1 * expected);
}

TEST(Gy85Mag, NewReadingEveryNSamples) {
    Gy85Config cfg;
    cfg.magEvery = 4;
    Gy85Model model(cfg, kField, 3);
    int fresh = 0;
    for (int k = 0; k < 100; ++k) {
        const RawCounts c = model.sample(TruthState{}, 0.01);
        fresh += c.magNew;
        EXPECT_EQ(Gy85Model::toSi(0, c).magValid, c.magNew);
    }
    EXPECT_EQ(fresh, 25);
}

}  // namespace
