// The MAVLink adapter: every message the ground station uses lands in the vehicle state in SI
// units; the inspector gets every field; ATTITUDE yields to ATTITUDE_QUATERNION.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "protocol/mavlink.hpp"
#include "vehicle/mavlink_adapter.hpp"

using namespace imu;
using namespace imu::vehicle;
namespace msg = imu::mavlink::msg;

namespace {

// Encodes `m` as the vehicle (1:1) and feeds it through a parser into the adapter.
template <typename M>
bool feed(MavlinkAdapter& adapter, const M& m, double now, uint8_t sysid = 1) {
    static mavlink::Encoder encoder(1, 1);
    std::array<uint8_t, mavlink::kMaxFrameLength> buf{};
    const std::size_t n =
        mavlink::encodeFrame(m, mavlink::FrameHeader{encoder.nextSequence(), sysid, 1}, buf);
    mavlink::Parser parser;
    bool used = false;
    parser.feed(std::span<const uint8_t>(buf.data(), n),
                [&](const mavlink::Frame& f) { used = adapter.ingest(f, now); });
    return used;
}

msg::Heartbeat heartbeat() {
    msg::Heartbeat hb;
    hb.type = 2;
    hb.systemStatus = 4;
    return hb;
}

}  // namespace

TEST(MavlinkAdapter, ConvertsUnitsIntoTheVehicleState) {
    Vehicle v;
    MavlinkAdapter a(v);
    EXPECT_TRUE(feed(a, heartbeat(), 1.0));
    EXPECT_EQ(a.vehicleSystemId(), 1);

    msg::AttitudeQuaternion q;
    q.timeBootMs = 1500;
    const auto truth = quat::fromEuler(0.3, -0.2, 1.1);
    q.q1 = float(truth[0]);
    q.q2 = float(truth[1]);
    q.q3 = float(truth[2]);
    q.q4 = float(truth[3]);
    q.rollspeed = 0.1f;
    EXPECT_TRUE(feed(a, q, 1.1));

    msg::ScaledImu s;
    s.zacc = -1000;  // mG
    s.xgyro = 250;   // mrad/s
    s.xmag = 388;    // mgauss
    EXPECT_TRUE(feed(a, s, 1.2));

    msg::RawImu r;
    r.xmag = -123;
    EXPECT_TRUE(feed(a, r, 1.2));

    msg::GpsRawInt g;
    g.timeUsec = 5'000'000;
    g.fixType = 3;
    g.lat = 210285000;
    g.lon = 1058542000;
    g.alt = 15500;
    g.eph = 90;
    g.vel = 150;
    g.cog = 9000;
    g.satellitesVisible = 9;
    EXPECT_TRUE(feed(a, g, 1.3));

    msg::SysStatus ss;
    ss.onboardControlSensorsHealth = 0x27;
    ss.load = 310;
    EXPECT_TRUE(feed(a, ss, 1.4));

    msg::Statustext st;
    st.severity = 4;
    st.text = mavlink::makeText<50>("params: defaults");
    EXPECT_TRUE(feed(a, st, 1.5));

    msg::ParamValue pv;
    pv.paramId = mavlink::makeText<16>("MAG_DEC");
    pv.paramValue = -1.74f;
    pv.paramCount = 21;
    pv.paramIndex = 6;
    pv.paramType = 9;
    EXPECT_TRUE(feed(a, pv, 1.6));

    msg::CommandAck ack;
    ack.command = 241;
    ack.result = 0;
    EXPECT_TRUE(feed(a, ack, 1.7));

    const VehicleSnapshot snap = v.state().snapshot();
    EXPECT_EQ(snap.heartbeat.value.systemStatus, 4);
    EXPECT_NEAR(snap.attitude.value.euler.roll, 0.3, 1e-6);
    EXPECT_NEAR(snap.attitude.value.euler.pitch, -0.2, 1e-6);
    EXPECT_NEAR(snap.attitude.value.euler.yaw, 1.1, 1e-6);
    EXPECT_DOUBLE_EQ(snap.attitude.value.timeBootS, 1.5);
    EXPECT_NEAR(snap.attitude.value.bodyRate[0], 0.1, 1e-7);
    EXPECT_NEAR(snap.scaledImu.value.accel[2], -units::kStandardGravity, 1e-9);
    EXPECT_NEAR(snap.scaledImu.value.gyro[0], 0.25, 1e-12);
    EXPECT_NEAR(snap.scaledImu.value.mag[0], 38.8, 1e-12);
    EXPECT_EQ(snap.rawImu.value.mag[0], -123);
    EXPECT_TRUE(snap.gps.value.hasFix());
    EXPECT_NEAR(snap.gps.value.latDeg, 21.0285, 1e-9);
    EXPECT_NEAR(snap.gps.value.lonDeg, 105.8542, 1e-9);
    EXPECT_NEAR(snap.gps.value.altM, 15.5, 1e-9);
    EXPECT_NEAR(snap.gps.value.hdop, 0.9, 1e-12);
    EXPECT_NEAR(snap.gps.value.speedMps, 1.5, 1e-12);
    EXPECT_NEAR(snap.gps.value.courseRad, M_PI / 2, 1e-12);
    EXPECT_EQ(snap.gps.value.satellites, 9);
    EXPECT_NEAR(snap.sensors.value.loadFraction, 0.31, 1e-12);
    ASSERT_EQ(snap.statusTexts.size(), 1u);
    EXPECT_EQ(snap.statusTexts.back().text, "params: defaults");
    EXPECT_EQ(snap.statusTexts.back().severity, 4);
    ASSERT_EQ(snap.parameters.count("MAG_DEC"), 1u);
    EXPECT_FLOAT_EQ(snap.parameters.at("MAG_DEC").value, -1.74f);
    EXPECT_EQ(snap.parameterCount, 21);
    EXPECT_EQ(snap.commandAck.value.command, 241);
    EXPECT_EQ(a.counters().ingested, 9u);

    // The inspector has every message with its fields, by name.
    const auto records = v.messages().snapshot(2.0);
    EXPECT_EQ(records.size(), 9u);
    bool sawLat = false;
    for (const auto& rec : records)
        for (const auto& f : rec.fields)
            if (rec.name == "GPS_RAW_INT" && std::string(f.name) == "lat") {
                sawLat = true;
                EXPECT_DOUBLE_EQ(f.value, 210285000.0);
            }
    EXPECT_TRUE(sawLat);
}

TEST(MavlinkAdapter, UnknownGpsFieldsAndNoFix) {
    Vehicle v;
    MavlinkAdapter a(v);
    msg::GpsRawInt g;
    g.fixType = 1;
    g.eph = 0xFFFF;
    g.vel = 0xFFFF;
    g.cog = 0xFFFF;
    feed(a, g, 1.0);
    const auto gps = v.state().snapshot().gps.value;
    EXPECT_FALSE(gps.hasFix());
    EXPECT_LT(gps.hdop, 0);
    EXPECT_EQ(gps.speedMps, 0);
    EXPECT_EQ(gps.courseRad, 0);
}

TEST(MavlinkAdapter, AttitudeOnlyWithoutQuaternionStream) {
    Vehicle v;
    MavlinkAdapter a(v, 0.5);
    msg::Attitude e;
    e.timeBootMs = 100;
    e.roll = 0.5f;
    EXPECT_TRUE(feed(a, e, 1.0));  // no quaternion yet: the Euler message is used
    EXPECT_NEAR(v.state().snapshot().attitude.value.euler.roll, 0.5, 1e-6);

    msg::AttitudeQuaternion q;
    q.timeBootMs = 110;
    q.q1 = 1;
    EXPECT_TRUE(feed(a, q, 1.01));
    e.timeBootMs = 120;
    EXPECT_FALSE(feed(a, e, 1.02));  // the quaternion stream wins
    EXPECT_EQ(v.state().snapshot().attitudeUpdates, 2u);
    EXPECT_TRUE(feed(a, e, 2.0));  // quaternions stopped: Euler again
}

TEST(MavlinkAdapter, OtherSystemsDoNotChangeTheState) {
    Vehicle v;
    MavlinkAdapter a(v);
    feed(a, heartbeat(), 1.0, 1);
    msg::Attitude e;
    e.roll = 1.0f;
    EXPECT_FALSE(feed(a, e, 1.1, 7));
    EXPECT_FALSE(v.state().snapshot().attitude.received());
    EXPECT_EQ(a.counters().fromOthers, 1u);
}
