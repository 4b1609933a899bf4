#pragma once
// MAVLink enums and constants used by this project (common.xml and ardupilotmega.xml), spelled
// as in the XML so they can be looked up in the MAVLink documentation.
#include <cstdint>

namespace imu::mavlink {

enum MavCmd : std::uint16_t {
    MAV_CMD_PREFLIGHT_CALIBRATION = 241,
    MAV_CMD_PREFLIGHT_STORAGE = 245,  // param1: 0 read, 1 write, 2 reset to defaults
    MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN = 246,
    MAV_CMD_SET_MESSAGE_INTERVAL =
        511,  // param1 message id, param2 interval us (-1 off, 0 default)
    MAV_CMD_REQUEST_MESSAGE = 512,
    MAV_CMD_DO_START_MAG_CAL = 42424,  // ardupilotmega
    MAV_CMD_DO_ACCEPT_MAG_CAL = 42425,
    MAV_CMD_DO_CANCEL_MAG_CAL = 42426,
};

enum PreflightStorageAction : std::uint8_t {
    PREFLIGHT_STORAGE_READ = 0,
    PREFLIGHT_STORAGE_WRITE = 1,
    PREFLIGHT_STORAGE_RESET_DEFAULTS = 2,
};

enum MavResult : std::uint8_t {
    MAV_RESULT_ACCEPTED = 0,
    MAV_RESULT_TEMPORARILY_REJECTED = 1,
    MAV_RESULT_DENIED = 2,
    MAV_RESULT_UNSUPPORTED = 3,
    MAV_RESULT_FAILED = 4,
    MAV_RESULT_IN_PROGRESS = 5,
    MAV_RESULT_CANCELLED = 6,
};

enum MavParamType : std::uint8_t {
    MAV_PARAM_TYPE_UINT8 = 1,
    MAV_PARAM_TYPE_INT8 = 2,
    MAV_PARAM_TYPE_UINT16 = 3,
    MAV_PARAM_TYPE_INT16 = 4,
    MAV_PARAM_TYPE_UINT32 = 5,
    MAV_PARAM_TYPE_INT32 = 6,
    MAV_PARAM_TYPE_UINT64 = 7,
    MAV_PARAM_TYPE_INT64 = 8,
    MAV_PARAM_TYPE_REAL32 = 9,
    MAV_PARAM_TYPE_REAL64 = 10,
};

enum GpsFixType : std::uint8_t {
    GPS_FIX_TYPE_NO_GPS = 0,
    GPS_FIX_TYPE_NO_FIX = 1,
    GPS_FIX_TYPE_2D_FIX = 2,
    GPS_FIX_TYPE_3D_FIX = 3,
    GPS_FIX_TYPE_DGPS = 4,
    GPS_FIX_TYPE_RTK_FLOAT = 5,
    GPS_FIX_TYPE_RTK_FIXED = 6,
    GPS_FIX_TYPE_STATIC = 7,
    GPS_FIX_TYPE_PPP = 8,
};

enum MavType : std::uint8_t {
    MAV_TYPE_GENERIC = 0,
    MAV_TYPE_GCS = 6,
    MAV_TYPE_GPS = 14,
    MAV_TYPE_ONBOARD_CONTROLLER = 18,
};

enum MavAutopilot : std::uint8_t {
    MAV_AUTOPILOT_GENERIC = 0,
    MAV_AUTOPILOT_ARDUPILOTMEGA = 3,
    MAV_AUTOPILOT_INVALID = 8,  // not a flight controller (ground stations, sensors)
    MAV_AUTOPILOT_PX4 = 12,
};

enum MavState : std::uint8_t {
    MAV_STATE_UNINIT = 0,
    MAV_STATE_BOOT = 1,
    MAV_STATE_CALIBRATING = 2,
    MAV_STATE_STANDBY = 3,
    MAV_STATE_ACTIVE = 4,
    MAV_STATE_CRITICAL = 5,
    MAV_STATE_EMERGENCY = 6,
    MAV_STATE_POWEROFF = 7,
};

enum MavModeFlag : std::uint8_t {
    MAV_MODE_FLAG_CUSTOM_MODE_ENABLED = 1,
    MAV_MODE_FLAG_TEST_ENABLED = 2,
};

enum MavSeverity : std::uint8_t {
    MAV_SEVERITY_EMERGENCY = 0,
    MAV_SEVERITY_ALERT = 1,
    MAV_SEVERITY_CRITICAL = 2,
    MAV_SEVERITY_ERROR = 3,
    MAV_SEVERITY_WARNING = 4,
    MAV_SEVERITY_NOTICE = 5,
    MAV_SEVERITY_INFO = 6,
    MAV_SEVERITY_DEBUG = 7,
};

enum MagCalStatus : std::uint8_t {
    MAG_CAL_NOT_STARTED = 0,
    MAG_CAL_WAITING_TO_START = 1,
    MAG_CAL_RUNNING_STEP_ONE = 2,
    MAG_CAL_RUNNING_STEP_TWO = 3,
    MAG_CAL_SUCCESS = 4,
    MAG_CAL_FAILED = 5,
    MAG_CAL_BAD_ORIENTATION = 6,
    MAG_CAL_BAD_RADIUS = 7,
};

// SYS_STATUS onboard_control_sensors_* bits.
enum MavSysStatusSensor : std::uint32_t {
    MAV_SYS_STATUS_SENSOR_3D_GYRO = 0x01,
    MAV_SYS_STATUS_SENSOR_3D_ACCEL = 0x02,
    MAV_SYS_STATUS_SENSOR_3D_MAG = 0x04,
    MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE = 0x08,
    MAV_SYS_STATUS_SENSOR_DIFFERENTIAL_PRESSURE = 0x10,
    MAV_SYS_STATUS_SENSOR_GPS = 0x20,
    MAV_SYS_STATUS_SENSOR_OPTICAL_FLOW = 0x40,
    MAV_SYS_STATUS_SENSOR_VISION_POSITION = 0x80,
    MAV_SYS_STATUS_SENSOR_LASER_POSITION = 0x100,
    MAV_SYS_STATUS_SENSOR_EXTERNAL_GROUND_TRUTH = 0x200,
    MAV_SYS_STATUS_SENSOR_ANGULAR_RATE_CONTROL = 0x400,
    MAV_SYS_STATUS_SENSOR_ATTITUDE_STABILIZATION = 0x800,
    MAV_SYS_STATUS_SENSOR_3D_GYRO2 = 0x20000,
    MAV_SYS_STATUS_SENSOR_3D_ACCEL2 = 0x40000,
    MAV_SYS_STATUS_SENSOR_3D_MAG2 = 0x80000,
    MAV_SYS_STATUS_SENSOR_AHRS = 0x200000,
    MAV_SYS_STATUS_LOGGING = 0x1000000,
    MAV_SYS_STATUS_PREARM_CHECK = 0x10000000,
};

// MAV_COMPONENT ids this project uses.
enum MavComponent : std::uint8_t {
    MAV_COMP_ID_ALL = 0,
    MAV_COMP_ID_AUTOPILOT1 = 1,
    MAV_COMP_ID_MISSIONPLANNER = 190,
    MAV_COMP_ID_IMU = 200,
};

inline constexpr std::uint8_t kMavlinkVersion = 3;  // HEARTBEAT.mavlink_version

}  // namespace imu::mavlink
