#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "math/euler.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/synthetic_source.hpp"

using namespace imu;
using namespace imu::vehicle;

// Body rates of the generator match the numerical derivative of its quaternion.
TEST(SyntheticSource, RatesMatchTheAttitude) {
    double worst = 0;
    for (double t = 0; t < 20; t += 0.37) {
        const double h = 1e-5;
        const auto a = SyntheticSource::attitudeAt(t);
        const auto b = SyntheticSource::attitudeAt(t + h);
        const Vec3 rv = quat::toRotationVector(quat::multiply(quat::conjugate(a.q), b.q)) / h;
        worst = std::max(worst, (rv - a.bodyRate).norm());
    }
    std::printf("worst body-rate error vs numerical derivative: %.2e rad/s\n", worst);
    EXPECT_LT(worst, 1e-4);
}

TEST(SyntheticSource, FeedsTheVehicleAndServesParameters) {
    Vehicle v;
    SyntheticSettings settings;
    settings.rateHz = 200;
    SyntheticSource source(v, settings);
    std::string error;
    ASSERT_TRUE(source.start(error)) << error;
    const double deadline = monotonicSeconds() + 10;
    while (monotonicSeconds() < deadline && (v.parameterProgress().state != FetchState::Complete ||
                                             v.state().snapshot().attitudeUpdates < 50))
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const auto snap = v.state().snapshot();
    EXPECT_GE(snap.attitudeUpdates, 50u);
    EXPECT_TRUE(snap.gps.received());
    EXPECT_EQ(v.parameterProgress().state, FetchState::Complete);
    EXPECT_EQ(snap.parameters.size(), snap.parameterCount);
    v.setParameter("MAG_DEC", 0.05f, 9, monotonicSeconds());
    std::vector<SetOutcome> outcomes;
    while (monotonicSeconds() < deadline && outcomes.empty()) {
        outcomes = v.takeSetOutcomes();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    source.stop();
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_TRUE(outcomes[0].ok) << outcomes[0].message;
    EXPECT_EQ(v.linkHealth().state, LinkState::Disconnected);
}
