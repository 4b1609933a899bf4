// The ground station's MAVLink source against the real firmware host port (imu-sitl): over TCP
// and over the pseudo-terminal (with the automatic baud probe), parameters fetched in full and
// written, and a reconnect after imu-sitl is killed and started again on the same port.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "../support/sitl_child.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

using namespace imu;
using namespace imu::vehicle;

namespace {

constexpr std::size_t kFirmwareParameters = 21;  // firmware/app/params.hpp

template <typename Pred>
bool waitUntil(Pred pred, double seconds) {
    const double deadline = monotonicSeconds() + seconds;
    while (monotonicSeconds() < deadline) {
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pred();
}

std::unique_ptr<MavlinkTelemetrySource> connect(Vehicle& v, const std::string& spec) {
    std::string error;
    auto source = MavlinkTelemetrySource::fromSpec(spec, v, error);
    EXPECT_TRUE(source) << error;
    if (source) {
        EXPECT_TRUE(source->start(error)) << error;
    }
    return source;
}

void expectHealthyStream(Vehicle& v, MavlinkTelemetrySource& source, const char* what) {
    ASSERT_TRUE(waitUntil([&] { return v.state().snapshot().attitudeUpdates > 100; }, 15))
        << what << ": " << source.lastError();
    ASSERT_TRUE(waitUntil([&] { return v.parameterProgress().state == FetchState::Complete; }, 15))
        << what << ": " << v.parameterProgress().message;
    ASSERT_TRUE(waitUntil([&] { return v.linkHealth().framesPerS > 200; }, 5));
    const auto snap = v.state().snapshot();
    EXPECT_EQ(snap.parameters.size(), kFirmwareParameters);
    EXPECT_EQ(snap.parameters.count("MAG_DEC"), 1u);
    EXPECT_TRUE(snap.heartbeat.received());
    EXPECT_TRUE(snap.scaledImu.received());
    EXPECT_TRUE(snap.rawImu.received());
    EXPECT_TRUE(snap.sensors.received());
    const double g = snap.scaledImu.value.accel.norm();
    EXPECT_NEAR(g, 9.81, 0.6) << "the static board feels gravity in m/s^2";
    const LinkHealth h = v.linkHealth();
    const auto stats = source.linkStats();
    std::printf(
        "%s: %.0f B/s, %.0f frames/s, loss %.2f %%, %lu checksum errors, heartbeat age %.2f s\n",
        what, h.bytesPerS, h.framesPerS, h.lossPercent, h.checksumErrors,
        stats.heartbeatAgeSeconds.value_or(-1));
    EXPECT_EQ(h.state, LinkState::Connected);
    EXPECT_EQ(h.checksumErrors, 0u);
    EXPECT_LT(h.lossPercent, 1.0);
    ASSERT_TRUE(stats.heartbeatAgeSeconds.has_value());
    EXPECT_LT(*stats.heartbeatAgeSeconds, 2.0);
}

}  // namespace

TEST(SourceAgainstSitl, OverTcp) {
    test::SitlChild sitl(IMU_SITL_PATH, {"--tcp", "auto", "--no-pty", "--motion", "static"});
    ASSERT_NE(sitl.tcpPort(), 0) << sitl.output();
    Vehicle v;
    auto source = connect(v, "tcp:127.0.0.1:" + std::to_string(sitl.tcpPort()));
    ASSERT_TRUE(source);
    expectHealthyStream(v, *source, "tcp");

    // MAG_DEC is in degrees on the firmware; a write is verified by its echo.
    v.setParameter("MAG_DEC", -1.75f, 9, monotonicSeconds());
    std::vector<SetOutcome> outcomes;
    ASSERT_TRUE(waitUntil(
        [&] {
            for (auto& o : v.takeSetOutcomes()) outcomes.push_back(o);
            return !outcomes.empty();
        },
        5));
    EXPECT_TRUE(outcomes[0].ok) << outcomes[0].message;
    EXPECT_FLOAT_EQ(v.state().snapshot().parameters.at("MAG_DEC").value, -1.75f);
    source->stop();
}

TEST(SourceAgainstSitl, OverThePseudoTerminalWithBaudProbe) {
    const std::string link = "/tmp/gslink-test-" + std::to_string(::getpid()) + ".pty";
    test::SitlChild sitl(IMU_SITL_PATH, {"--tcp", "0", "--pty-link", link, "--motion", "static"});
    ASSERT_FALSE(sitl.ptyPath().empty()) << sitl.output();
    Vehicle v;
    auto source = connect(v, "serial:" + link + ":auto");
    ASSERT_TRUE(source);
    expectHealthyStream(v, *source, "pty");
    EXPECT_NE(source->runnerCounters().baud, 0) << "the probe locked on a rate";
    source->stop();
}

TEST(SourceAgainstSitl, ReconnectsAfterSitlIsKilledAndRestarted) {
    const int port = test::freeTcpPort();
    const std::vector<std::string> args = {"--tcp", std::to_string(port), "--no-pty", "--motion",
                                           "tumble"};
    auto sitl = std::make_unique<test::SitlChild>(IMU_SITL_PATH, args);
    ASSERT_EQ(sitl->tcpPort(), port) << sitl->output();
    Vehicle v;
    auto source = connect(v, "tcp:127.0.0.1:" + std::to_string(port));
    ASSERT_TRUE(source);
    ASSERT_TRUE(waitUntil([&] { return v.parameterProgress().state == FetchState::Complete; }, 15));

    sitl->stop(SIGKILL);
    ASSERT_TRUE(waitUntil([&] { return v.linkHealth().state == LinkState::Reconnecting; }, 3));
    const double restartAt = monotonicSeconds();
    sitl = std::make_unique<test::SitlChild>(IMU_SITL_PATH, args);
    ASSERT_EQ(sitl->tcpPort(), port) << sitl->output();
    const double listeningAfter = monotonicSeconds() - restartAt;
    const unsigned long before = v.state().snapshot().attitudeUpdates;
    ASSERT_TRUE(waitUntil([&] { return v.state().snapshot().attitudeUpdates > before + 10; }, 5));
    const double flowingAfter = monotonicSeconds() - restartAt;
    std::printf("imu-sitl restarted: listening after %.2f s, attitude flowing after %.2f s\n",
                listeningAfter, flowingAfter);
    EXPECT_LT(flowingAfter - listeningAfter, 1.0) << "reconnect took too long";
    ASSERT_TRUE(waitUntil(
        [&] {
            return source->counters().parameterFetches == 2 &&
                   v.parameterProgress().state == FetchState::Complete;
        },
        15))
        << v.parameterProgress().message;
    EXPECT_EQ(source->counters().connects, 2u);
    EXPECT_EQ(v.state().snapshot().parameters.size(), kFirmwareParameters);
    source->stop();
}
