#pragma once
// Decoded telemetry as the vehicle state takes it: one struct per MAVLink message the ground
// station uses, already converted to SI units (the protocol adapter does the unit work).
#include <array>
#include <cstdint>
#include <string>

#include "math/quaternion.hpp"
#include "protocol/enums.hpp"

namespace imu::vehicle {

using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

// MAVLink message ids, for the inspector and the series names.
namespace msgid {
inline constexpr uint32_t kHeartbeat = 0;
inline constexpr uint32_t kSysStatus = 1;
inline constexpr uint32_t kParamValue = 22;
inline constexpr uint32_t kGpsRawInt = 24;
inline constexpr uint32_t kScaledImu = 26;
inline constexpr uint32_t kRawImu = 27;
inline constexpr uint32_t kAttitude = 30;
inline constexpr uint32_t kAttitudeQuaternion = 31;
inline constexpr uint32_t kCommandAck = 77;
inline constexpr uint32_t kStatusText = 253;
}  // namespace msgid

struct HeartbeatInput {
    uint8_t type = 0;
    uint8_t autopilot = 0;
    uint8_t baseMode = 0;
    uint8_t systemStatus = 0;
    uint32_t customMode = 0;
};

struct SysStatusInput {
    uint32_t sensorsPresent = 0;  // MAV_SYS_STATUS_SENSOR bits
    uint32_t sensorsEnabled = 0;
    uint32_t sensorsHealth = 0;
    double loadFraction = 0;  // 0..1
};

// ATTITUDE_QUATERNION (preferred) or ATTITUDE (Euler only: the quaternion is built from it).
struct AttitudeInput {
    double timeBootS = 0;
    Quat q = quat::identity<double>();  // body FRD to earth NED
    Vec3 bodyRate = Vec3::Zero();       // rad/s
};

struct ScaledImuInput {
    double timeBootS = 0;
    Vec3 accel = Vec3::Zero();  // m/s^2, specific force, body FRD
    Vec3 gyro = Vec3::Zero();   // rad/s
    Vec3 mag = Vec3::Zero();    // uT, calibrated
};

struct RawImuInput {
    double timeS = 0;
    std::array<int16_t, 3> accel{};  // sensor counts
    std::array<int16_t, 3> gyro{};
    std::array<int16_t, 3> mag{};
};

struct GpsInput {
    double timeS = 0;  // receiver time of the fix (time_usec / 1e6)
    int fixType = 0;   // GPS_FIX_TYPE: 0 no GPS, 1 no fix, 2 2D, 3 3D
    int satellites = 0;
    double hdop = -1;  // < 0: unknown
    double latDeg = 0;
    double lonDeg = 0;
    double altM = 0;       // above mean sea level
    double speedMps = 0;   // ground speed
    double courseRad = 0;  // course over ground, from north, clockwise
    bool hasFix() const { return fixType >= 2; }
};

struct StatusTextInput {
    int severity = 6;  // MAV_SEVERITY
    std::string text;
};

struct ParamValueInput {
    std::string name;  // up to 16 characters
    float value = 0;
    uint8_t type = mavlink::MAV_PARAM_TYPE_REAL32;
    uint16_t count = 0;
    uint16_t index = 0;
};

struct CommandAckInput {
    uint16_t command = 0;  // MAV_CMD
    uint8_t result = 0;    // MAV_RESULT, 0 = accepted
    uint8_t progress = 0;  // %
};

// Optional: the EKF's gyro bias if the firmware streams it (e.g. as a named float vector).
struct GyroBiasInput {
    double timeS = 0;
    Vec3 bias = Vec3::Zero();  // rad/s
};

}  // namespace imu::vehicle
