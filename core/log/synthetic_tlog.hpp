#pragma once
// A synthetic .tlog stream at the firmware's default rates (ATTITUDE, ATTITUDE_QUATERNION,
// RAW_IMU, SCALED_IMU at 100 Hz, GPS_RAW_INT at 5 Hz, HEARTBEAT and SYS_STATUS at 1 Hz), for
// tests, benchmarks and demos without hardware. The board turns level about the vertical at
// yawRateDegS; RAW_IMU carries the ideal counts of that motion (GY-85 scales, body FRD),
// ATTITUDE_QUATERNION the true attitude; the GPS drives east at 5 m/s from latDeg, lonDeg.
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>

#include "math/quaternion.hpp"

namespace imu::log {

struct SyntheticTlogOptions {
    double seconds = 10;
    std::uint64_t startUs = 1'714'572'000'000'000ull;  // 2024-05-01 14:00 UTC
    double yawRateDegS = 10;
    quat::Vec3<double> fieldNedUt{20.0, 0.0, 45.0};
    double latDeg = 52.0;
    double lonDeg = 4.0;
    bool includeParameters = true;  // PARAM_VALUE for the MAG_* calibration at the start
};

struct SyntheticTlogCounts {
    std::map<std::uint32_t, std::uint64_t> framesById;
    std::uint64_t records = 0;
    std::uint64_t bytes = 0;  // tlog bytes (timestamps included)
};

using RecordSink = std::function<void(std::uint64_t timeUs, std::span<const std::uint8_t> frame)>;

// Calls sink for every record in time order.
SyntheticTlogCounts generateSyntheticTlog(const SyntheticTlogOptions& options,
                                          const RecordSink& sink);
// Writes the records straight to `path` (no background writer); false on an I/O error.
bool writeSyntheticTlog(const std::string& path, const SyntheticTlogOptions& options,
                        SyntheticTlogCounts* counts = nullptr);

// The true attitude of the synthetic board at `t` seconds from the start (body-to-NED).
quat::Quat<double> syntheticAttitude(const SyntheticTlogOptions& options, double t);

}  // namespace imu::log
