// The simulated board in-process: link budget, mounting round trip, attitude against truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "app/mounting.hpp"
#include "board_calibration.hpp"
#include "math/euler.hpp"
#include "port/host/sitl_board.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"

using namespace imu;
namespace msg = imu::mavlink::msg;

TEST(SitlBoard, MountingRoundTripsAndLevelReadsMinusG) {
    const auto& m = fw::app::kGy85Mounting;
    const std::array<int16_t, 3> body{100, -200, -32768};
    EXPECT_EQ(fw::app::bodyFromChipCounts(m.accel, fw::app::chipFromBodyCounts(m.accel, body))[0],
              100);
    const std::array<int16_t, 3> overflow{-4096, 5, 6};
    EXPECT_EQ(fw::app::bodyFromChipCounts(m.mag, overflow, -4096)[0], -4096);

    fw::host::SitlOptions o;
    fw::host::SitlBoard board(o);
    board.boot();
    board.runUntil(1000000);
    const auto& s = board.firmware().sample();
    ASSERT_TRUE(s.accelOk);
    EXPECT_NEAR(s.accel[2], -9.81f, 0.2f);
    EXPECT_NEAR(s.accel[0], 0.0f, 0.2f);
}

// The drivers' events go out as STATUSTEXT with the severity the driver posted: a chip found is
// INFO, a chip lost is WARNING, and so is every 5 s repeat while it is missing.
TEST(SitlBoard, SensorEventsCarryTheDriversSeverity) {
    fw::host::SitlOptions o;
    o.failMagAtS = 2.0;
    fw::host::SitlBoard board(o);
    board.boot();
    board.runUntil(13000000);
    mavlink::Parser parser;
    std::vector<std::pair<std::string, int>> texts;  // text, severity
    for (auto b : board.takeCom2Output())
        if (const auto* f = parser.feed(b))
            if (auto t = f->as<msg::Statustext>())
                texts.emplace_back(std::string(t->text.data(), strnlen(t->text.data(), 50)),
                                   t->severity);
    auto severities = [&](const std::string& text) {
        std::vector<int> out;
        for (const auto& [s, severity] : texts)
            if (s == text) out.push_back(severity);
        return out;
    };
    for (const char* chip : {"ITG3205 ok", "ADXL345 ok", "HMC5883L ok"})
        EXPECT_EQ(severities(chip), std::vector<int>{mavlink::MAV_SEVERITY_INFO}) << chip;
    // Lost at 2 s: the read failure, then the failed re-inits (the last one repeated).
    bool lostSeen = false;
    for (const auto& [s, severity] : texts) {
        if (s.rfind("HMC5883L", 0) != 0 || s == "HMC5883L ok") continue;
        lostSeen = true;
        EXPECT_EQ(severity, mavlink::MAV_SEVERITY_WARNING) << s;
    }
    EXPECT_TRUE(lostSeen);
    int repeats = 0;
    for (const auto& [s, severity] : texts) repeats += s == texts.back().first ? 1 : 0;
    EXPECT_GE(repeats, 2) << texts.back().first;  // repeated every 5 s while missing
}

TEST(SitlBoard, SlowLinkNeverOverfilledAndDropsAreCounted) {
    fw::host::SitlOptions o;
    o.com2Baud = 115200;
    fw::host::SitlBoard board(o);
    board.boot();
    mavlink::Parser parser;
    std::size_t bytes = 0;
    for (int i = 1; i <= 5; ++i) {
        board.runUntil(static_cast<std::uint64_t>(i) * 1000000);
        const auto out = board.takeCom2Output();
        bytes += out.size();
        for (auto b : out) parser.feed(b);
    }
    const auto& tx = board.firmware().tx().counters();
    std::printf("115200 baud, 5 s: %zu bytes (%.0f%% of the link), %u frames, %u dropped\n", bytes,
                100.0 * bytes / (115200 / 10 * 5), tx.framesSent, tx.streamDropped);
    EXPECT_LE(bytes, 115200u / 10 * 5 + 100);
    EXPECT_GT(tx.streamDropped, 0u);
    EXPECT_EQ(parser.stats().badChecksums, 0u);
    // Dropped frames use no sequence number: the receiver sees no gaps.
    std::uint32_t lost = 0;
    for (const auto& src : parser.sources()) lost += src.lost;
    EXPECT_EQ(lost, 0u);
}

TEST(SitlBoard, AttitudeFollowsTruthOnTumbleWithTrueIronRemoved) {
    fw::host::SitlOptions o;
    o.motion = sim::ProfileKind::Tumble;
    o.seed = 7;
    fw::host::SitlBoard board(o);
    board.boot();
    // The true S/B (diagonal part) and the field, like a finished calibration.
    test::applyTrueCalibration(board);
    board.runUntil(10000000);  // converge
    double sum = 0, worst = 0;
    int n = 0;
    for (int k = 0; k < 200; ++k) {
        board.runUntil(10000000 + static_cast<std::uint64_t>(k + 1) * 100000);
        const double t = board.nowUs() * 1e-6;
        const auto truth = board.simulator().trajectory().at(t - 0.004);
        const quat::Quat<double> q = board.firmware().filter().attitude().cast<double>();
        const double err = quat::angleBetween(q, truth.attitude) * 180 / M_PI;
        sum += err * err;
        worst = std::max(worst, err);
        ++n;
    }
    const double rms = std::sqrt(sum / n);
    std::printf(
        "tumble, 20 s simulated, firmware EKF (float) vs truth: RMS %.2f deg, max %.2f deg\n", rms,
        worst);
    EXPECT_LT(rms, 5.0);
}
