// Host EKF over a log's raw stream: scales, calibration parameters, agreement with the
// attitude in the log.
#include <gtest/gtest.h>

#include "hostekf/host_ekf_replay.hpp"
#include "log/synthetic_tlog.hpp"
#include "log_test_util.hpp"
#include "sensors/gy85.hpp"

namespace {

using namespace imu::log;
using namespace imu::hostekf;

TEST(HostEkf, TracksTheSyntheticTurnAndAgreesWithTheLoggedAttitude) {
    imu::test::TempDir dir;
    SyntheticTlogOptions o;
    o.seconds = 30;
    ASSERT_TRUE(writeSyntheticTlog(dir.file("h.tlog"), o));
    std::string error;
    const auto file = TlogFile::open(dir.file("h.tlog"), error);
    ASSERT_TRUE(file) << error;
    const auto r = runHostEkf(*file);
    EXPECT_EQ(r.rawSamples, 3000u);
    EXPECT_EQ(r.firmwareAttitudes, 3000u);
    EXPECT_GE(r.attitudes.size(), 2990u);
    EXPECT_TRUE(r.parameters.magCalibrationSeen);
    EXPECT_EQ(r.restarts, 0u);
    std::printf(
        "host EKF vs logged attitude: all RMS %.3f max %.3f deg; settled (%llu) RMS %.3f "
        "max %.3f deg\n",
        r.all.rmsDeg, r.all.maxDeg, static_cast<unsigned long long>(r.settled.compared),
        r.settled.rmsDeg, r.settled.maxDeg);
    EXPECT_GT(r.settled.compared, 2000u);
    EXPECT_LT(r.settled.rmsDeg, 0.5);
    EXPECT_LT(r.settled.maxDeg, 1.5);
}

TEST(HostEkf, LoggedParametersAreTheFirstValueOfEach) {
    imu::test::TempDir dir;
    SyntheticTlogOptions o;
    o.seconds = 1;
    o.includeParameters = false;
    ASSERT_TRUE(writeSyntheticTlog(dir.file("p.tlog"), o));
    std::string error;
    const auto file = TlogFile::open(dir.file("p.tlog"), error);
    ASSERT_TRUE(file);
    const auto p = loggedParameters(*file);
    EXPECT_EQ(p.seen, 0);
    EXPECT_FALSE(p.magCalibrationSeen);
    EXPECT_EQ(p.magScale, (imu::quat::Vec3<double>(1, 1, 1)));
}

}  // namespace

namespace {

// Level, still, field north and down: counts as the firmware sends them.
imu::hostekf::RawImuSample levelSample(std::uint64_t timeUs) {
    imu::hostekf::RawImuSample s;
    s.timeUs = timeUs;
    s.accel = {0, 0, -256};
    s.mag = {218, 0, 436};  // 20 uT north, 40 uT down
    return s;
}

}  // namespace

TEST(HostEkf, IncrementalStepNoiseChangeGapsAndTimeReset) {
    HostEkf ekf;
    std::uint64_t t = 1000000;
    EXPECT_TRUE(ekf.step(levelSample(t)).has_value());  // initialised on the first sample
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(ekf.step(levelSample(t += 10000)));
    HostEkfNoise noise = ekf.noise();
    noise.accelNoise = 0.5;
    ekf.setNoise(noise);  // while running: nothing restarts
    EXPECT_FLOAT_EQ(ekf.estimator().params().accelNoise, 0.5f);
    const auto e = ekf.step(levelSample(t += 30000));  // two frames lost
    ASSERT_TRUE(e);
    EXPECT_EQ(ekf.counters().gaps, 1u);
    EXPECT_LT(imu::quat::angleBetween(e->q, imu::quat::identity<double>()), 0.01);
    EXPECT_EQ(ekf.counters().restarts, 1u);
    EXPECT_TRUE(ekf.step(levelSample(5000)));  // firmware restarted: time went back
    EXPECT_EQ(ekf.counters().timeResets, 1u);
    EXPECT_EQ(ekf.counters().restarts, 2u);
    ekf.reset();
    EXPECT_FALSE(ekf.initialised());
    RawImuSample overflow = levelSample(20000);
    overflow.mag[1] = imu::gy85::hmc5883l::kOverflow;
    EXPECT_TRUE(ekf.step(overflow));
    EXPECT_EQ(ekf.counters().magOverflows, 1u);
}
