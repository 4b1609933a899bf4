#pragma once
// The calibration write-back's transport over the MAVLink telemetry source: PARAM_REQUEST_READ,
// PARAM_SET (REAL32) and MAV_CMD_PREFLIGHT_STORAGE, addressed to any system (the firmware takes
// target 0 as "to everyone"). Used by the GUI wizard and `imustation-cli calibrate` / `param`.
#include <map>
#include <string>

#include "vehicle/calibration_writeback.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"
#include "vehicle/vehicle_state.hpp"

namespace imu::vehicle {

class MavlinkCalibrationTransport : public CalibrationTransport {
  public:
    explicit MavlinkCalibrationTransport(MavlinkTelemetrySource& source) : source_(source) {}
    void sendParamRead(const std::string& name) override;
    void sendParamSet(const std::string& name, float value) override;
    void sendStorageWrite() override;

  private:
    MavlinkTelemetrySource& source_;
};

// Hands the write-back what the vehicle received for it: each MAG_* PARAM_VALUE and COMMAND_ACK
// newer than the last one handed over (the vehicle state keeps only the latest of each).
class WritebackFeed {
  public:
    // What the vehicle holds now is older than the attempt about to start: never handed over.
    void skipCurrent(const VehicleSnapshot& s);
    void feed(const VehicleSnapshot& s, CalibrationWriteback& writeback);

  private:
    std::map<std::string, double> seenParamAt_;
    double seenAckAt_ = -1;
};

}  // namespace imu::vehicle
