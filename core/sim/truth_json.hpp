#pragma once
// The simulator's hidden truth as JSON (imustation-cli simulate --truth-json, imu-sitl
// --truth-out): seed, profile, field, distortions; and the reader of the magnetometer part.
#include <cstdint>
#include <string>
#include <string_view>

#include "geo/result.hpp"
#include "sim/simulator.hpp"

namespace imu::sim {

std::string truthJson(const Simulator& sim);

// What a test or tool reads back from truthJson(): the magnetometer model
// measured = soft_iron * (R^T field) + hard_iron + noise, in uT, body FRD / earth NED.
struct MagTruth {
    std::uint64_t seed = 0;
    std::string profile;
    quat::Vec3<double> earthFieldNedUt = quat::Vec3<double>::Zero();
    quat::Vec3<double> hardIronUt = quat::Vec3<double>::Zero();
    quat::Mat3<double> softIron = quat::Mat3<double>::Identity();
    quat::Mat3<double> softIronInverse = quat::Mat3<double>::Identity();
};
// Errors say what is wrong ("mag_soft_iron_inverse: expected 3 rows of 3 numbers").
geo::Result<MagTruth> readMagTruth(std::string_view json);
geo::Result<MagTruth> readMagTruthFile(const std::string& path);

}  // namespace imu::sim
