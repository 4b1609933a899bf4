#pragma once
// --body frd|flu of the commands that read IMU CSV files: the sensor axes of the input file.
// Inside the project the body frame is FRD; an FLU file (ROS REP-103: x forward, y left, z up; at
// rest and level the accelerometer reads (0, 0, +g)) is turned to FRD on reading by negating y and
// z of the gyro, accelerometer and magnetometer (180 deg about x). The output frame is --frame's.
#include <optional>
#include <string>
#include <vector>

#include "estimation/imu_sample.hpp"

namespace imu::cli {

enum class BodyAxes { Frd, Flu };

inline std::optional<BodyAxes> parseBodyAxes(const std::string& name) {
    if (name == "frd") return BodyAxes::Frd;
    if (name == "flu") return BodyAxes::Flu;
    return std::nullopt;
}

// Converts samples read in `axes` to FRD in place.
inline void toFrd(std::vector<ImuSample<double>>& samples, BodyAxes axes) {
    if (axes == BodyAxes::Frd) return;
    const auto flip = [](quat::Vec3<double>& v) {
        v[1] = -v[1];
        v[2] = -v[2];
    };
    for (auto& s : samples) {
        flip(s.gyro);
        flip(s.accel);
        flip(s.mag);
    }
}

}  // namespace imu::cli
