#include "version.hpp"

namespace imu {
const char* versionString() { return "0.1.0"; }
}  // namespace imu
