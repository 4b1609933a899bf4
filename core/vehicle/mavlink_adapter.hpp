#pragma once
// Decoded MAVLink into the vehicle: each message the ground station uses is converted to its
// vehicle input (SI units) and ingested; every known message's fields go to MessageStats for the
// inspector. Not thread-safe: one link thread feeds it.
#include <cstdint>

#include "protocol/frame.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_command.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

// Unit conversions, one per message (exposed for tests).
HeartbeatInput toInput(const mavlink::msg::Heartbeat& m);
SysStatusInput toInput(const mavlink::msg::SysStatus& m);
AttitudeInput toInput(const mavlink::msg::Attitude& m);
AttitudeInput toInput(const mavlink::msg::AttitudeQuaternion& m);
ScaledImuInput toInput(const mavlink::msg::ScaledImu& m);
RawImuInput toInput(const mavlink::msg::RawImu& m);
GpsInput toInput(const mavlink::msg::GpsRawInt& m);
StatusTextInput toInput(const mavlink::msg::Statustext& m);
ParamValueInput toInput(const mavlink::msg::ParamValue& m);
CommandAckInput toInput(const mavlink::msg::CommandAck& m);

struct AdapterCounters {
    unsigned long frames = 0;      // verified frames seen
    unsigned long ingested = 0;    // of which went into the vehicle state
    unsigned long fromOthers = 0;  // frames from another system (ignored for the state)
};

class MavlinkAdapter {
  public:
    // ATTITUDE is used only when no ATTITUDE_QUATERNION came within `quaternionHoldS`, so a
    // firmware that streams both does not feed the attitude twice.
    explicit MavlinkAdapter(Vehicle& vehicle, double quaternionHoldS = 0.5)
        : vehicle_(vehicle), quaternionHoldS_(quaternionHoldS) {}

    // Returns true when the frame changed the vehicle state.
    bool ingest(const mavlink::Frame& frame, double now);
    // Forgets the vehicle's identity and timing (after a reconnect).
    void reset();

    // The vehicle's ids, learned from its first HEARTBEAT (0 until then: requests broadcast).
    uint8_t vehicleSystemId() const { return vehicleSysid_; }
    uint8_t vehicleComponentId() const { return vehicleCompid_; }
    const AdapterCounters& counters() const { return counters_; }

  private:
    void recordFields(const mavlink::Frame& frame, double now);

    Vehicle& vehicle_;
    double quaternionHoldS_;
    double lastQuaternionAt_ = -1e9;
    uint8_t vehicleSysid_ = 0;
    uint8_t vehicleCompid_ = 0;
    AdapterCounters counters_;
};

}  // namespace imu::vehicle
