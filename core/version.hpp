#pragma once

namespace imu {
const char* versionString();
}  // namespace imu
