// The README's accuracy table (Estimation > Benchmarks): EKF, Madgwick and Mahony on the
// simulated GY-85, seed 1, calibrated magnetometer, 10 s settling, the same runs as
// bench_estimation_accuracy (sim/simulated_accuracy.hpp). Every cell is held at the precision
// the README prints it (within half a unit of its last digit), and the targets: static at most
// 0.1 deg RMS on every axis, rate table at most 0.5 deg RMS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "math/units.hpp"
#include "sim/simulated_accuracy.hpp"

namespace {

using namespace imu;

// A figure as printed: its value and the unit of its last digit.
struct Printed {
    double value, unit;
};
struct Cell {
    Printed roll, pitch, yaw;
};
struct Row {
    sim::ProfileKind profile;
    double durationS;
    Cell ekf, madgwick, mahony;  // RMS error, deg
};

// README.md, "Benchmarks": | profile | EKF | Madgwick | Mahony |, roll / pitch / yaw.
const Row kTable[] = {
    {sim::ProfileKind::Static,
     120,
     {{0.014, 0.001}, {0.014, 0.001}, {0.012, 0.001}},
     {{0.049, 0.001}, {0.053, 0.001}, {0.063, 0.001}},
     {{0.19, 0.01}, {0.18, 0.01}, {0.26, 0.01}}},
    {sim::ProfileKind::RateTable,
     120,
     {{0.030, 0.001}, {0.031, 0.001}, {0.035, 0.001}},
     {{0.049, 0.001}, {0.051, 0.001}, {0.093, 0.001}},
     {{0.24, 0.01}, {0.20, 0.01}, {0.20, 0.01}}},
    {sim::ProfileKind::Tumble,
     120,
     {{0.072, 0.001}, {0.029, 0.001}, {0.072, 0.001}},
     {{0.73, 0.01}, {0.30, 0.01}, {0.25, 0.01}},
     {{1.05, 0.01}, {0.41, 0.01}, {0.96, 0.01}}},
    {sim::ProfileKind::Drive,
     180,
     {{0.25, 0.01}, {0.26, 0.01}, {0.19, 0.01}},
     {{3.4, 0.1}, {2.1, 0.1}, {2.6, 0.1}},
     {{3.0, 0.1}, {1.9, 0.1}, {1.8, 0.1}}},
};

void expectCell(const estimation::AccuracyReport& r, const Cell& c, const std::string& label) {
    const double roll = imu::units::radToDeg(r.roll.rms), pitch = imu::units::radToDeg(r.pitch.rms),
                 yaw = imu::units::radToDeg(r.yaw.rms);
    std::printf("%-20s RMS roll %.5f pitch %.5f yaw %.5f deg (README %g / %g / %g)\n",
                label.c_str(), roll, pitch, yaw, c.roll.value, c.pitch.value, c.yaw.value);
    EXPECT_NEAR(roll, c.roll.value, c.roll.unit / 2) << label << " roll";
    EXPECT_NEAR(pitch, c.pitch.value, c.pitch.unit / 2) << label << " pitch";
    EXPECT_NEAR(yaw, c.yaw.value, c.yaw.unit / 2) << label << " yaw";
}

TEST(AccuracyTable, MatchesTheReadmeAndMeetsTheTargets) {
    for (const Row& row : kTable) {
        const auto a = sim::simulatedAccuracy(row.profile, row.durationS, 1, 10.0);
        ASSERT_EQ(a.rows.size(), 3u);
        expectCell(a.rows[0].report, row.ekf, a.rows[0].label);
        expectCell(a.rows[1].report, row.madgwick, a.rows[1].label);
        expectCell(a.rows[2].report, row.mahony, a.rows[2].label);
        const auto& ekf = a.rows[0].report;
        const double worstRms =
            imu::units::radToDeg(std::max({ekf.roll.rms, ekf.pitch.rms, ekf.yaw.rms}));
        if (row.profile == sim::ProfileKind::Static) {
            EXPECT_LE(worstRms, 0.1) << "target: static at most 0.1 deg";
        }
        if (row.profile == sim::ProfileKind::RateTable) {
            EXPECT_LE(worstRms, 0.5) << "target: rate table at most 0.5 deg RMS";
        }
    }
}

}  // namespace
