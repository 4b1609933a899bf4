#pragma once
// The firmware's parameter table, one row per parameter: name (MAVLink param_id, at most 16
// chars), type (MAV_PARAM_TYPE), unit, range, default and what it does. The one source the
// firmware (params.hpp), the ground station's parameter editor, the calibration write-back,
// `imustation-cli param` and the tests read. Order = Param order = MAVLink param_index.
// Header-only, constexpr, allocation-free. The MCU images (IMU_FIRMWARE_MCU) compile in only the
// name, range and default: the type, units and descriptions would take flash the STM32 image does
// not have (the firmware holds every value as a float, REAL32, checked below on the host).
#include <cstddef>
#include <cstdint>

#include "protocol/enums.hpp"
#ifndef IMU_FIRMWARE_MCU
#include <string_view>
#endif

namespace imu::fw::app {

enum class Param : uint8_t {
    MagSx,
    MagSy,
    MagSz,
    MagBx,
    MagBy,
    MagBz,
    MagDec,
    MagInc,
    MagF,
    EkfGyrNse,
    EkfAccNse,
    EkfMagNse,
    EkfRateRw,
    EkfBiasRw,
    EkfAccRej,
    SrAtt,
    SrAttQ,
    SrRawImu,
    SrScaledImu,
    SrSysStat,
    SrGps,
    Count
};

inline constexpr size_t kParamCount = static_cast<size_t>(Param::Count);
inline constexpr size_t kParamIdLength = 16;

struct ParamDef {
    const char* name;
    float defaultValue;
    float min;
    float max;
#ifndef IMU_FIRMWARE_MCU
    uint8_t type;             // MAV_PARAM_TYPE
    const char* unit;         // "" when dimensionless
    const char* description;  // one line
#endif
};

// IMU_FW_PARAM(name, type, unit, min, max, default, description): one row.
#ifdef IMU_FIRMWARE_MCU
#define IMU_FW_PARAM(name, type, unit, min, max, def, description) \
    { name, def, min, max }
#else
#define IMU_FW_PARAM(name, type, unit, min, max, def, description) \
    { name, def, min, max, mavlink::MAV_PARAM_TYPE_##type, unit, description }
#endif

// clang-format off
inline constexpr ParamDef kParamTable[] = {
    IMU_FW_PARAM("MAG_SX", REAL32, "", 0.5f, 2.0f, 1.0f, "magnetometer scale, x (S of paper eq. 1)"),
    IMU_FW_PARAM("MAG_SY", REAL32, "", 0.5f, 2.0f, 1.0f, "magnetometer scale, y (S of paper eq. 1)"),
    IMU_FW_PARAM("MAG_SZ", REAL32, "", 0.5f, 2.0f, 1.0f, "magnetometer scale, z (S of paper eq. 1)"),
    IMU_FW_PARAM("MAG_BX", REAL32, "uT", -200.0f, 200.0f, 0.0f, "magnetometer offset, x (B of paper eq. 1)"),
    IMU_FW_PARAM("MAG_BY", REAL32, "uT", -200.0f, 200.0f, 0.0f, "magnetometer offset, y (B of paper eq. 1)"),
    IMU_FW_PARAM("MAG_BZ", REAL32, "uT", -200.0f, 200.0f, 0.0f, "magnetometer offset, z (B of paper eq. 1)"),
    IMU_FW_PARAM("MAG_DEC", REAL32, "deg", -180.0f, 180.0f, 0.0f, "declination, east positive: true heading = magnetic + MAG_DEC"),
    IMU_FW_PARAM("MAG_INC", REAL32, "deg", -90.0f, 90.0f, 0.0f, "inclination, down positive (used when MAG_F > 0)"),
    IMU_FW_PARAM("MAG_F", REAL32, "uT", 0.0f, 100.0f, 0.0f, "total field; 0 = dip and strength from the data at start"),
    IMU_FW_PARAM("EKF_GYR_NSE", REAL32, "rad/s", 1e-4f, 1.0f, 0.0035f, "EKF gyro noise per sample"),
    IMU_FW_PARAM("EKF_ACC_NSE", REAL32, "m/s^2", 1e-3f, 10.0f, 0.05f, "EKF accelerometer noise per sample"),
    IMU_FW_PARAM("EKF_MAG_NSE", REAL32, "uT", 1e-2f, 20.0f, 0.4f, "EKF magnetometer noise per sample"),
    IMU_FW_PARAM("EKF_RATE_RW", REAL32, "rad/s/sqrt(s)", 1e-3f, 100.0f, 2.0f, "EKF body rate random walk"),
    IMU_FW_PARAM("EKF_BIAS_RW", REAL32, "rad/s/sqrt(s)", 0.0f, 1e-2f, 2e-5f, "EKF gyro bias random walk"),
    IMU_FW_PARAM("EKF_ACC_REJ", REAL32, "m/s^2", 0.1f, 20.0f, 4.0f, "accelerometer skipped when | |a| - g | is above this"),
    IMU_FW_PARAM("SR_ATT", REAL32, "Hz", 0.0f, 100.0f, 100.0f, "ATTITUDE rate (0 off)"),
    IMU_FW_PARAM("SR_ATTQ", REAL32, "Hz", 0.0f, 100.0f, 100.0f, "ATTITUDE_QUATERNION rate (0 off)"),
    IMU_FW_PARAM("SR_RAW_IMU", REAL32, "Hz", 0.0f, 100.0f, 100.0f, "RAW_IMU rate (0 off)"),
    IMU_FW_PARAM("SR_SCALED_IMU", REAL32, "Hz", 0.0f, 100.0f, 100.0f, "SCALED_IMU rate (0 off)"),
    IMU_FW_PARAM("SR_SYS_STATUS", REAL32, "Hz", 0.0f, 10.0f, 1.0f, "SYS_STATUS rate (0 off)"),
    IMU_FW_PARAM("SR_GPS", REAL32, "", 0.0f, 1.0f, 1.0f, "GPS_RAW_INT: 1 on each fix, 0 off"),
};
// clang-format on
#undef IMU_FW_PARAM

static_assert(sizeof kParamTable / sizeof kParamTable[0] == kParamCount,
              "one row per Param, in Param order");

#ifndef IMU_FIRMWARE_MCU
// The row called `name`, or nullptr.
constexpr const ParamDef* findParamDef(std::string_view name) {
    for (const ParamDef& d : kParamTable)
        if (name == d.name) return &d;
    return nullptr;
}
constexpr const ParamDef& paramDef(Param p) {
    return kParamTable[static_cast<size_t>(p)];
}

constexpr bool paramTableIsConsistent() {
    for (const ParamDef& d : kParamTable) {
        if (d.type != mavlink::MAV_PARAM_TYPE_REAL32) return false;  // Parameters holds floats
        if (std::string_view(d.name).size() > kParamIdLength) return false;
        if (!(d.min <= d.defaultValue && d.defaultValue <= d.max)) return false;
    }
    return std::string_view(paramDef(Param::MagSx).name) == "MAG_SX" &&
           std::string_view(paramDef(Param::MagDec).name) == "MAG_DEC" &&
           std::string_view(paramDef(Param::EkfGyrNse).name) == "EKF_GYR_NSE" &&
           std::string_view(paramDef(Param::SrAtt).name) == "SR_ATT" &&
           std::string_view(paramDef(Param::SrGps).name) == "SR_GPS";
}
static_assert(paramTableIsConsistent(),
              "REAL32 only, names of at most 16 chars, defaults in range, rows in Param order");
#endif

}  // namespace imu::fw::app
