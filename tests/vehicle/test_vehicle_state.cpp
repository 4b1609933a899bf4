#include <gtest/gtest.h>

#include "math/euler.hpp"
#include "vehicle/vehicle.hpp"

using namespace imu;
using namespace imu::vehicle;

TEST(VehicleState, NothingReceivedAtStart) {
    VehicleState s;
    const VehicleSnapshot snap = s.snapshot();
    EXPECT_FALSE(snap.attitude.received());
    EXPECT_FALSE(snap.gps.received());
    EXPECT_LT(snap.heartbeat.age(10), 0);
}

TEST(VehicleState, AttitudeGivesEulerAndTime) {
    VehicleState s;
    AttitudeInput a;
    a.q = quat::fromEuler(0.1, -0.2, 1.5);
    a.bodyRate = Vec3(0.01, 0.02, 0.03);
    s.apply(a, 5.0);
    const auto att = s.attitude();
    ASSERT_TRUE(att.received());
    EXPECT_DOUBLE_EQ(att.updatedAt, 5.0);
    EXPECT_NEAR(att.value.euler.roll, 0.1, 1e-12);
    EXPECT_NEAR(att.value.euler.pitch, -0.2, 1e-12);
    EXPECT_NEAR(att.value.euler.yaw, 1.5, 1e-12);
    EXPECT_NEAR(att.value.bodyRate[2], 0.03, 1e-15);
    EXPECT_EQ(s.snapshot().attitudeUpdates, 1u);
}

TEST(VehicleState, UnnormalisedQuaternionIsNormalised) {
    VehicleState s;
    AttitudeInput a;
    a.q = Quat(2, 0, 0, 0);
    s.apply(a, 1.0);
    EXPECT_NEAR(s.attitude().value.q.norm(), 1.0, 1e-12);
}

TEST(VehicleState, GpsKeepsLastFixWhenFixIsLost) {
    VehicleState s;
    GpsInput fix;
    fix.fixType = 3;
    fix.latDeg = 48.8;
    fix.satellites = 8;
    s.apply(fix, 1.0);
    GpsInput lost;
    lost.fixType = 1;
    s.apply(lost, 2.0);
    const auto snap = s.snapshot();
    EXPECT_EQ(snap.gps.value.fixType, 1);
    EXPECT_DOUBLE_EQ(snap.lastFixAt, 1.0);
    EXPECT_DOUBLE_EQ(snap.lastFix.latDeg, 48.8);
}

TEST(VehicleState, StatusTextsAreBounded) {
    VehicleState s(3);
    for (int i = 0; i < 10; ++i) s.apply(StatusTextInput{6, "t" + std::to_string(i)}, i);
    const auto snap = s.snapshot();
    ASSERT_EQ(snap.statusTexts.size(), 3u);
    EXPECT_EQ(snap.statusTexts.front().text, "t7");
    EXPECT_EQ(snap.statusTexts.back().text, "t9");
}

TEST(VehicleState, ParametersCarryTimeAndVersion) {
    VehicleState s;
    s.apply(ParamValueInput{"MAG_DEC", 0.02f, 9, 3, 0}, 4.0);
    s.apply(ParamValueInput{"MAG_DEC", 0.03f, 9, 3, 0}, 5.0);
    const auto snap = s.snapshot();
    EXPECT_EQ(snap.parametersVersion, 2u);
    EXPECT_EQ(snap.parameterCount, 3);
    EXPECT_FLOAT_EQ(snap.parameters.at("MAG_DEC").value, 0.03f);
    EXPECT_DOUBLE_EQ(snap.parameters.at("MAG_DEC").updatedAt, 5.0);
}

TEST(Vehicle, IngestFillsSeries) {
    Vehicle v(100);
    for (int i = 0; i < 10; ++i) {
        AttitudeInput a;
        a.q = quat::fromEuler(0.01 * i, 0.0, 0.0);
        v.ingest(a, i * 0.01);
        ScaledImuInput imu;
        imu.accel = Vec3(0, 0, -9.8);
        v.ingest(imu, i * 0.01);
    }
    std::vector<SeriesPoint> roll;
    ASSERT_TRUE(v.series().copyWindow(series::kRoll, 0, 1, 100, roll));
    ASSERT_EQ(roll.size(), 10u);
    EXPECT_NEAR(roll.back().value, 0.09, 1e-12);
    EXPECT_EQ(v.series().size(series::kAccelZ), 10u);
}

TEST(MessageStats, CountsRateAndLastFields) {
    MessageStats stats(1.0);
    for (int i = 0; i <= 200; ++i) {
        const MessageField f[] = {{"roll", double(i)}};
        stats.record(30, "ATTITUDE", i * 0.01, f, 1);
    }
    auto snap = stats.snapshot(2.0);
    ASSERT_EQ(snap.size(), 1u);
    EXPECT_EQ(snap[0].count, 201u);
    EXPECT_NEAR(snap[0].rateHz, 100.0, 1.0);
    EXPECT_DOUBLE_EQ(snap[0].fields[0].value, 200.0);
    snap = stats.snapshot(10.0);  // stopped
    EXPECT_EQ(snap[0].rateHz, 0.0);
}
