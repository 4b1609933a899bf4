// The golden frames of the reference (sysid 1, compid 1), byte for byte, both directions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/mavlink.hpp"
#include "protocol_test_util.hpp"

using namespace imu::mavlink;
using namespace imu::mavlink::test;

namespace {

std::vector<std::uint8_t> fromHex(const std::string& hex) {
    std::vector<std::uint8_t> bytes;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
        bytes.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    }
    return bytes;
}

template <typename M>
M parseSingle(const std::string& hex, std::uint8_t expectedSeq) {
    Parser parser;
    const std::vector<std::uint8_t> bytes = fromHex(hex);
    const Frame* frame = nullptr;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        frame = parser.feed(bytes[i]);
        if (i + 1 < bytes.size()) {
            EXPECT_EQ(frame, nullptr) << "frame ended early at " << i;
        }
    }
    EXPECT_NE(frame, nullptr);
    if (frame == nullptr) return M{};
    EXPECT_EQ(toHex(frame->bytes()), hex);
    EXPECT_EQ(frame->seq, expectedSeq);
    EXPECT_EQ(frame->sysid, 1);
    EXPECT_EQ(frame->compid, 1);
    EXPECT_EQ(parser.stats().framesOk, 1u);
    EXPECT_EQ(parser.stats().bytesDiscarded, 0u);
    const auto msg = frame->as<M>();
    EXPECT_TRUE(msg.has_value());
    return msg.value_or(M{});
}

const std::string kHeartbeat = "fd09000000010100000000000000120800040316d2";
const std::string kAttitude = "fd1000000101011e0000e8030000cdcccc3dcdcc4cbe0000c03fa83d";
const std::string kAttitudeQuaternion = "fd0800000201011f0000e80300000000803ffad7";
const std::string kParamRequestList = "fd0200000301011500000101ba2c";
const std::string kCommandLong =
    "fd2000000501014c0000000000000000803f0000803f000000000000000000000000000000"
    "00b8a50101b603";
const std::string kStatustext = "fd070000060101fd000006454b46206f6b846c";

}  // namespace

TEST(GoldenFrames, HeartbeatEncodes) {
    msg::Heartbeat m{.customMode = 0,
                     .type = MAV_TYPE_ONBOARD_CONTROLLER,
                     .autopilot = MAV_AUTOPILOT_INVALID,
                     .baseMode = 0,
                     .systemStatus = MAV_STATE_ACTIVE};
    EXPECT_EQ(toHex(frameOf(m, {0, 1, 1})), kHeartbeat);
}

TEST(GoldenFrames, HeartbeatParses) {
    const auto m = parseSingle<msg::Heartbeat>(kHeartbeat, 0);
    EXPECT_EQ(m.type, 18);
    EXPECT_EQ(m.autopilot, 8);
    EXPECT_EQ(m.baseMode, 0);
    EXPECT_EQ(m.systemStatus, MAV_STATE_ACTIVE);
    EXPECT_EQ(m.mavlinkVersion, 3);
}

TEST(GoldenFrames, AttitudeEncodesTruncated) {
    msg::Attitude m{.timeBootMs = 1000, .roll = 0.1f, .pitch = -0.2f, .yaw = 1.5f};
    EXPECT_EQ(toHex(frameOf(m, {1, 1, 1})), kAttitude);
}

TEST(GoldenFrames, AttitudeParsesWithZeroFill) {
    const auto m = parseSingle<msg::Attitude>(kAttitude, 1);
    EXPECT_EQ(m.timeBootMs, 1000u);
    EXPECT_EQ(m.roll, 0.1f);
    EXPECT_EQ(m.pitch, -0.2f);
    EXPECT_EQ(m.yaw, 1.5f);
    EXPECT_EQ(m.rollspeed, 0.0f);
    EXPECT_EQ(m.yawspeed, 0.0f);
}

TEST(GoldenFrames, AttitudeQuaternionEncodes) {
    msg::AttitudeQuaternion m{.timeBootMs = 1000, .q1 = 1};
    EXPECT_EQ(toHex(frameOf(m, {2, 1, 1})), kAttitudeQuaternion);
}

TEST(GoldenFrames, AttitudeQuaternionParses) {
    const auto m = parseSingle<msg::AttitudeQuaternion>(kAttitudeQuaternion, 2);
    EXPECT_EQ(m.timeBootMs, 1000u);
    EXPECT_EQ(m.q1, 1.0f);
    EXPECT_EQ(m.q2, 0.0f);
    EXPECT_EQ(m.q4, 0.0f);
    EXPECT_EQ(m.reprOffsetQ[3], 0.0f);
}

TEST(GoldenFrames, ParamRequestListRoundTrip) {
    EXPECT_EQ(
        toHex(frameOf(msg::ParamRequestList{.targetSystem = 1, .targetComponent = 1}, {3, 1, 1})),
        kParamRequestList);
    const auto m = parseSingle<msg::ParamRequestList>(kParamRequestList, 3);
    EXPECT_EQ(m.targetSystem, 1);
    EXPECT_EQ(m.targetComponent, 1);
}

TEST(GoldenFrames, CommandLongRoundTrip) {
    msg::CommandLong m{.param2 = 1,
                       .param3 = 1,
                       .command = MAV_CMD_DO_START_MAG_CAL,
                       .targetSystem = 1,
                       .targetComponent = 1};
    EXPECT_EQ(toHex(frameOf(m, {5, 1, 1})), kCommandLong);
    const auto back = parseSingle<msg::CommandLong>(kCommandLong, 5);
    EXPECT_EQ(back.command, 42424);
    EXPECT_EQ(back.param1, 0.0f);
    EXPECT_EQ(back.param2, 1.0f);
    EXPECT_EQ(back.param3, 1.0f);
    EXPECT_EQ(back.targetSystem, 1);
    EXPECT_EQ(back.confirmation, 0);
}

TEST(GoldenFrames, StatustextRoundTrip) {
    msg::Statustext m{.severity = MAV_SEVERITY_INFO, .text = makeText<50>("EKF ok")};
    EXPECT_EQ(toHex(frameOf(m, {6, 1, 1})), kStatustext);
    const auto back = parseSingle<msg::Statustext>(kStatustext, 6);
    EXPECT_EQ(back.severity, MAV_SEVERITY_INFO);
    EXPECT_EQ(textOf(back.text), "EKF ok");
}

TEST(GoldenFrames, AllSixInOneStreamWithSequenceStatistics) {
    Parser parser;
    std::vector<std::uint8_t> stream;
    for (const std::string* hex : {&kHeartbeat, &kAttitude, &kAttitudeQuaternion,
                                   &kParamRequestList, &kCommandLong, &kStatustext}) {
        append(stream, fromHex(*hex));
    }
    const Collected got = feedAll(parser, stream);
    EXPECT_EQ(got.verified.size(), 6u);
    EXPECT_EQ(parser.stats().framesOk, 6u);
    const SourceStats* src = parser.source(1, 1);
    ASSERT_NE(src, nullptr);
    EXPECT_EQ(src->frames, 6u);
    EXPECT_EQ(src->lost, 1u);  // seq 4 is missing from the reference's list
    EXPECT_EQ(src->gaps, 1u);
    EXPECT_EQ(parser.framesLost(), 1u);
}
