// Host EKF over a log's raw stream: scales, calibration parameters, agreement with the
// attitude in the log.
#include <gtest/gtest.h>

#include "log/host_ekf_replay.hpp"
#include "log/synthetic_tlog.hpp"
#include "log_test_util.hpp"

namespace {

using namespace imu::log;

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
