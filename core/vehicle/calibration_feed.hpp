#pragma once
// Feeds a live magnetometer calibration from the vehicle's RAW_IMU tap, as the GUI wizard and
// `imustation-cli calibrate` both do: new samples go in (resuming a paused session); no sample
// for kStaleAfterS pauses it (the link dropped: nothing collected is lost, collection resumes on
// reconnect).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "calibration/live_session.hpp"
#include "vehicle/sample_tap.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

class CalibrationFeed {
  public:
    using Tap = SampleTap<Received<RawImuInput>>;
    static constexpr double kStaleAfterS = 1.0;

    // From now on: only samples that arrive after this call are fed.
    void start(const Tap& tap, double now);
    // Feeds what arrived since the last call; returns how many samples went in.
    std::size_t pump(const Tap& tap, calibration::LiveCalibrationSession& session, double now);
    // Samples the tap overwrote before they were read (the reader fell behind).
    std::uint64_t lost() const { return lost_; }

  private:
    std::uint64_t cursor_ = 0;
    std::uint64_t lost_ = 0;
    double lastArrival_ = 0;
    std::vector<Received<RawImuInput>> batch_;
};

}  // namespace imu::vehicle
