#pragma once
// The core EKF run on the host over the raw sensor stream of a log, as the firmware runs it:
//   RAW_IMU counts (body FRD already: the firmware maps the chip axes before sending, see
//   firmware/app/mounting.hpp and FirmwareApp::rawImu) scaled with the GY-85 scales (gyro
//   14.375 LSB/(deg/s), accel 256 LSB/g, mag 10.9 LSB/uT at GN1; -4096 = overflow, mag unused),
//   the magnetometer corrected with MAG_S*/MAG_B* (paper eq. 1) and the EKF tuned with EKF_*,
//   the reference from MAG_INC/MAG_F when MAG_F > 0, the output turned by MAG_DEC; parameters
//   from the PARAM_VALUE messages in the log (the first value seen of each, for the whole run),
//   firmware defaults otherwise.
// The firmware's own attitude (ATTITUDE_QUATERNION) is matched by time_boot_ms with the RAW_IMU
// of the same cycle and the angle between the two is summarised.
#include <cstdint>
#include <vector>

#include "estimation/ekf_params.hpp"
#include "log/tlog_reader.hpp"
#include "math/quaternion.hpp"

namespace imu::log {

inline constexpr double kGyroLsbPerDegS = 14.375;  // ITG-3205
inline constexpr double kAccelLsbPerG = 256.0;     // ADXL345 full resolution
inline constexpr double kMagLsbPerUt = 10.9;       // HMC5883L at GN1 (1090 LSB/G)
inline constexpr std::int16_t kMagOverflowCount = -4096;

// The firmware's calibration and filter parameters as far as the host EKF needs them.
struct LoggedParameters {
    quat::Vec3<double> magScale{1, 1, 1};  // MAG_SX..Z
    quat::Vec3<double> magBias{0, 0, 0};   // MAG_BX..Z, uT
    double declinationDeg = 0;             // MAG_DEC
    double inclinationDeg = 0;             // MAG_INC
    double fieldUt = 0;                    // MAG_F (0: reference from the data)
    EkfParams<double> ekf;                 // EKF_GYR_NSE, ... (firmware defaults otherwise)
    int seen = 0;                          // how many of them the log had
    bool magCalibrationSeen = false;       // all six MAG_S*/MAG_B*
};

// Scans the log's PARAM_VALUE messages.
LoggedParameters loggedParameters(const TlogFile& file);

struct HostAttitude {
    std::uint64_t logUs = 0;                          // record time
    std::uint64_t sampleUs = 0;                       // RAW_IMU time_usec (firmware time)
    quat::Quat<double> q = quat::identity<double>();  // body-to-NED, true north
};

struct HostEkfOptions {
    bool useLoggedParameters = true;
    // Comparison with the firmware starts this long after the host EKF started, s (the host
    // starts from scratch while a firmware that booted earlier may have converged already).
    double settleS = 5.0;
};

struct AttitudeDifference {
    std::uint64_t compared = 0;
    double rmsDeg = 0;
    double maxDeg = 0;
};

struct HostEkfResult {
    std::vector<HostAttitude> attitudes;
    LoggedParameters parameters;
    std::uint64_t rawSamples = 0;
    std::uint64_t magOverflows = 0;
    std::uint64_t restarts = 0;  // divergence (non-finite state) restarts
    std::uint64_t firmwareAttitudes = 0;
    AttitudeDifference all;      // every matched sample
    AttitudeDifference settled;  // after settleS
};

HostEkfResult runHostEkf(const TlogFile& file, const HostEkfOptions& options = {});

}  // namespace imu::log
