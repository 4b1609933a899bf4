#pragma once
// The simulator's hidden truth as JSON (for --truth-json): seed, profile, field, distortions.
#include <string>

#include "sim/simulator.hpp"

namespace imu::sim {

std::string truthJson(const Simulator& sim);

}  // namespace imu::sim
