#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "link/baud_probe.hpp"
#include "link/link_runner.hpp"
#include "link/mavlink_monitor.hpp"
#include "link/serial_link.hpp"
#include "link_test_util.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

// The device "talks" at 115200: at any other rate the receiver sees only garbage.
std::vector<std::uint8_t> deviceAt115200(int baud) {
    static std::uint32_t seed = 7;
    if (baud == 115200) return test::goodStream(1);
    return test::noise(64, ++seed);
}

BaudProbeOptions fastOptions() {
    BaudProbeOptions options;
    options.timePerRate = 300ms;
    return options;
}

}  // namespace

TEST(MavlinkFrameValidator, AcceptsGoldenFramesRejectsDamage) {
    MavlinkFrameValidator validator;
    EXPECT_EQ(validator.feed(test::goodStream(2)), 4u);
    auto damaged = test::kAttitude;
    damaged[15] ^= 0x01;
    EXPECT_EQ(validator.feed(damaged), 0u);
    EXPECT_EQ(validator.feed(test::noise(500)), 0u);
}

TEST(BaudProbe, LocksOnTheRateWithValidFrames) {
    test::FakeLink link(deviceAt115200);
    ASSERT_TRUE(link.open());
    MavlinkFrameValidator validator;
    const auto result = probeBaud(link, validator, fastOptions());
    ASSERT_TRUE(result.locked()) << result.error;
    EXPECT_EQ(result.baud, 115200);
    EXPECT_EQ(link.baud(), 115200);
    EXPECT_EQ(link.baudsTried, (std::vector<int>{921600, 460800, 230400, 115200}));
    ASSERT_EQ(result.trials.size(), 4u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(result.trials[i].goodFrames, 0u);
        EXPECT_GT(result.trials[i].bytes, 0u);
        EXPECT_LE(result.trials[i].elapsed, 400ms);  // bounded per rate
    }
    EXPECT_GE(result.trials[3].goodFrames, 2u);
    EXPECT_FALSE(result.bytes.empty());  // handed on to the parser
    std::printf("probe: locked at %d after %zu trials, %lld ms at the locked rate\n", result.baud,
                result.trials.size(), static_cast<long long>(result.trials[3].elapsed.count()));
}

TEST(BaudProbe, PreferredRateFirst) {
    test::FakeLink link(deviceAt115200);
    ASSERT_TRUE(link.open());
    MavlinkFrameValidator validator;
    const auto result = probeBaud(link, validator, fastOptions(), 115200);
    ASSERT_TRUE(result.locked());
    EXPECT_EQ(link.baudsTried, (std::vector<int>{115200}));
}

TEST(BaudProbe, NoValidFramesAtAnyRate) {
    test::FakeLink link([](int) { return test::noise(64); });
    ASSERT_TRUE(link.open());
    MavlinkFrameValidator validator;
    BaudProbeOptions options;
    options.timePerRate = 100ms;
    const auto result = probeBaud(link, validator, options);
    EXPECT_FALSE(result.locked());
    EXPECT_EQ(result.trials.size(), 5u);
    EXPECT_NE(result.error.find("no valid frames"), std::string::npos) << result.error;
}

TEST(BaudProbe, OnePerfectFrameIsNotEnough) {
    // A lone valid frame in noise can be luck; the probe wants framesToLock (2) of them.
    int calls = 0;
    test::FakeLink link([&](int) {
        return ++calls == 3 ? test::kHeartbeat : test::noise(32, std::uint32_t(calls));
    });
    ASSERT_TRUE(link.open());
    MavlinkFrameValidator validator;
    BaudProbeOptions options;
    options.rates = {115200};
    options.timePerRate = 100ms;
    EXPECT_FALSE(probeBaud(link, validator, options).locked());
}

// End to end on a real pseudo-terminal: the far side reads the line rate the slave is set to
// (a pty master sees the slave's termios) and sends valid frames only at 115200, noise otherwise.
TEST(BaudProbe, RunnerAutoBaudOnPtyPair) {
    test::PtyPair pty;
    std::atomic<bool> stop{false};
    std::thread device([&] {
        std::uint32_t seed = 1;
        while (!stop) {
            const auto chunk =
                pty.slaveSpeed() == B115200 ? test::goodStream(1) : test::noise(64, ++seed);
            [[maybe_unused]] auto n = ::write(pty.master, chunk.data(), chunk.size());
            std::this_thread::sleep_for(5ms);
        }
    });

    LinkRunnerOptions options;
    options.autoBaud = true;
    options.probe = fastOptions();
    options.validatorFactory = mavlinkValidatorFactory();
    LinkRunner runner(std::make_unique<SerialLink>(pty.slavePath, 921600), options);
    const auto start = std::chrono::steady_clock::now();
    runner.start();
    const bool open = runner.waitForState(LinkState::Open, 5s);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(open) << runner.lastError();
    EXPECT_EQ(runner.counters().baud, 115200);
    std::printf("pty auto-baud: locked at %d in %.2f s\n", runner.counters().baud, seconds);

    // What arrives after the lock parses cleanly.
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 100 && got.size() < 400; ++i) {
        runner.receive(got);
        std::this_thread::sleep_for(5ms);
    }
    MavlinkFrameValidator validator;
    EXPECT_GE(validator.feed(got), 4u);
    runner.stop();
    stop = true;
    device.join();
}
