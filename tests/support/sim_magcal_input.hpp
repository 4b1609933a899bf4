#pragma once
// A magnetometer calibration input recorded from the simulator: every sample of a profile, with
// the accelerometer, and the expected field strength and inclination of the simulated earth.
#include <cmath>

#include "calibration/mag_calibration.hpp"
#include "sim/simulator.hpp"

namespace testing_support {

inline imu::calibration::MagCalInput simulatedMagCalInput(imu::sim::Simulator& simulator,
                                                          const imu::sim::SimConfig& config) {
    imu::calibration::MagCalInput in;
    imu::sim::SimStep step;
    while (simulator.next(step)) {
        in.mag.push_back(step.imu.mag);
        in.magValid.push_back(step.imu.magValid);
        in.accel.push_back(step.imu.accel);
    }
    const Eigen::Vector3d e = config.earthFieldNedUt;
    in.expected = imu::calibration::ExpectedField{e.norm(), std::atan2(e[2], e.head<2>().norm())};
    return in;
}

}  // namespace testing_support
