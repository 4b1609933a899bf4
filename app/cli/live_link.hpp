#pragma once
// A live MAVLink link for the commands that talk to a device (param, calibrate): the ground
// station's own telemetry source and vehicle, opened on a SPEC, with the waits those commands
// share. Every wait has a deadline and says in words why it failed.
#include <memory>
#include <string>

#include "vehicle/mavlink_telemetry_source.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::cli {

// Exit codes of the live-link commands, beyond those of command.hpp.
constexpr int kExitNoLink = 4;        // the link did not open, or no answer in time
constexpr int kExitUnknownParam = 5;  // a parameter the device does not have

class LiveLink {
  public:
    LiveLink();
    ~LiveLink();

    // Opens SPEC and waits up to timeoutS for the first MAVLink frame. A link that cannot open
    // (refused, no such port, not a serial port) fails at once with the reason. Returns kExitOk
    // or the exit code, with `error` set.
    int open(const std::string& spec, double timeoutS, std::string& error);
    // Waits for the whole parameter set (fetched by the source after it connects).
    int waitForParameters(double timeoutS, std::string& error);
    void close();

    vehicle::Vehicle& vehicle() { return vehicle_; }
    vehicle::MavlinkTelemetrySource& source() { return *source_; }
    std::string description() const { return source_ ? source_->description() : std::string(); }
    // Status texts that arrived after `since` (monotonic seconds), joined with "; ".
    std::string statusTextsSince(double since, const std::string& containing = {}) const;

  private:
    vehicle::Vehicle vehicle_;
    std::unique_ptr<vehicle::MavlinkTelemetrySource> source_;
};

}  // namespace imu::cli
