#pragma once
// The host EKF (hostekf/host_ekf.hpp: the firmware's own cycle estimator on the RAW_IMU counts) run
// over a log. Parameters from the log's PARAM_VALUE messages: the first value seen of each from
// the start (the firmware had them before the log began), a later different value from where it
// appears (a parameter change echoed by the firmware); firmware defaults for the rest.
// The firmware's own attitude (ATTITUDE_QUATERNION) is matched by time_boot_ms with the RAW_IMU
// of the same cycle and the angle between the two is summarised.
//
// Agreement with the firmware: exact when the log holds every RAW_IMU from the firmware's boot.
// A log that starts later agrees once the host filter has forgotten its different start, which
// it does when the magnetic reference is fixed (MAG_F > 0) or the magnetometer is calibrated;
// with MAG_F = 0 and an uncalibrated magnetometer the reference learned from the data depends on
// the attitude at start, and the host's north can stay apart from the firmware's.
#include <cstdint>
#include <vector>

#include "hostekf/host_ekf.hpp"
#include "log/tlog_reader.hpp"
#include "math/quaternion.hpp"

namespace imu::hostekf {

// Scans the log's PARAM_VALUE messages (the first value of each).
LoggedParameters loggedParameters(const log::TlogFile& file);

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
    LoggedParameters parameters;  // as at the start of the log
    std::uint64_t rawSamples = 0;
    std::uint64_t magOverflows = 0;
    std::uint64_t restarts = 0;    // divergence (non-finite state) restarts
    std::uint64_t gaps = 0;        // RAW_IMU missing (more than 1.5 cycles apart)
    std::uint64_t timeResets = 0;  // RAW_IMU time went backwards (firmware restarted)
    std::uint64_t referenceRelearns = 0;
    std::uint64_t parameterChanges = 0;  // later PARAM_VALUEs that changed a value
    std::uint64_t firmwareAttitudes = 0;
    AttitudeDifference all;      // every matched sample
    AttitudeDifference settled;  // after settleS
};

HostEkfResult runHostEkf(const log::TlogFile& file, const HostEkfOptions& options = {});

}  // namespace imu::hostekf
