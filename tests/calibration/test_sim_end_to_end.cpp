// End to end with the project's GY-85 simulator: its tumble profile with random hard and soft iron,
// quantised counts and noise; the calibration against the simulator's own truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../support/sim_magcal_input.hpp"
#include "calibration/mag_calibration.hpp"
#include "math/units.hpp"
#include "sim/simulator.hpp"

namespace imu::calibration {
namespace {

TEST(SimEndToEnd, TumbleCalibratesAgainstTheSimulatorsTruth) {
    sim::SimConfig config;
    config.durationS = 60;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    const MagCalInput in = testing_support::simulatedMagCalInput(simulator, config);
    const MagCalReport r = calibrateMagnetometer(in);
    const Eigen::Vector3d earth = config.earthFieldNedUt;

    const auto& truth = simulator.sensor().distortion();
    EllipsoidModel truthModel;
    const Eigen::Matrix3d w = truth.magSoftIron.inverse();
    const double s = std::cbrt(w.determinant());
    truthModel.softIron = w / s;
    truthModel.offset = truth.magHardIronUt;
    truthModel.fieldStrength = earth.norm() / s;
    const double softErr =
        (r.ellipsoid.model.softIron - truthModel.softIron).norm() / truthModel.softIron.norm();
    const double offErr = (r.ellipsoid.model.offset - truthModel.offset).norm() / earth.norm();
    const auto heading = levelTurnHeadingError(
        truthModel, [&](const Eigen::Vector3d& m) { return r.ellipsoid.model.apply(m); },
        in.expected->inclinationRad);
    std::printf(
        "simulator tumble: verdict '%s', coverage %.0f %%, residual %.3f uT, soft-iron "
        "error %.3f %%, offset error %.3f %% of F, heading %.3f deg RMS\n",
        toString(r.verdict), 100 * r.coverage.coveredFraction,
        r.ellipsoidQuality.residualRmsMicroTesla, 100 * softErr, 100 * offErr,
        units::radToDeg(heading.rmsRad));
    for (const auto& i : r.issues)
        std::printf("    %s: %s\n", toString(i.verdict), i.reason.c_str());
    // The README's figures, at the precision printed: W within 0.018 %, b within 0.013 %,
    // heading 0.009 deg RMS.
    EXPECT_LT(softErr, 0.000185);
    EXPECT_LT(offErr, 0.000135);
    EXPECT_LT(units::radToDeg(heading.rmsRad), 0.0095);
}

TEST(SimEndToEnd, OneAxisProfileIsNotGood) {
    sim::SimConfig config;
    config.durationS = 30;
    sim::Simulator simulator(sim::ProfileKind::OneAxis, config, 7);
    MagCalInput in = testing_support::simulatedMagCalInput(simulator, config);
    in.accel.clear();  // magnetometer only
    in.expected.reset();
    const MagCalReport r = calibrateMagnetometer(in);
    std::printf("simulator oneaxis: verdict '%s', coverage %.0f %%, thickness %.3f\n",
                toString(r.verdict), 100 * r.coverage.coveredFraction, r.sampleThickness);
    EXPECT_EQ(r.verdict, MagVerdict::InsufficientCoverage);
}

}  // namespace
}  // namespace imu::calibration
