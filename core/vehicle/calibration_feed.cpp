#include "vehicle/calibration_feed.hpp"

namespace imu::vehicle {

void CalibrationFeed::start(const Tap& tap, double now) {
    cursor_ = tap.cursorAtEnd();
    lost_ = 0;
    lastArrival_ = now;
}

std::size_t CalibrationFeed::pump(const Tap& tap, calibration::LiveCalibrationSession& session,
                                  double now) {
    batch_.clear();
    lost_ += tap.readSince(cursor_, batch_);
    if (batch_.empty()) {
        if (now - lastArrival_ > kStaleAfterS && !session.paused()) session.pause();
        return 0;
    }
    if (session.paused()) session.resume();
    for (const auto& r : batch_) session.addRawImu(r.value.timeS, r.value.mag, r.value.accel);
    lastArrival_ = batch_.back().now;
    return batch_.size();
}

}  // namespace imu::vehicle
