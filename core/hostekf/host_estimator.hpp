#pragma once
// The host EKF beside the firmware's, live and in replay (issue 7): the firmware's own estimator
// (hostekf/host_ekf.hpp) on every RAW_IMU the vehicle received, with the firmware's MAG_* and EKF_*
// parameters as they arrive, and its attitude compared with the firmware's ATTITUDE_QUATERNION
// of the same cycle (matched by time_boot_ms). Qt-free; the GUI calls update() from its tick.
//
//   HostEstimator host(vehicle);
//   host.setEnabled(true);          // starts from the oldest RAW_IMU the vehicle still holds
//   every frame: host.update();     // steps every new sample, appends the host.* series
//   host.setNoise(n);               // the user's noise settings, the attitude carries on
//   host.useFirmwareNoise();        // back to the firmware's EKF_* values
//   host.restart();                 // forgets the attitude, initialises again
//
// Starting from the oldest sample still in the vehicle's tap (40 s at 100 Hz) means a session
// connected from the firmware's boot reproduces the firmware exactly; otherwise the host
// converges on its own. A jump in firmware time of more than kDiscontinuityS (replay seek, link
// outage) restarts the filter rather than predicting over it.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hostekf/host_ekf.hpp"
#include "math/euler.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::hostekf {

// Series written by HostEstimator (SI: rad).
namespace series {
inline constexpr const char* kHostRoll = "host.roll";
inline constexpr const char* kHostPitch = "host.pitch";
inline constexpr const char* kHostYaw = "host.yaw";
inline constexpr const char* kHostDifference = "host.difference";  // angle to the firmware
}  // namespace series

struct HostEstimatorStatus {
    bool enabled = false;
    bool initialised = false;
    std::optional<vehicle::Quat> attitude;  // body FRD to NED, true north (like the firmware's)
    Euler<double> euler;                    // rad
    double sampleTimeS = 0;                 // firmware time of the newest sample stepped
    // Angle between host and firmware attitude of the same cycle, deg.
    std::optional<double> differenceDeg;  // newest matched cycle
    double differenceRmsDeg = 0;          // over the last kDifferenceWindowS
    double differenceMaxDeg = 0;          // over the last kDifferenceWindowS
    std::uint64_t compared = 0;           // cycles matched since the (re)start
    std::uint64_t samples = 0;            // RAW_IMU stepped
    std::uint64_t lost = 0;               // RAW_IMU overwritten before the host read them
    std::uint64_t restarts = 0;           // user restarts and discontinuities
    HostEkfCounters ekf;                  // the filter's own counters
    bool firmwareParameters = false;      // MAG_*/EKF_* taken from the vehicle
    bool noiseOverridden = false;         // the user's noise, not the firmware's EKF_*
};

class HostEstimator {
  public:
    static constexpr double kDifferenceWindowS = 10.0;
    static constexpr double kDiscontinuityS = 1.0;

    explicit HostEstimator(vehicle::Vehicle& vehicle);

    void setEnabled(bool on);
    bool enabled() const { return enabled_; }

    // Steps every RAW_IMU that arrived since the last call. Cheap: call it at display rate.
    void update();

    void restart();
    void setNoise(const HostEkfNoise& n);
    void useFirmwareNoise();
    HostEkfNoise noise() const { return ekf_.noise(); }
    // The firmware's EKF_* values (defaults until the parameters arrive).
    HostEkfNoise firmwareNoise() const { return HostEkfNoise::from(firmware_.ekf); }

    const HostEstimatorStatus& status() const { return status_; }

  private:
    void takeParameters();
    void step(const vehicle::Received<vehicle::RawImuInput>& r);
    void matchPending();
    void summarise();
    void resetComparison();

    vehicle::Vehicle& vehicle_;
    HostEkf ekf_;
    LoggedParameters firmware_;
    std::optional<HostEkfNoise> userNoise_;
    unsigned long parametersVersion_ = ~0ul;
    bool enabled_ = false;
    std::uint64_t cursor_ = 0;
    bool hasLast_ = false;
    std::uint64_t lastUs_ = 0;
    std::vector<vehicle::Received<vehicle::RawImuInput>> batch_;
    struct Pending {
        double timeBootS;  // the firmware cycle, as ATTITUDE_QUATERNION's time_boot_ms
        vehicle::Quat q;
        double now;  // ground-station arrival time (the series' time axis)
    };
    std::vector<Pending> pending_;  // host estimates waiting for the firmware's attitude
    struct Difference {
        double t;
        double deg;
    };
    std::deque<Difference> window_;
    HostEstimatorStatus status_;
};

// The MAG_*/EKF_* parameters the host EKF uses, from the vehicle's parameter set (firmware
// defaults for those not received).
LoggedParameters hostParameters(const std::map<std::string, vehicle::ParameterEntry>& parameters);

}  // namespace imu::hostekf
