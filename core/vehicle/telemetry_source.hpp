#pragma once
// Something that feeds a Vehicle from its own thread: the synthetic generator now, a link with
// the MAVLink codec later. start() returns quickly; stop() joins the thread.
#include <string>

namespace imu::vehicle {

class TelemetrySource {
  public:
    virtual ~TelemetrySource() = default;
    virtual bool start(std::string& error) = 0;
    virtual void stop() = 0;
    virtual std::string description() const = 0;
};

}  // namespace imu::vehicle
