#pragma once
// Host-side batch runs: one of the three filters over a vector of samples, giving
// time-stamped attitudes (body-to-earth NED).
#include <optional>
#include <string_view>
#include <vector>

#include "estimation/ekf_params.hpp"
#include "estimation/ekf_state.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/madgwick.hpp"
#include "estimation/mahony.hpp"

namespace imu::estimation {

enum class FilterKind { Ekf, Madgwick, Mahony };

// "ekf", "madgwick", "mahony".
std::optional<FilterKind> parseFilterKind(std::string_view name);
const char* filterName(FilterKind kind);

struct AttitudeRecord {
    double t = 0;                                     // s
    quat::Quat<double> q = quat::identity<double>();  // body-to-earth NED/FRD
};

struct RunOptions {
    FilterKind kind = FilterKind::Ekf;
    EkfParams<double> ekf;
    MadgwickParams<double> madgwick;
    MahonyParams<double> mahony;
    // Earth field NED (uT), e.g. from the WMM; without it north is magnetic north.
    std::optional<quat::Vec3<double>> magneticReference;
};

struct RunResult {
    std::vector<AttitudeRecord> records;  // one per sample from initialisation on
    std::size_t samplesBeforeInit = 0;    // samples consumed before the filter could start
    EkfCounters ekfCounters;              // EKF runs only
    quat::Vec3<double> finalGyroBias = quat::Vec3<double>::Zero();  // rad/s
};

RunResult runFilter(const std::vector<ImuSample<double>>& samples, const RunOptions& options);

}  // namespace imu::estimation
