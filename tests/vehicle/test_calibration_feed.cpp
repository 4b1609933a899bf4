// The live calibration's feed from the RAW_IMU tap: every sample that arrives goes in once, a
// link with nothing arriving for over a second pauses the session, the next sample resumes it,
// and a reader that fell behind the ring is told how many it lost.
#include <gtest/gtest.h>

#include "vehicle/calibration_feed.hpp"

using namespace imu;
using vehicle::CalibrationFeed;

namespace {

vehicle::Received<vehicle::RawImuInput> sample(double now, std::int16_t x) {
    vehicle::Received<vehicle::RawImuInput> r;
    r.now = now;
    r.value.timeS = now;
    r.value.mag = {x, 100, -200};
    r.value.accel = {0, 0, 256};
    return r;
}

}  // namespace

TEST(CalibrationFeed, FeedsWhatArrivesAfterStartOnce) {
    CalibrationFeed::Tap tap(64);
    tap.push(sample(0.0, 1));  // before start: not fed
    calibration::LiveCalibrationSession session{calibration::LiveSessionSettings{}};
    CalibrationFeed feed;
    feed.start(tap, 0.0);
    for (int i = 0; i < 10; ++i) tap.push(sample(0.01 * i, std::int16_t(i)));
    EXPECT_EQ(feed.pump(tap, session, 0.1), 10u);
    EXPECT_EQ(feed.pump(tap, session, 0.15), 0u);
    EXPECT_EQ(session.samples().mag.size(), 10u);
    EXPECT_EQ(feed.lost(), 0u);
}

TEST(CalibrationFeed, PausesWhenNothingArrivesAndResumesOnTheNextSample) {
    CalibrationFeed::Tap tap(64);
    calibration::LiveCalibrationSession session{calibration::LiveSessionSettings{}};
    CalibrationFeed feed;
    feed.start(tap, 10.0);
    tap.push(sample(10.1, 5));
    feed.pump(tap, session, 10.1);
    feed.pump(tap, session, 10.1 + CalibrationFeed::kStaleAfterS * 0.9);
    EXPECT_FALSE(session.paused());
    feed.pump(tap, session, 10.1 + CalibrationFeed::kStaleAfterS * 1.1);
    EXPECT_TRUE(session.paused());
    tap.push(sample(12.0, 6));
    EXPECT_EQ(feed.pump(tap, session, 12.0), 1u);
    EXPECT_FALSE(session.paused());
    EXPECT_EQ(session.samples().mag.size(), 2u);
}

TEST(CalibrationFeed, CountsSamplesTheRingOverwrote) {
    CalibrationFeed::Tap tap(8);
    calibration::LiveCalibrationSession session{calibration::LiveSessionSettings{}};
    CalibrationFeed feed;
    feed.start(tap, 0.0);
    for (int i = 0; i < 20; ++i) tap.push(sample(0.01 * i, std::int16_t(i)));
    EXPECT_EQ(feed.pump(tap, session, 0.2), 8u);
    EXPECT_EQ(feed.lost(), 12u);
}
