// The MAVLink telemetry source against a small TCP vehicle: attitude arrives, the parameters are
// fetched in full despite dropped PARAM_VALUEs, PARAM_SET is verified by the echo, and after the
// vehicle is killed and restarted on the same port the source reconnects and fetches again.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "fake_vehicle_server.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

using namespace imu;
using namespace imu::vehicle;

namespace {

template <typename Pred>
bool waitUntil(Pred pred, double seconds) {
    const double deadline = monotonicSeconds() + seconds;
    while (monotonicSeconds() < deadline) {
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pred();
}

}  // namespace

TEST(MavlinkSource, RejectsABadSpec) {
    Vehicle v;
    std::string error;
    EXPECT_FALSE(MavlinkTelemetrySource::fromSpec("tcp:localhost:0", v, error));
    EXPECT_FALSE(error.empty());
}

TEST(MavlinkSource, StreamsFetchesParametersAndSetsOne) {
    test::FakeVehicleServer server;
    ASSERT_TRUE(server.ok());
    Vehicle v;
    std::string error;
    auto source = MavlinkTelemetrySource::fromSpec("tcp:127.0.0.1:" + std::to_string(server.port()),
                                                   v, error);
    ASSERT_TRUE(source) << error;
    ASSERT_TRUE(source->start(error)) << error;

    ASSERT_TRUE(waitUntil([&] { return v.state().snapshot().attitudeUpdates > 50; }, 10));
    ASSERT_TRUE(waitUntil([&] { return v.parameterProgress().state == FetchState::Complete; }, 10))
        << v.parameterProgress().message;
    const auto snap = v.state().snapshot();
    EXPECT_EQ(snap.parameters.size(), server.paramCount());
    EXPECT_GT(server.readRequests(), 0u) << "dropped values must have been re-requested";
    std::printf("parameters: %zu received, %lu PARAM_REQUEST_READ for the dropped ones\n",
                snap.parameters.size(), server.readRequests());

    // Link health for the status bar.
    ASSERT_TRUE(waitUntil([&] { return v.linkHealth().framesPerS > 50; }, 3));
    const LinkHealth h = v.linkHealth();
    EXPECT_EQ(h.state, LinkState::Connected);
    EXPECT_EQ(h.checksumErrors, 0u);
    EXPECT_LT(h.lossPercent, 1.0);
    EXPECT_GT(h.bytesPerS, 1000);
    const auto stats = source->linkStats();
    ASSERT_TRUE(stats.heartbeatAgeSeconds.has_value());
    EXPECT_LT(*stats.heartbeatAgeSeconds, 1.5);

    v.setParameter("P3", 7.25f, 9, monotonicSeconds());
    std::vector<SetOutcome> outcomes;
    ASSERT_TRUE(waitUntil(
        [&] {
            auto more = v.takeSetOutcomes();
            outcomes.insert(outcomes.end(), more.begin(), more.end());
            return !outcomes.empty();
        },
        5));
    EXPECT_TRUE(outcomes[0].ok) << outcomes[0].message;
    EXPECT_FLOAT_EQ(v.state().snapshot().parameters.at("P3").value, 7.25f);

    source->stop();
    EXPECT_EQ(v.linkHealth().state, LinkState::Disconnected);
}

TEST(MavlinkSource, ReconnectsAfterTheVehicleRestartsAndFetchesAgain) {
    auto server = std::make_unique<test::FakeVehicleServer>();
    ASSERT_TRUE(server->ok());
    const int port = server->port();
    Vehicle v;
    std::string error;
    auto source =
        MavlinkTelemetrySource::fromSpec("tcp:127.0.0.1:" + std::to_string(port), v, error);
    ASSERT_TRUE(source && source->start(error)) << error;
    ASSERT_TRUE(waitUntil([&] { return v.parameterProgress().state == FetchState::Complete; }, 10));
    EXPECT_EQ(source->counters().connects, 1u);
    EXPECT_EQ(source->counters().parameterFetches, 1u);

    server->stop();  // killed
    ASSERT_TRUE(waitUntil([&] { return v.linkHealth().state == LinkState::Reconnecting; }, 3));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double restartedAt = monotonicSeconds();
    server = std::make_unique<test::FakeVehicleServer>(port);
    ASSERT_TRUE(server->ok()) << "port " << port << " not free again";

    const unsigned long updatesBefore = v.state().snapshot().attitudeUpdates;
    ASSERT_TRUE(
        waitUntil([&] { return v.state().snapshot().attitudeUpdates > updatesBefore + 10; }, 5));
    const double reconnectS = monotonicSeconds() - restartedAt;
    std::printf("attitude flowing again %.2f s after the vehicle restarted\n", reconnectS);
    EXPECT_LT(reconnectS, 1.5);
    ASSERT_TRUE(waitUntil(
        [&] {
            return source->counters().parameterFetches == 2 &&
                   v.parameterProgress().state == FetchState::Complete;
        },
        10))
        << v.parameterProgress().message;
    EXPECT_EQ(source->counters().connects, 2u);
    // The restart resets the sequence history: no loss is counted for it.
    EXPECT_EQ(source->linkStats().framesLost, 0u);
    source->stop();
}
