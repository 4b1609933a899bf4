// The host EKF controller (hostekf/host_estimator.hpp) on a synthetic stream fed through the
// MAVLink adapter into a Vehicle, as the GUI sees it: it follows the firmware's attitude, takes
// the firmware's parameters, applies noise changes while running and restarts on request.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hostekf/host_estimator.hpp"
#include "log/synthetic_tlog.hpp"
#include "math/units.hpp"
#include "protocol/parser.hpp"
#include "vehicle/mavlink_adapter.hpp"

using namespace imu;

namespace {

struct Record {
    double t;
    std::vector<std::uint8_t> frame;
};

std::vector<Record> syntheticRecords(double seconds) {
    log::SyntheticTlogOptions o;
    o.seconds = seconds;
    std::vector<Record> out;
    log::generateSyntheticTlog(o, [&](std::uint64_t us, std::span<const std::uint8_t> f) {
        out.push_back({double(us - o.startUs) * 1e-6, {f.begin(), f.end()}});
    });
    return out;
}

// Feeds the records into the vehicle a display frame (1/30 s) at a time, calling `tick` after
// each frame like the GUI timer.
template <typename Tick>
void play(const std::vector<Record>& records, vehicle::Vehicle& v, Tick&& tick) {
    vehicle::MavlinkAdapter adapter(v);
    mavlink::Parser parser;
    double nextTick = 1.0 / 30;
    for (const Record& r : records) {
        while (r.t >= nextTick) {
            tick(nextTick);
            nextTick += 1.0 / 30;
        }
        parser.feed(r.frame, [&](const mavlink::Frame& f) { adapter.ingest(f, r.t); });
    }
    tick(nextTick);
}

double angleDeg(const vehicle::Quat& a, const vehicle::Quat& b) {
    return units::radToDeg(quat::angleBetween(a, b));
}

}  // namespace

TEST(HostEstimator, FollowsTheFirmwareAttitude) {
    const auto records = syntheticRecords(30);
    vehicle::Vehicle v;
    hostekf::HostEstimator host(v);
    host.setEnabled(true);
    double worstSettled = 0;
    play(records, v, [&](double t) {
        host.update();
        if (t > 5.0 && host.status().differenceDeg)
            worstSettled = std::max(worstSettled, *host.status().differenceDeg);
    });
    const auto& s = host.status();
    std::printf(
        "host EKF vs firmware (synthetic 30 s, 10 deg/s yaw): %llu cycles matched, last 10 s "
        "RMS %.4f deg max %.4f deg, worst after 5 s %.4f deg, %llu samples, %llu lost\n",
        (unsigned long long)s.compared, s.differenceRmsDeg, s.differenceMaxDeg, worstSettled,
        (unsigned long long)s.samples, (unsigned long long)s.lost);
    EXPECT_TRUE(s.initialised);
    EXPECT_TRUE(s.firmwareParameters);
    EXPECT_EQ(s.samples, 3000u);
    EXPECT_EQ(s.lost, 0u);
    EXPECT_GE(s.compared, 2990u);
    EXPECT_LT(s.differenceRmsDeg, 0.5);
    EXPECT_LT(worstSettled, 0.5);
    ASSERT_TRUE(s.attitude);
    EXPECT_LT(angleDeg(*s.attitude, v.state().attitude().value.q), 0.5);
    EXPECT_GT(v.series().size(hostekf::series::kHostYaw), 2990u);
    EXPECT_GE(v.series().size(hostekf::series::kHostDifference), s.compared);
    EXPECT_EQ(s.restarts, 0u);
}

TEST(HostEstimator, NoiseChangesApplyWhileRunning) {
    const auto records = syntheticRecords(20);
    vehicle::Vehicle v;
    hostekf::HostEstimator reference(v), tuned(v);  // two readers of one stream
    reference.setEnabled(true);
    tuned.setEnabled(true);
    hostekf::HostEkfNoise n = tuned.firmwareNoise();
    n.magNoise *= 100;  // the magnetometer hardly counts: yaw from the gyro
    n.gyroNoise *= 10;
    double divergedDeg = 0;
    bool changed = false;
    bool sameBefore = true;  // until the change the two step the same samples identically
    std::uint64_t filterStartsBefore = 0;
    play(records, v, [&](double t) {
        reference.update();
        if (t > 10 && !changed) {
            tuned.update();
            filterStartsBefore = tuned.status().ekf.restarts;
            tuned.setNoise(n);
            changed = true;
        }
        tuned.update();
        if (reference.status().attitude && tuned.status().attitude) {
            const double deg = angleDeg(*reference.status().attitude, *tuned.status().attitude);
            if (changed)
                divergedDeg = std::max(divergedDeg, deg);
            else
                sameBefore = sameBefore && *reference.status().attitude == *tuned.status().attitude;
        }
    });
    std::printf("noise x100 on the magnetometer, x10 on the gyro: attitudes apart by %.5f deg\n",
                divergedDeg);
    EXPECT_TRUE(sameBefore) << "the two estimators differed before the noise change";
    EXPECT_GT(divergedDeg, 1e-4) << "the noise change did not move the attitude";
    EXPECT_TRUE(tuned.status().noiseOverridden);
    EXPECT_DOUBLE_EQ(tuned.noise().magNoise, n.magNoise);
    EXPECT_EQ(tuned.status().restarts, 0u) << "a noise change does not restart the filter";
    EXPECT_EQ(tuned.status().ekf.restarts, filterStartsBefore);
    EXPECT_TRUE(tuned.status().initialised);

    tuned.useFirmwareNoise();
    EXPECT_FALSE(tuned.status().noiseOverridden);
    EXPECT_DOUBLE_EQ(tuned.noise().magNoise, tuned.firmwareNoise().magNoise);
}

TEST(HostEstimator, TakesTheFirmwareParametersAndKeepsTheUsersNoise) {
    vehicle::Vehicle v;
    hostekf::HostEstimator host(v);
    host.setEnabled(true);
    host.update();
    EXPECT_FALSE(host.status().firmwareParameters);
    EXPECT_FLOAT_EQ(float(host.noise().gyroNoise), 0.0035f);

    v.ingest(vehicle::ParamValueInput{"EKF_GYR_NSE", 0.01f, 9, 21, 10}, 1.0);
    host.update();
    EXPECT_TRUE(host.status().firmwareParameters);
    EXPECT_FLOAT_EQ(float(host.firmwareNoise().gyroNoise), 0.01f);
    EXPECT_FLOAT_EQ(float(host.noise().gyroNoise), 0.01f);

    hostekf::HostEkfNoise mine = host.noise();
    mine.accelNoise = 0.5;
    host.setNoise(mine);
    v.ingest(vehicle::ParamValueInput{"EKF_ACC_NSE", 0.07f, 9, 21, 11}, 2.0);
    host.update();
    EXPECT_FLOAT_EQ(float(host.firmwareNoise().accelNoise), 0.07f);
    EXPECT_DOUBLE_EQ(host.noise().accelNoise, 0.5) << "the user's setting stays";
    host.useFirmwareNoise();
    EXPECT_FLOAT_EQ(float(host.noise().accelNoise), 0.07f);
}

TEST(HostEstimator, RestartsOnRequestAndAfterAJumpInTime) {
    const auto records = syntheticRecords(4);
    vehicle::Vehicle v;
    hostekf::HostEstimator host(v);
    host.setEnabled(true);
    play(records, v, [&](double) { host.update(); });
    ASSERT_TRUE(host.status().initialised);
    host.restart();
    EXPECT_FALSE(host.status().differenceDeg);
    EXPECT_EQ(host.status().restarts, 1u);

    // A RAW_IMU 5 s later (a replay seek): restarted, not predicted over 5 s.
    vehicle::RawImuInput r;
    r.timeS = 20.0;
    r.accel = {0, 0, -256};
    r.mag = {200, 0, 400};
    v.ingest(r, 20.0);
    host.update();
    r.timeS = 25.0;
    v.ingest(r, 25.0);
    host.update();
    EXPECT_EQ(host.status().restarts, 2u);
    EXPECT_TRUE(host.status().initialised);
    ASSERT_TRUE(host.status().attitude);
    EXPECT_LT(std::abs(host.status().euler.roll), 1e-3);

    // Off: nothing is read; on again: from the oldest sample still held.
    host.setEnabled(false);
    const auto before = host.status().samples;
    host.update();
    EXPECT_EQ(host.status().samples, before);
    EXPECT_FALSE(host.status().enabled);
}
