// ReplayLink: pacing by log time at 1x and 10x (generous bounds), pause, seek, as fast as
// possible, controls from another thread.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "link/replay_link.hpp"
#include "log/synthetic_tlog.hpp"
#include "log_test_util.hpp"
#include "protocol/parser.hpp"

namespace {

using imu::link::ReplayLink;
using namespace imu::log;
using Clock = std::chrono::steady_clock;

struct ReplayFixture : ::testing::Test {
    imu::test::TempDir dir;
    std::shared_ptr<const TlogFile> file;
    void SetUp() override {
        SyntheticTlogOptions o;
        o.seconds = 20;
        ASSERT_TRUE(writeSyntheticTlog(dir.file("r.tlog"), o));
        std::string error;
        file = TlogFile::open(dir.file("r.tlog"), error);
        ASSERT_TRUE(file) << error;
    }
    // Reads for `wall` and returns the log time (s) of the newest frame delivered.
    double readFor(ReplayLink& link, std::chrono::milliseconds wall,
                   std::size_t* frames = nullptr) {
        imu::mavlink::Parser parser;
        std::uint8_t buf[2048];
        std::size_t count = 0;
        const auto end = Clock::now() + wall;
        while (Clock::now() < end) {
            const auto n = link.read(buf, std::chrono::milliseconds(5));
            if (n > 0)
                parser.feed(std::span<const std::uint8_t>(buf, std::size_t(n)),
                            [&](const imu::mavlink::Frame&) { ++count; });
        }
        if (frames) *frames = count;
        return link.recordsDelivered() > 0
                   ? double(file->timeUs(link.recordsDelivered() - 1) - file->startUs()) * 1e-6
                   : 0.0;
    }
};

TEST_F(ReplayFixture, OneTimesFollowsWallTime) {
    ReplayLink link(file);
    ASSERT_TRUE(link.open());
    const auto start = Clock::now();
    std::size_t frames = 0;
    const double logS = readFor(link, std::chrono::milliseconds(1000), &frames);
    const double wallS = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("1x: %.3f s log in %.3f s wall, clock %.3f s, %zu frames\n", logS, wallS,
                link.logTime(), frames);
    EXPECT_NEAR(logS / wallS, 1.0, 0.25);
    EXPECT_NEAR(link.logTime(), wallS, 0.25);
    EXPECT_EQ(frames, link.recordsDelivered());
}

TEST_F(ReplayFixture, TenTimesRunsTenTimesFaster) {
    ReplayLink link(file);
    ASSERT_TRUE(link.open());
    link.setSpeed(10);
    const auto start = Clock::now();
    const double logS = readFor(link, std::chrono::milliseconds(1000));
    const double wallS = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("10x: %.3f s log in %.3f s wall (%.2fx)\n", logS, wallS, logS / wallS);
    EXPECT_NEAR(logS / wallS, 10.0, 2.5);
    EXPECT_DOUBLE_EQ(link.speed(), 10.0);
    link.setSpeed(50);
    EXPECT_DOUBLE_EQ(link.speed(), ReplayLink::kMaxSpeed);
    link.setSpeed(0.01);
    EXPECT_DOUBLE_EQ(link.speed(), ReplayLink::kMinSpeed);
}

TEST_F(ReplayFixture, PauseStopsTheClockAndSeekJumps) {
    ReplayLink link(file);
    ASSERT_TRUE(link.open());
    readFor(link, std::chrono::milliseconds(300));
    link.pause();
    EXPECT_FALSE(link.playing());
    const double pausedAt = link.logTime();
    const std::uint64_t delivered = link.recordsDelivered();
    readFor(link, std::chrono::milliseconds(300));
    EXPECT_DOUBLE_EQ(link.logTime(), pausedAt);
    EXPECT_EQ(link.recordsDelivered(), delivered);

    link.seek(12.5);  // paused: the clock stands at the seek target
    EXPECT_NEAR(link.logTime(), 12.5, 1e-6);
    link.play();
    std::uint8_t buf[512];
    ASSERT_GT(link.read(buf, std::chrono::milliseconds(200)), 0);
    const auto next = file->lowerBound(file->startUs() + 12'500'000);
    EXPECT_GT(link.recordsDelivered(), delivered);
    EXPECT_GE(file->timeUs(next), file->startUs() + 12'500'000);
    // Still playing: the clock moves on from 0 at 1x, by at most the wall time since the seek
    // (bounded by that time, not by a fixed figure: a loaded machine can pause this thread).
    const auto beforeSeek = Clock::now();
    link.seek(-3);
    const double afterSeek = link.logTime();
    const double wallSinceSeek = std::chrono::duration<double>(Clock::now() - beforeSeek).count();
    EXPECT_GE(afterSeek, 0.0);
    EXPECT_LE(afterSeek, wallSinceSeek + 1e-3);
    link.seek(1e9);
    EXPECT_NEAR(link.logTime(), file->durationS(), 1e-5);
}

TEST_F(ReplayFixture, AsFastAsPossibleDeliversEverythingAndControlsAreThreadSafe) {
    ReplayLink link(file);
    ASSERT_TRUE(link.open());
    link.setSpeed(ReplayLink::kAsFastAsPossible);
    std::atomic<bool> done{false};
    std::thread gui([&] {  // another thread pokes the controls meanwhile
        while (!done) {
            (void)link.logTime();
            (void)link.atEnd();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    std::uint8_t buf[4096];
    std::uint64_t bytes = 0;
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (!link.atEnd() && Clock::now() < deadline) {
        const auto n = link.read(buf, std::chrono::milliseconds(5));
        ASSERT_GE(n, 0);
        bytes += std::uint64_t(n);
    }
    done = true;
    gui.join();
    EXPECT_TRUE(link.atEnd());
    EXPECT_EQ(link.recordsDelivered(), file->size());
    EXPECT_EQ(bytes, link.counters().bytesIn);
    EXPECT_NEAR(link.logTime(), file->durationS(), 1e-5);
    EXPECT_EQ(link.read(buf, std::chrono::milliseconds(1)), 0);  // at the end: open, nothing
    const std::uint8_t out[3] = {1, 2, 3};
    EXPECT_EQ(link.write(out, std::chrono::milliseconds(1)), 3);
    link.close();
    EXPECT_EQ(link.read(buf, std::chrono::milliseconds(1)), -1);
}

TEST(ReplayLinkOpen, MissingFileFailsWithAMessage) {
    ReplayLink link(std::string("/nonexistent/x.tlog"));
    EXPECT_FALSE(link.open());
    EXPECT_NE(link.lastError().find("x.tlog"), std::string::npos);
    EXPECT_EQ(link.state(), imu::link::LinkState::Closed);
}

}  // namespace
