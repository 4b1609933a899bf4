#pragma once
// The calibration write-back's transport over the MAVLink telemetry source: PARAM_REQUEST_READ,
// PARAM_SET (REAL32) and MAV_CMD_PREFLIGHT_STORAGE, addressed to any system (the firmware takes
// target 0 as "to everyone").
#include "vehicle/calibration_writeback.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

namespace imu::ui {

class MavlinkCalibrationTransport : public vehicle::CalibrationTransport {
  public:
    explicit MavlinkCalibrationTransport(vehicle::MavlinkTelemetrySource& source)
        : source_(source) {}
    void sendParamRead(const std::string& name) override;
    void sendParamSet(const std::string& name, float value) override;
    void sendStorageWrite() override;

  private:
    vehicle::MavlinkTelemetrySource& source_;
};

}  // namespace imu::ui

#include <QWidget>
#include <functional>

namespace imu::vehicle {
class Vehicle;
}

namespace imu::ui {

// The same, resolving the source on every send (the user may reconnect while the wizard is
// open); sends are dropped while there is none, and the write-back's retries cover them.
class SourceCalibrationTransport : public vehicle::CalibrationTransport {
  public:
    using SourceFn = std::function<vehicle::MavlinkTelemetrySource*()>;
    explicit SourceCalibrationTransport(SourceFn source) : source_(std::move(source)) {}
    bool available() const { return source_ && source_(); }
    void sendParamRead(const std::string& name) override;
    void sendParamSet(const std::string& name, float value) override;
    void sendStorageWrite() override;

  private:
    SourceFn source_;
};

// The main window's menu hook: shows the wizard (one per parent; a finished one is replaced,
// one still writing or restoring is kept alive and raised).
void openCalibrationWizard(QWidget* parent, vehicle::Vehicle& vehicle,
                           SourceCalibrationTransport::SourceFn source);

}  // namespace imu::ui
