#pragma once
// The latest known state of the IMU, built from decoded telemetry. Every part carries the local
// time (monotonicSeconds) of its last update; updatedAt < 0 means never received.
// Thread-safe: the link thread applies messages, views take snapshots at display rate.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "math/euler.hpp"
#include "vehicle/vehicle_inputs.hpp"

namespace imu::vehicle {

template <typename T>
struct Stamped {
    T value{};
    double updatedAt = -1;
    bool received() const { return updatedAt >= 0; }
    double age(double now) const { return received() ? now - updatedAt : -1; }
};

struct AttitudeData {
    double timeBootS = 0;
    Quat q = quat::identity<double>();  // body FRD to earth NED
    Euler<double> euler;                // rad
    Vec3 bodyRate = Vec3::Zero();       // rad/s
};

struct ParameterEntry {
    float value = 0;
    uint8_t type = mavlink::MAV_PARAM_TYPE_REAL32;
    uint16_t index = 0;
    double updatedAt = -1;
};

struct StatusTextEntry {
    int severity = 6;
    std::string text;
    double receivedAt = 0;
};

struct VehicleSnapshot {
    Stamped<HeartbeatInput> heartbeat;
    Stamped<SysStatusInput> sensors;
    Stamped<AttitudeData> attitude;
    Stamped<ScaledImuInput> scaledImu;
    Stamped<RawImuInput> rawImu;
    Stamped<GpsInput> gps;
    Stamped<GyroBiasInput> gyroBias;
    Stamped<CommandAckInput> commandAck;      // the last COMMAND_ACK
    double lastFixAt = -1;                    // local time of the last GPS message with a 2D/3D fix
    GpsInput lastFix;                         // the last GPS message with a fix
    std::deque<StatusTextEntry> statusTexts;  // oldest first
    std::map<std::string, ParameterEntry> parameters;
    uint16_t parameterCount = 0;          // as announced by the vehicle
    unsigned long parametersVersion = 0;  // bumps on every PARAM_VALUE
    unsigned long attitudeUpdates = 0;
};

class VehicleState {
  public:
    explicit VehicleState(std::size_t maxStatusTexts = 100) : maxStatusTexts_(maxStatusTexts) {}

    void apply(const HeartbeatInput& m, double now);
    void apply(const SysStatusInput& m, double now);
    void apply(const AttitudeInput& m, double now);
    void apply(const ScaledImuInput& m, double now);
    void apply(const RawImuInput& m, double now);
    void apply(const GpsInput& m, double now);
    void apply(const GyroBiasInput& m, double now);
    void apply(const StatusTextInput& m, double now);
    void apply(const ParamValueInput& m, double now);
    void apply(const CommandAckInput& m, double now);
    void clear();

    VehicleSnapshot snapshot() const;
    // Cheap reads for views that need only one part.
    Stamped<AttitudeData> attitude() const;
    // One of the last kAttitudeHistory attitudes by its time_boot (to check what a view shows
    // against what arrived); empty when it is not among them.
    std::optional<AttitudeData> attitudeAt(double timeBootS) const;
    static constexpr std::size_t kAttitudeHistory = 256;
    unsigned long parametersVersion() const;

  private:
    std::size_t maxStatusTexts_;
    mutable std::mutex mutex_;
    VehicleSnapshot s_;
    std::deque<AttitudeData> history_;
};

}  // namespace imu::vehicle
