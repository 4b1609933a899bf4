#pragma once
// What to do when a serial port cannot be opened, the first problem of every Linux ground
// station user: which group owns the port and the command that adds the user to it (permission
// denied), or that another program (often ModemManager) holds it (busy).
#include <string>

#include "link/link_failure.hpp"

namespace imu::link {

// The udev rule shipped with the project (resources/udev), named in the busy hint.
inline constexpr const char* kUdevRuleName = "99-imustation.rules";

// One or two sentences for the user; empty for other failures.
std::string serialAccessHint(const std::string& path, LinkFailure failure);

}  // namespace imu::link
