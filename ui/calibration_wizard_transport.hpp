#pragma once
// The wizard's link side: the write-back's MAVLink transport (core/vehicle), resolved per send.
#include "vehicle/mavlink_calibration_transport.hpp"

namespace imu::ui {

using MavlinkCalibrationTransport = vehicle::MavlinkCalibrationTransport;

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
