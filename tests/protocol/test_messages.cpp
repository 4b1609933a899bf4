// Message definitions: wire offsets, random round trips of every message, text fields,
// the generic field visitor.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>
#include <vector>

#include "protocol/mavlink.hpp"
#include "protocol_test_util.hpp"

using namespace imu::mavlink;
using namespace imu::mavlink::test;

namespace {

template <typename M>
std::uint8_t payloadByte(const M& msg, std::size_t offset) {
    return payloadOf(msg)[offset];
}

template <typename M>
void expectRoundTrips(std::mt19937& rng, int count) {
    for (int i = 0; i < count; ++i) {
        const M original = randomMessage<M>(rng);
        const auto payload = payloadOf(original);
        // Direct decode of the full payload.
        EXPECT_EQ(payloadOf(M::decode(payload)), payload) << M::name;
        // Through a frame (zero truncation) and the parser (zero fill).
        const auto frame = frameOf(original, {static_cast<std::uint8_t>(i), 7, 9});
        Parser parser;
        const Collected got = feedAll(parser, frame);
        ASSERT_EQ(got.verified.size(), 1u) << M::name;
        Frame f;
        Parser again;
        for (std::uint8_t b : frame) {
            if (const Frame* p = again.feed(b)) f = *p;
        }
        const auto decoded = f.as<M>();
        ASSERT_TRUE(decoded.has_value()) << M::name;
        EXPECT_EQ(payloadOf(*decoded), payload) << M::name;
        EXPECT_EQ(f.sysid, 7);
        EXPECT_EQ(f.compid, 9);
    }
}

}  // namespace

TEST(Messages, FieldsSitAtTheReferenceOffsets) {
    EXPECT_EQ(payloadByte(msg::SysStatus{.batteryRemaining = 0x55}, 30), 0x55);
    EXPECT_EQ(payloadByte(msg::SysStatus{.onboardControlSensorsHealthExtended = 0x66}, 39), 0x66);
    EXPECT_EQ(payloadByte(msg::ParamRequestRead{.paramId = makeText<16>("A")}, 4), 'A');
    EXPECT_EQ(payloadByte(msg::ParamValue{.paramType = 9}, 24), 9);
    EXPECT_EQ(payloadByte(msg::ParamSet{.paramType = 6}, 22), 6);
    EXPECT_EQ(payloadByte(msg::GpsRawInt{.fixType = 3}, 28), 3);
    EXPECT_EQ(payloadByte(msg::GpsRawInt{.yaw = 0x1234}, 50), 0x34);
    EXPECT_EQ(payloadByte(msg::ScaledImu{.temperature = 0x0102}, 23), 0x01);
    EXPECT_EQ(payloadByte(msg::RawImu{.sensorId = 2}, 26), 2);
    EXPECT_EQ(payloadByte(msg::RawImu{.temperature = 0x0304}, 27), 0x04);
    EXPECT_EQ(payloadByte(msg::AttitudeQuaternion{.reprOffsetQ = {0, 0, 0, -2.0f}}, 47), 0xC0);
    EXPECT_EQ(payloadByte(msg::CommandLong{.confirmation = 1}, 32), 1);
    EXPECT_EQ(payloadByte(msg::CommandAck{.targetComponent = 200}, 9), 200);
    EXPECT_EQ(
        payloadByte(msg::MagCalProgress{.completionMask = {0, 0, 0, 0, 0, 0, 0, 0, 0, 7}}, 26), 7);
    EXPECT_EQ(payloadByte(msg::MagCalReport{.autosaved = 1}, 43), 1);
    EXPECT_EQ(payloadByte(msg::MagCalReport{.scaleFactor = -2.0f}, 53), 0xC0);
    EXPECT_EQ(payloadByte(msg::Statustext{.textId = 0x1234}, 51), 0x34);
    EXPECT_EQ(payloadByte(msg::Statustext{.chunkSeq = 5}, 53), 5);
    EXPECT_EQ(payloadByte(msg::Timesync{.targetComponent = 4}, 17), 4);
    EXPECT_EQ(payloadByte(msg::HighresImu{.sensorId = 3}, 62), 3);
}

TEST(Messages, EveryMessageRoundTripsWithRandomFieldValues) {
    std::mt19937 rng(42);
    std::apply([&](auto... prototypes) { (expectRoundTrips<decltype(prototypes)>(rng, 200), ...); },
               AllMessages{});
}

TEST(Messages, AllZeroMessageKeepsOnePayloadByte) {
    const auto frame = frameOf(msg::SysStatus{});
    EXPECT_EQ(frame.size(), kHeaderLengthV2 + 1 + kChecksumLength);
    EXPECT_EQ(frame[1], 1);
}

TEST(Messages, DecodeOfAnyShortSpanIsSafeAndZeroFilled) {
    const std::uint8_t bytes[] = {0xE8, 0x03};
    const auto att = msg::Attitude::decode(bytes);
    EXPECT_EQ(att.timeBootMs, 1000u);
    EXPECT_EQ(att.roll, 0.0f);
    const auto empty = msg::GpsRawInt::decode({});
    EXPECT_EQ(empty.timeUsec, 0u);
    std::array<std::uint8_t, 3> small{};
    EXPECT_EQ(msg::Attitude{}.encode(small), 0u);  // too small: nothing written
}

TEST(Messages, ParamIdOfSixteenCharsHasNoTerminator) {
    const std::string id = "ABCDEFGHIJKLMNOP";
    const msg::ParamValue value{
        .paramValue = 1.5f, .paramCount = 3, .paramIndex = 2, .paramId = makeText<16>(id)};
    const auto payload = payloadOf(value);
    EXPECT_EQ(payload[8 + 15], 'P');
    Frame frame;
    Parser parser;
    for (std::uint8_t b : frameOf(value)) {
        if (const Frame* f = parser.feed(b)) frame = *f;
    }
    const auto back = frame.as<msg::ParamValue>();
    ASSERT_TRUE(back);
    EXPECT_EQ(textOf(back->paramId), id);
    EXPECT_EQ(back->paramValue, 1.5f);

    const msg::ParamSet set{.paramValue = 2, .paramId = makeText<16>(id + "XYZ")};  // cut at 16
    EXPECT_EQ(textOf(msg::ParamSet::decode(payloadOf(set)).paramId), id);
    EXPECT_EQ(textOf(makeText<16>("MAG_SX")), "MAG_SX");
}

TEST(Messages, StatustextOfFiftyCharsIsFullAndUnterminated) {
    const std::string text(50, 'x');
    const msg::Statustext m{.severity = MAV_SEVERITY_WARNING, .text = makeText<50>(text)};
    const auto frame = frameOf(m);
    EXPECT_EQ(frame[1], 51);  // severity + 50 chars, zero extensions truncated
    Parser parser;
    const Collected got = feedAll(parser, frame);
    ASSERT_EQ(got.verified.size(), 1u);
    const auto back = msg::Statustext::decode(std::span(got.verified[0]).subspan(10, 51));
    EXPECT_EQ(textOf(back.text), text);
    EXPECT_EQ(textOf(back.text).size(), 50u);
}

TEST(Messages, VisitFieldsGivesNamesUnitsAndValues) {
    msg::GpsRawInt gps{.timeUsec = 123, .lat = 523456789, .fixType = GPS_FIX_TYPE_3D_FIX};
    std::map<std::string, std::pair<double, std::string>> seen;
    int extensions = 0;
    visitFields(gps, [&](const FieldValue& v) {
        seen[std::string(v.name)] = {v.number, std::string(v.unit)};
        extensions += v.extension;
    });
    EXPECT_EQ(seen.size(), 16u);
    EXPECT_EQ(extensions, 6);
    EXPECT_EQ(seen["lat"].first, 523456789.0);
    EXPECT_EQ(seen["lat"].second, "degE7");
    EXPECT_EQ(seen["fix_type"].first, 3.0);
    EXPECT_EQ(seen["time_usec"].second, "us");

    std::vector<int> indices;
    visitFields(msg::MagCalProgress{}, [&](const FieldValue& v) {
        if (v.name == "completion_mask") indices.push_back(v.index);
    });
    EXPECT_EQ(indices.size(), 10u);
    EXPECT_EQ(indices.back(), 9);

    std::string text;
    visitFields(msg::Statustext{.text = makeText<50>("hello")}, [&](const FieldValue& v) {
        if (v.isText) text = v.text;
    });
    EXPECT_EQ(text, "hello");
}

TEST(Messages, VisitFrameFieldsNeedsNoMessageType) {
    const auto bytes = frameOf(msg::Attitude{.timeBootMs = 5, .roll = 0.25f});
    Parser parser;
    Frame frame;
    for (std::uint8_t b : bytes) {
        if (const Frame* f = parser.feed(b)) frame = *f;
    }
    std::vector<std::string> lines;
    EXPECT_TRUE(visitFrameFields(frame, [&](const FieldValue& v) {
        lines.push_back(std::string(v.name) + "=" + std::to_string(v.number) + " " +
                        std::string(v.unit));
    }));
    ASSERT_EQ(lines.size(), 7u);
    EXPECT_EQ(lines[0], "time_boot_ms=5.000000 ms");
    EXPECT_EQ(lines[1], "roll=0.250000 rad");
    std::string name;
    EXPECT_TRUE(visitMessage(frame, [&](const auto& m) { name = m.name; }));
    EXPECT_EQ(name, "ATTITUDE");
}

TEST(Messages, EncoderCountsSequenceAndWraps) {
    Encoder encoder(42, MAV_COMP_ID_IMU);
    std::array<std::uint8_t, kMaxFrameLength> buffer{};
    Parser parser;
    for (int i = 0; i < 300; ++i) {
        const std::size_t n = encoder.encode(msg::Heartbeat{}, buffer);
        ASSERT_GT(n, 0u);
        for (std::size_t k = 0; k < n; ++k) parser.feed(buffer[k]);
    }
    EXPECT_EQ(encoder.nextSequence(), 300 % 256);
    const SourceStats* src = parser.source(42, MAV_COMP_ID_IMU);
    ASSERT_NE(src, nullptr);
    EXPECT_EQ(src->frames, 300u);
    EXPECT_EQ(src->lost, 0u);
    std::array<std::uint8_t, 11> tooSmall{};
    EXPECT_EQ(encoder.encode(msg::Heartbeat{}, tooSmall), 0u);
    EXPECT_EQ(encoder.nextSequence(), 300 % 256);
}
