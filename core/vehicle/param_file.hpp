#pragma once
// Parameter files in QGroundControl's text layout, one parameter a line:
//   <sysid> <compid> <NAME> <value> <type>      (tab separated; '#' starts a comment)
// Loading also accepts the short form "NAME value". Bad lines are reported and skipped.
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/enums.hpp"

namespace imu::vehicle {

struct ParameterFileEntry {
    std::string name;
    float value = 0;
    uint8_t type = mavlink::MAV_PARAM_TYPE_REAL32;
};

struct ParameterFileResult {
    std::vector<ParameterFileEntry> entries;
    std::vector<std::string> errors;  // "file:line: what"
    bool opened = false;
};

bool saveParameterFile(const std::string& path, const std::vector<ParameterFileEntry>& entries,
                       std::string& error);
ParameterFileResult loadParameterFile(const std::string& path);
ParameterFileResult parseParameterText(const std::string& text, const std::string& sourceName);

}  // namespace imu::vehicle
