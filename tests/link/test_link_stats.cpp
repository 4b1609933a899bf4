#include <gtest/gtest.h>

#include "link/link_stats.hpp"
#include "link/mavlink_monitor.hpp"
#include "link_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_system.hpp"
#include "protocol/parser.hpp"

using namespace imu::link;
using namespace std::chrono_literals;
using Clock = LinkStats::Clock;

TEST(LinkStats, RatesOverTheWindow) {
    const auto t0 = Clock::time_point{} + 100s;
    LinkStats stats(2s, 20, t0);
    // 3 s of a 100 Hz ATTITUDE (id 30) stream of 40-byte frames plus 1 Hz HEARTBEAT.
    std::uint8_t seq = 0;
    for (int i = 0; i < 300; ++i) {
        const auto t = t0 + i * 10ms;
        stats.addBytesIn(40, t);
        stats.addFrame(1, 1, 30, seq++, t);
        if (i % 100 == 0) stats.addFrame(1, 1, 0, seq++, t);
    }
    stats.addBytesOut(100, t0 + 2900ms);
    const auto s = stats.snapshot(t0 + 3s);
    // At t0 + 3 s the window holds buckets 1.1 s .. 3.0 s: 1.9 s of data.
    EXPECT_NEAR(s.bytesInPerSecond, 4000.0, 1e-6);
    EXPECT_NEAR(s.framesPerSecondById.at(30), 100.0, 1e-9);
    EXPECT_NEAR(s.framesPerSecondById.at(0), 1.0 / 1.9, 1e-9);  // the HEARTBEAT at t0 + 2 s
    EXPECT_NEAR(s.bytesOutPerSecond, 100.0 / 1.9, 1e-9);
    EXPECT_DOUBLE_EQ(s.lossPercent, 0.0);
    ASSERT_TRUE(s.heartbeatAgeSeconds);
    EXPECT_NEAR(*s.heartbeatAgeSeconds, 1.0, 1e-9);
    EXPECT_EQ(s.frames, 303u);
    EXPECT_EQ(s.bytesIn, 12000u);
    std::printf("stats: %.0f B/s in, %.1f ATTITUDE/s, heartbeat age %.2f s\n", s.bytesInPerSecond,
                s.framesPerSecondById.at(30), *s.heartbeatAgeSeconds);
}

TEST(LinkStats, LossFromSequenceGapsPerComponent) {
    const auto t0 = Clock::time_point{} + 10s;
    LinkStats stats(2s, 20, t0);
    // System 1: every 10th frame missing -> 10% loss. System 2: no loss, interleaved.
    std::uint8_t seq1 = 250, seq2 = 0;  // wraps through 255
    int sent1 = 0;
    for (int i = 0; i < 100; ++i) {
        const auto t = t0 + i * 10ms;
        if (i % 10 != 5) stats.addFrame(1, 1, 30, seq1, t);
        ++seq1;
        ++sent1;
        stats.addFrame(2, 1, 30, seq2++, t);
    }
    const auto s = stats.snapshot(t0 + 1s);
    // 10 of 300 expected frames (200 sent + received by system 2... ) are lost.
    EXPECT_EQ(s.framesLost, 10u);
    EXPECT_NEAR(s.lossPercent, 100.0 * 10 / 200.0, 1e-9);
    EXPECT_EQ(sent1, 100);
}

TEST(LinkStats, DuplicatesAreNotLossAndResetSequences) {
    const auto t0 = Clock::time_point{} + 10s;
    LinkStats stats(2s, 20, t0);
    stats.addFrame(1, 1, 0, 7, t0);
    stats.addFrame(1, 1, 0, 7, t0);  // duplicate
    EXPECT_EQ(stats.snapshot(t0).framesLost, 0u);
    stats.resetSequences();  // device restarted: sequence starts again at 0
    stats.addFrame(1, 1, 0, 0, t0);
    EXPECT_EQ(stats.snapshot(t0).framesLost, 0u);
}

TEST(LinkStats, AgreesWithTheParserOnLossAndDuplicates) {
    // One meaning of a sequence step (protocol/sequence.hpp) for the parser's per-source
    // statistics and the link's loss: the same frames give the same figures in both.
    const auto t0 = Clock::time_point{} + 10s;
    LinkStats stats(2s, 20, t0);
    imu::mavlink::Parser parser;
    const std::uint8_t sequence[] = {250, 251, 251, 253, 254, 255, 0, 0, 0, 4, 5, 5, 9};
    for (std::uint8_t seq : sequence) {
        std::uint8_t buf[imu::mavlink::kMaxFrameLength];
        const std::size_t n =
            imu::mavlink::encodeFrame(imu::mavlink::msg::Heartbeat{}, {seq, 1, 1}, buf);
        for (std::size_t i = 0; i < n; ++i)
            if (const auto* f = parser.feed(buf[i]))
                stats.addFrame(f->sysid, f->compid, f->msgid, f->seq, t0);
    }
    const auto s = stats.snapshot(t0);
    const auto* src = parser.source(1, 1);
    ASSERT_NE(src, nullptr);
    EXPECT_EQ(s.frames, std::size(sequence));
    EXPECT_EQ(s.framesLost, 1u + 3u + 3u);  // 252; 1, 2, 3; 6, 7, 8
    EXPECT_EQ(s.framesDuplicate, 4u);       // 251, 0, 0, 5
    EXPECT_EQ(parser.framesLost(), s.framesLost);
    EXPECT_EQ(src->duplicates, s.framesDuplicate);
}

TEST(LinkStats, OldEventsLeaveTheWindow) {
    const auto t0 = Clock::time_point{} + 10s;
    LinkStats stats(2s, 20, t0);
    stats.addChecksumError(t0 + 100ms);
    stats.addBytesIn(1000, t0 + 100ms);
    auto s = stats.snapshot(t0 + 1s);
    EXPECT_GT(s.checksumErrorsPerSecond, 0.0);
    EXPECT_GT(s.bytesInPerSecond, 0.0);
    s = stats.snapshot(t0 + 5s);
    EXPECT_EQ(s.checksumErrorsPerSecond, 0.0);
    EXPECT_EQ(s.bytesInPerSecond, 0.0);
    EXPECT_EQ(s.checksumErrors, 1u);  // totals stay
    EXPECT_FALSE(s.heartbeatAgeSeconds);
}

TEST(MavlinkStatsTap, FeedsFramesAndChecksumErrors) {
    const auto t0 = Clock::time_point{} + 10s;
    LinkStats stats(2s, 20, t0);
    MavlinkStatsTap tap(stats);
    std::vector<std::uint8_t> bytes = test::goodStream(1);  // HEARTBEAT seq 0, ATTITUDE seq 1
    auto damaged = test::kAttitude;
    damaged[20] ^= 0x40;
    bytes.insert(bytes.end(), damaged.begin(), damaged.end());
    std::vector<std::uint32_t> ids;
    tap.feed(
        bytes, [&](const imu::mavlink::Frame& f) { ids.push_back(f.msgid); }, t0 + 500ms);
    EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 30}));
    const auto s = stats.snapshot(t0 + 1s);
    EXPECT_EQ(s.frames, 2u);
    EXPECT_EQ(s.checksumErrors, 1u);
    EXPECT_EQ(s.framesLost, 0u);
    ASSERT_TRUE(s.heartbeatAgeSeconds);
    EXPECT_NEAR(*s.heartbeatAgeSeconds, 0.5, 1e-9);
}
