// imu-sitl end to end, as a ground station sees it: over TCP and over the pty.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>

#include "sitl_client.hpp"

using namespace imu;
using namespace imu::test;
using namespace std::chrono_literals;
namespace msg = imu::mavlink::msg;

namespace {

// Messages per simulated second, from time stamps, over `simSeconds` of stream.
struct RateCount {
    std::map<std::uint32_t, int> count;
    std::uint32_t firstMs = 0, lastMs = 0;
    bool started = false;
};

RateCount countRates(MavClient& c, double simSeconds) {
    RateCount r;
    c.readUntil(20s, [&](const mavlink::Frame& f) {
        std::uint32_t t = 0;
        if (auto a = f.as<msg::Attitude>()) t = a->timeBootMs;
        if (t != 0) {
            if (!r.started) {
                r.started = true;
                r.firstMs = t;
                return false;  // start counting after the first ATTITUDE
            }
            r.lastMs = t;
        }
        if (r.started) ++r.count[f.msgid];
        return r.started && r.lastMs > r.firstMs && r.lastMs - r.firstMs >= simSeconds * 1000;
    });
    return r;
}

std::string text(const msg::Statustext& s) {
    return std::string(mavlink::textOf(s.text));
}

}  // namespace

TEST(SitlEndToEnd, TcpRatesInSimulatedTime) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "0", "--motion", "tumble"});
    ASSERT_TRUE(sitl.started());
    auto c = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(c.ok());
    RateCount r = countRates(c, 5.0);
    const double seconds = (r.lastMs - r.firstMs) / 1000.0;
    ASSERT_GE(seconds, 5.0);
    const double att = r.count[msg::Attitude::id] / seconds;
    const double hb = r.count[msg::Heartbeat::id] / seconds;
    std::printf(
        "over %.2f s simulated: ATTITUDE %.1f Hz, ATTITUDE_QUATERNION %.1f Hz, RAW_IMU %.1f "
        "Hz, SCALED_IMU %.1f Hz, HEARTBEAT %.2f Hz, SYS_STATUS %.2f Hz, GPS_RAW_INT %.2f "
        "Hz\n",
        seconds, att, r.count[msg::AttitudeQuaternion::id] / seconds,
        r.count[msg::RawImu::id] / seconds, r.count[msg::ScaledImu::id] / seconds, hb,
        r.count[msg::SysStatus::id] / seconds, r.count[msg::GpsRawInt::id] / seconds);
    EXPECT_NEAR(att, 100.0, 2.0);
    EXPECT_NEAR(hb, 1.0, 0.25);
    EXPECT_NEAR(r.count[msg::RawImu::id] / seconds, 100.0, 2.0);
    EXPECT_NEAR(r.count[msg::ScaledImu::id] / seconds, 100.0, 2.0);
    EXPECT_GE(r.count[msg::GpsRawInt::id], 4);
    EXPECT_EQ(c.stats().badChecksums, 0u);
    EXPECT_EQ(sitl.stop(), 0);
}

TEST(SitlEndToEnd, RealTimeRatesAtSpeedOne) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "1"});
    ASSERT_TRUE(sitl.started());
    auto c = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(c.ok());
    int att = 0, hb = 0;
    const auto start = std::chrono::steady_clock::now();
    c.readUntil(3s, [&](const mavlink::Frame& f) {
        att += f.is<msg::Attitude>();
        hb += f.is<msg::Heartbeat>();
        return false;
    });
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("over %.2f s wall clock: ATTITUDE %.1f Hz, HEARTBEAT %.2f Hz\n", wall, att / wall,
                hb / wall);
    EXPECT_GE(att / wall, 70.0);  // generous: CI machines are loaded
    EXPECT_LE(att / wall, 130.0);
    EXPECT_GE(hb, 2);
    EXPECT_LE(hb, 5);
}

TEST(SitlEndToEnd, ParamSetEchoedPersistedAndReadBackAfterRestart) {
    const std::string storage = tempPath("params.bin");
    {
        SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "2", "--storage", storage});
        ASSERT_TRUE(sitl.started());
        auto c = MavClient::tcp(sitl.tcpPort());
        ASSERT_TRUE(c.send(paramSet("MAG_SX", 1.25f)));
        msg::ParamValue v;
        ASSERT_TRUE(c.waitFor<msg::ParamValue>(
            3s, [](const msg::ParamValue& p) { return mavlink::textOf(p.paramId) == "MAG_SX"; },
            &v));
        EXPECT_FLOAT_EQ(v.paramValue, 1.25f);
        EXPECT_EQ(v.paramIndex, 0);
        ASSERT_TRUE(c.send(command(mavlink::MAV_CMD_PREFLIGHT_STORAGE, 1)));
        msg::CommandAck ack;
        ASSERT_TRUE(c.waitFor<msg::CommandAck>(
            3s,
            [](const msg::CommandAck& a) {
                return a.command == mavlink::MAV_CMD_PREFLIGHT_STORAGE;
            },
            &ack));
        EXPECT_EQ(ack.result, mavlink::MAV_RESULT_ACCEPTED);
        std::printf(
            "round trip: PARAM_SET MAG_SX 1.25 -> PARAM_VALUE %s %.4f (index %u of %u); "
            "PREFLIGHT_STORAGE write -> ACK %u\n",
            std::string(mavlink::textOf(v.paramId)).c_str(), v.paramValue, v.paramIndex,
            v.paramCount, ack.result);
        EXPECT_EQ(sitl.stop(), 0);
    }
    {
        SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "2", "--storage", storage});
        ASSERT_TRUE(sitl.started());
        auto c = MavClient::tcp(sitl.tcpPort());
        ASSERT_TRUE(c.send(paramRead("MAG_SX")));
        msg::ParamValue v;
        ASSERT_TRUE(c.waitFor<msg::ParamValue>(
            3s, [](const msg::ParamValue& p) { return mavlink::textOf(p.paramId) == "MAG_SX"; },
            &v));
        EXPECT_FLOAT_EQ(v.paramValue, 1.25f);
        ASSERT_TRUE(c.send(paramRead("", 1)));  // by index: MAG_SY, untouched
        ASSERT_TRUE(c.waitFor<msg::ParamValue>(
            3s, [](const msg::ParamValue& p) { return p.paramIndex == 1; }, &v));
        EXPECT_EQ(mavlink::textOf(v.paramId), "MAG_SY");
        EXPECT_FLOAT_EQ(v.paramValue, 1.0f);
        std::printf("after restart: PARAM_REQUEST_READ MAG_SX -> 1.25 (read back from %s)\n",
                    storage.c_str());
    }
    ::unlink(storage.c_str());
}

TEST(SitlEndToEnd, OutOfRangeValueRejectedWithUnchangedValueAndStatustext) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "2"});
    ASSERT_TRUE(sitl.started());
    auto c = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(c.send(paramSet("MAG_SX", 5.0f)));
    bool gotValue = false, gotText = false;
    float value = 0;
    std::string why;
    c.readUntil(3s, [&](const mavlink::Frame& f) {
        if (auto p = f.as<msg::ParamValue>(); p && mavlink::textOf(p->paramId) == "MAG_SX") {
            gotValue = true;
            value = p->paramValue;
        }
        if (auto s = f.as<msg::Statustext>(); s && text(*s).find("rejected") != std::string::npos) {
            gotText = true;
            why = text(*s);
        }
        return gotValue && gotText;
    });
    EXPECT_TRUE(gotValue);
    EXPECT_FLOAT_EQ(value, 1.0f);
    EXPECT_TRUE(gotText);
    std::printf("rejected: '%s'\n", why.c_str());
}

TEST(SitlEndToEnd, TcpClientReconnectsMidStream) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "1"});
    ASSERT_TRUE(sitl.started());
    std::uint32_t lastMs = 0;
    for (int round = 0; round < 3; ++round) {
        auto c = MavClient::tcp(sitl.tcpPort());
        ASSERT_TRUE(c.ok());
        int frames = 0;
        std::uint32_t firstMs = 0;
        c.readUntil(2s, [&](const mavlink::Frame& f) {
            if (auto a = f.as<msg::Attitude>()) {
                if (firstMs == 0) firstMs = a->timeBootMs;
                ++frames;
            }
            return frames >= 30;
        });
        EXPECT_GE(frames, 30) << "round " << round;
        EXPECT_GT(firstMs, lastMs) << "the stream continues after a reconnect";
        lastMs = firstMs;
        c.close();  // in the middle of a frame, most likely
    }
    EXPECT_EQ(sitl.stop(), 0);
}

TEST(SitlEndToEnd, NewClientReplacesOldOne) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "1"});
    ASSERT_TRUE(sitl.started());
    auto first = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(first.waitFor<msg::Heartbeat>(3s, [](const msg::Heartbeat&) { return true; }));
    auto second = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(second.waitFor<msg::Attitude>(3s, [](const msg::Attitude&) { return true; }));
}

TEST(SitlEndToEnd, MissingMagnetometerReportedWhileTheRestStreams) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "5", "--fail-mag"});
    ASSERT_TRUE(sitl.started());
    auto c = MavClient::tcp(sitl.tcpPort());
    bool sawStatus = false, sawText = false;
    std::uint32_t health = 0;
    int attitude = 0;
    std::string why;
    c.readUntil(5s, [&](const mavlink::Frame& f) {
        if (auto s = f.as<msg::SysStatus>()) {
            sawStatus = true;
            health = s->onboardControlSensorsHealth;
            EXPECT_TRUE(s->onboardControlSensorsPresent & mavlink::MAV_SYS_STATUS_SENSOR_3D_MAG);
        }
        if (auto t = f.as<msg::Statustext>(); t && text(*t).find("HMC5883L") != std::string::npos) {
            sawText = true;
            why = text(*t);
            EXPECT_LE(t->severity, mavlink::MAV_SEVERITY_WARNING);
        }
        attitude += f.is<msg::Attitude>();
        return sawStatus && sawText && attitude > 100;
    });
    ASSERT_TRUE(sawStatus);
    EXPECT_FALSE(health & mavlink::MAV_SYS_STATUS_SENSOR_3D_MAG);
    EXPECT_TRUE(health & mavlink::MAV_SYS_STATUS_SENSOR_3D_GYRO);
    EXPECT_TRUE(health & mavlink::MAV_SYS_STATUS_SENSOR_3D_ACCEL);
    EXPECT_TRUE(sawText);
    EXPECT_GT(attitude, 100);
    std::printf("missing magnetometer: health 0x%x, '%s'\n", health, why.c_str());
}

TEST(SitlEndToEnd, SetMessageIntervalChangesTheRate) {
    SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "0"});
    ASSERT_TRUE(sitl.started());
    auto c = MavClient::tcp(sitl.tcpPort());
    ASSERT_TRUE(c.send(command(mavlink::MAV_CMD_SET_MESSAGE_INTERVAL, 30, 100000)));  // 10 Hz
    ASSERT_TRUE(c.send(command(mavlink::MAV_CMD_SET_MESSAGE_INTERVAL, 27, -1)));      // RAW_IMU off
    int acks = 0;
    ASSERT_TRUE(c.waitFor<msg::CommandAck>(5s, [&](const msg::CommandAck& a) {
        EXPECT_EQ(a.result, mavlink::MAV_RESULT_ACCEPTED);
        return ++acks == 2;
    }));
    // Let the old rate drain, then count.
    c.waitFor<msg::Heartbeat>(5s, [](const msg::Heartbeat&) { return true; });
    std::uint32_t first = 0, last = 0;
    int att = 0, raw = 0, quat = 0;
    c.readUntil(20s, [&](const mavlink::Frame& f) {
        if (auto q = f.as<msg::AttitudeQuaternion>()) {
            if (first == 0) first = q->timeBootMs;
            last = q->timeBootMs;
            ++quat;
        }
        att += f.is<msg::Attitude>();
        raw += f.is<msg::RawImu>();
        return first != 0 && last - first >= 3000;
    });
    const double seconds = (last - first) / 1000.0;
    std::printf(
        "after SET_MESSAGE_INTERVAL: ATTITUDE %.1f Hz, RAW_IMU %.1f Hz, "
        "ATTITUDE_QUATERNION %.1f Hz\n",
        att / seconds, raw / seconds, quat / seconds);
    EXPECT_NEAR(att / seconds, 10.0, 1.0);
    EXPECT_EQ(raw, 0);
    EXPECT_NEAR(quat / seconds, 100.0, 3.0);

    ASSERT_TRUE(c.send(paramRead("SR_ATT")));
    msg::ParamValue v;
    ASSERT_TRUE(c.waitFor<msg::ParamValue>(
        5s, [](const msg::ParamValue& p) { return mavlink::textOf(p.paramId) == "SR_ATT"; }, &v));
    EXPECT_FLOAT_EQ(v.paramValue, 10.0f);
}

TEST(SitlEndToEnd, PtyStreamsAndListsParameters) {
    const std::string link = tempPath("com2");
    SitlProcess sitl({"--tcp", "0", "--pty-link", link, "--speed", "1"});
    ASSERT_TRUE(sitl.started());
    char target[256] = {};
    ASSERT_GT(::readlink(link.c_str(), target, sizeof target - 1), 0);
    EXPECT_EQ(std::string(target), sitl.ptyPath());
    auto c = MavClient::pty(link);
    ASSERT_TRUE(c.ok());
    int hb = 0, att = 0;
    c.readUntil(3s, [&](const mavlink::Frame& f) {
        hb += f.is<msg::Heartbeat>();
        att += f.is<msg::Attitude>();
        return hb >= 2 && att >= 100;
    });
    EXPECT_GE(hb, 2);
    EXPECT_GE(att, 100);
    ASSERT_TRUE(c.send(msg::ParamRequestList{1, 1}));
    std::map<int, std::string> names;
    int count = -1;
    c.readUntil(5s, [&](const mavlink::Frame& f) {
        if (auto p = f.as<msg::ParamValue>()) {
            names[p->paramIndex] = std::string(mavlink::textOf(p->paramId));
            count = p->paramCount;
        }
        return count > 0 && static_cast<int>(names.size()) == count;
    });
    EXPECT_GT(count, 15);
    EXPECT_EQ(static_cast<int>(names.size()), count);
    EXPECT_EQ(names[0], "MAG_SX");
    EXPECT_EQ(sitl.stop(), 0);
    EXPECT_NE(::access(link.c_str(), F_OK), 0) << "the symlink is removed at exit";
}
