#pragma once
// A magnetometer calibration input recorded from the simulator: every sample of a profile, with
// the accelerometer, and the expected field strength and inclination of the simulated earth.
#include <cmath>

#include "calibration/mag_calibration.hpp"
#include "sim/simulator.hpp"

namespace imu::testing_support {

inline calibration::MagCalInput simulatedMagCalInput(sim::Simulator& simulator,
                                                     const sim::SimConfig& config) {
    calibration::MagCalInput in;
    sim::SimStep step;
    while (simulator.next(step)) {
        in.mag.push_back(step.imu.mag);
        in.magValid.push_back(step.imu.magValid);
        in.accel.push_back(step.imu.accel);
    }
    const Eigen::Vector3d e = config.earthFieldNedUt;
    in.expected = calibration::ExpectedField{e.norm(), std::atan2(e[2], e.head<2>().norm())};
    return in;
}

}  // namespace imu::testing_support
