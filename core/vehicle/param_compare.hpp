#pragma once
// A parameter file against the values a device reported: which entries it already holds, which
// differ, which names it does not have, and which of its parameters the file leaves out. The GUI
// editor's Load and `imustation-cli param load|diff` share it.
#include <map>
#include <string>
#include <vector>

#include "vehicle/param_file.hpp"
#include "vehicle/vehicle_state.hpp"

namespace imu::vehicle {

struct ParameterDifference {
    std::string name;
    float device = 0;
    float file = 0;
    uint8_t type = mavlink::MAV_PARAM_TYPE_REAL32;  // the device's (what a PARAM_SET carries)
};

struct ParameterComparison {
    std::vector<std::string> same;            // file order
    std::vector<ParameterDifference> differ;  // file order
    std::vector<std::string> unknown;         // in the file, not on the device
    std::vector<std::string> notInFile;       // on the device, not in the file (by name)
};

// Values compare exactly (a saved file holds 9 significant digits: a float round-trips).
ParameterComparison compareParameters(const std::vector<ParameterFileEntry>& file,
                                      const std::map<std::string, ParameterEntry>& device);

}  // namespace imu::vehicle
