// Parser robustness: truncation, longer payloads, v1, signatures, unknown ids, garbage, bit
// flips, sequence statistics.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "protocol/mavlink.hpp"
#include "protocol_test_util.hpp"

using namespace imu::mavlink;
using namespace imu::mavlink::test;

namespace {

void expectBytesAccountedFor(const Parser& parser) {
    const ParserStats& s = parser.stats();
    EXPECT_EQ(s.bytesReceived, s.bytesInFrames + s.bytesDiscarded + parser.pendingBytes());
}

std::vector<std::uint8_t> framePayload(std::uint32_t msgid, std::uint8_t crcExtra,
                                       std::span<const std::uint8_t> payload, FrameHeader h = {}) {
    std::array<std::uint8_t, kMaxFrameLength> buffer{};
    const std::size_t n = encodeFrameV2(msgid, crcExtra, payload, h, buffer);
    return {buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n)};
}

// A random stream of frames of every message type, v1 for some, from two sources.
std::vector<std::vector<std::uint8_t>> randomFrames(std::mt19937& rng, int count) {
    std::vector<std::vector<std::uint8_t>> frames;
    std::uint8_t seq[2] = {0, 0};
    for (int i = 0; i < count; ++i) {
        const int source = static_cast<int>(rng() % 2);
        const FrameHeader h{seq[source]++, static_cast<std::uint8_t>(1 + source), 1};
        const bool v1 = rng() % 5 == 0;
        const int which = static_cast<int>(rng() % std::tuple_size_v<AllMessages>);
        int k = 0;
        std::apply(
            [&](auto... prototypes) {
                ((k++ == which ? [&](auto p) {
                     using M = decltype(p);
                     const M m = randomMessage<M>(rng);
                     if (v1) {
                         std::array<std::uint8_t, kMaxFrameLength> buf{};
                         const std::size_t n = encodeFrameV1(m, h, buf);
                         frames.emplace_back(buf.begin(), buf.begin() + static_cast<long>(n));
                     } else {
                         frames.push_back(frameOf(m, h));
                     }
                 }(prototypes)
                               : void()),
                 ...);
            },
            AllMessages{});
    }
    return frames;
}

}  // namespace

TEST(Parser, TruncatedPayloadIsZeroFilled) {
    // ATTITUDE with only time_boot_ms and one byte of roll on the wire.
    const std::uint8_t payload[] = {0x10, 0x00, 0x00, 0x00, 0x01};
    const auto bytes = framePayload(msg::Attitude::id, msg::Attitude::crcExtra, payload);
    Parser parser;
    const Collected got = feedAll(parser, bytes);
    ASSERT_EQ(got.verified.size(), 1u);
    Frame f;
    Parser p2;
    for (std::uint8_t b : bytes) {
        if (const Frame* fr = p2.feed(b)) f = *fr;
    }
    EXPECT_EQ(f.payloadLength, 5);
    const auto att = f.as<msg::Attitude>();
    ASSERT_TRUE(att);
    EXPECT_EQ(att->timeBootMs, 16u);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(att->roll), 1u);
    EXPECT_EQ(att->yawspeed, 0.0f);
}

TEST(Parser, UntruncatedAndLongerPayloadsAreAccepted) {
    const msg::Attitude att{.timeBootMs = 77, .roll = 1, .pitch = 2, .yaw = 3};
    std::vector<std::uint8_t> payload(40, 0xAB);  // 12 bytes of extensions we do not know
    att.encode(payload);
    const auto longer = framePayload(msg::Attitude::id, msg::Attitude::crcExtra, payload);
    EXPECT_EQ(longer[1], 40);

    // A sender that does not truncate: zero bytes at the end stay on the wire.
    std::array<std::uint8_t, kMaxFrameLength> buf{};
    const auto full = payloadOf(msg::Heartbeat{.type = 0, .mavlinkVersion = 0});
    std::size_t n = encodeFrameV2(0, msg::Heartbeat::crcExtra, full, {}, buf);
    buf[1] = 9;  // rebuild untruncated by hand
    for (std::size_t i = 0; i < 9; ++i) buf[10 + i] = full[i];
    std::uint16_t crc = crcAccumulate(std::span<const std::uint8_t>(buf).subspan(1, 18), kCrcInit);
    crc = crcAccumulate(msg::Heartbeat::crcExtra, crc);
    buf[19] = static_cast<std::uint8_t>(crc);
    buf[20] = static_cast<std::uint8_t>(crc >> 8);
    n = 21;

    Parser parser;
    std::vector<std::uint8_t> stream = longer;
    stream.insert(stream.end(), buf.begin(), buf.begin() + static_cast<long>(n));
    int attitudes = 0, heartbeats = 0;
    parser.feed(stream, [&](const Frame& f) {
        if (auto a = f.as<msg::Attitude>()) {
            ++attitudes;
            EXPECT_EQ(f.payloadLength, 40);
            EXPECT_EQ(a->timeBootMs, 77u);
            EXPECT_EQ(a->yaw, 3.0f);
        }
        if (f.as<msg::Heartbeat>()) {
            ++heartbeats;
            EXPECT_EQ(f.payloadLength, 9);
        }
    });
    EXPECT_EQ(attitudes, 1);
    EXPECT_EQ(heartbeats, 1);
    EXPECT_EQ(parser.stats().framesOk, 2u);
}

TEST(Parser, VersionOneFramesParse) {
    const msg::Heartbeat hb{
        .customMode = 7, .type = MAV_TYPE_GCS, .systemStatus = MAV_STATE_ACTIVE};
    std::array<std::uint8_t, kMaxFrameLength> buf{};
    const std::size_t n = encodeFrameV1(hb, {9, 255, 190}, buf);
    ASSERT_EQ(n, 6u + 9u + 2u);
    EXPECT_EQ(buf[0], kStartV1);
    Parser parser;
    const Frame* frame = nullptr;
    for (std::size_t i = 0; i < n; ++i) frame = parser.feed(buf[i]);
    ASSERT_NE(frame, nullptr);
    EXPECT_EQ(frame->version, 1);
    EXPECT_EQ(frame->seq, 9);
    EXPECT_EQ(frame->sysid, 255);
    EXPECT_EQ(frame->compid, 190);
    EXPECT_EQ(frame->rawLength, n);
    const auto back = frame->as<msg::Heartbeat>();
    ASSERT_TRUE(back);
    EXPECT_EQ(back->customMode, 7u);
    EXPECT_EQ(back->type, MAV_TYPE_GCS);
    EXPECT_EQ(parser.stats().framesV1, 1u);
    EXPECT_EQ(encodeFrameV1(msg::Statustext{}, {}, buf), 6u + 51u + 2u);  // id 253 fits
}

TEST(Parser, SignatureIsSkippedButKeptInRawBytes) {
    auto frame = frameOf(msg::Attitude{.timeBootMs = 3, .roll = 1});
    frame[2] = kIncompatSigned;
    const std::size_t crcAt = frame.size() - 2;
    std::uint16_t crc =
        crcAccumulate(std::span<const std::uint8_t>(frame).subspan(1, crcAt - 1), kCrcInit);
    crc = crcAccumulate(msg::Attitude::crcExtra, crc);
    frame[crcAt] = static_cast<std::uint8_t>(crc);
    frame[crcAt + 1] = static_cast<std::uint8_t>(crc >> 8);
    for (int i = 0; i < 13; ++i) frame.push_back(static_cast<std::uint8_t>(0xF0 + i));
    const auto next = frameOf(msg::Heartbeat{}, {1, 1, 1});

    std::vector<std::uint8_t> stream = frame;
    append(stream, next);
    Parser parser;
    const Collected got = feedAll(parser, stream);
    ASSERT_EQ(got.verified.size(), 2u);
    EXPECT_EQ(got.verified[0], frame);  // signature included
    EXPECT_EQ(got.verified[1], next);
    EXPECT_EQ(parser.stats().framesSigned, 1u);
    expectBytesAccountedFor(parser);
}

TEST(Parser, UnknownIncompatFlagsAreRejected) {
    auto frame = frameOf(msg::Heartbeat{});
    frame[2] = 0x04;
    Parser parser;
    const Collected got = feedAll(parser, frame);
    EXPECT_TRUE(got.verified.empty());
    EXPECT_EQ(parser.stats().badHeaders, 1u);
    EXPECT_EQ(parser.stats().bytesDiscarded, frame.size());
}

TEST(Parser, UnknownMessageIdsPassThroughUncheckedAndAreNotChecksumErrors) {
    const std::uint8_t payload[] = {1, 2, 3, 4, 5};
    const auto unknown = framePayload(9999, 0x55, payload, {4, 1, 1});
    const auto known = frameOf(msg::Heartbeat{}, {5, 1, 1});
    const auto first = frameOf(msg::Heartbeat{}, {3, 1, 1});
    std::vector<std::uint8_t> stream = first;
    append(stream, unknown);
    append(stream, known);

    Parser parser;
    std::vector<const char*> kinds;
    std::vector<std::uint8_t> unknownRaw;
    parser.feed(stream, [&](const Frame& f) {
        kinds.push_back(f.verified() ? "ok" : "unknown");
        if (!f.verified()) {
            unknownRaw.assign(f.bytes().begin(), f.bytes().end());
            EXPECT_EQ(f.msgid, 9999u);
            EXPECT_FALSE(f.as<msg::Heartbeat>());
        }
    });
    ASSERT_EQ(kinds.size(), 3u);
    EXPECT_STREQ(kinds[1], "unknown");
    EXPECT_EQ(unknownRaw, unknown);
    EXPECT_EQ(parser.stats().unknownMessages, 1u);
    EXPECT_EQ(parser.stats().badChecksums, 0u);
    EXPECT_EQ(parser.stats().framesOk, 2u);
    EXPECT_EQ(parser.stats().bytesDiscarded, 0u);
    EXPECT_EQ(parser.source(1, 1)->lost, 0u);  // the unknown frame carried seq 4
    expectBytesAccountedFor(parser);
}

TEST(Parser, FalseStartAnnouncingAnUnknownMessageDoesNotSwallowRealFrames) {
    // 0xFE, length 200, msgid 0x77 (unknown): a v1 "frame" that would cover the real ones.
    std::vector<std::uint8_t> stream = {0xFE, 200, 0, 1, 1, 0x77};
    const auto a = frameOf(msg::Attitude{.timeBootMs = 1}, {0, 1, 1});
    const auto b = frameOf(msg::Attitude{.timeBootMs = 2}, {1, 1, 1});
    append(stream, a);
    append(stream, b);
    stream.resize(stream.size() + 250, 0x00);
    Parser parser;
    const Collected got = feedAll(parser, stream);
    ASSERT_EQ(got.verified.size(), 2u);
    EXPECT_EQ(got.verified[0], a);
    EXPECT_EQ(got.verified[1], b);
    EXPECT_EQ(got.unknown.size(), 1u);
    expectBytesAccountedFor(parser);
}

TEST(Parser, GarbageWithoutStartBytesIsCountedExactly) {
    std::mt19937 rng(7);
    const auto frames = randomFrames(rng, 300);
    std::vector<std::uint8_t> stream;
    std::uint64_t garbage = 0;
    for (const auto& f : frames) {
        const int n = static_cast<int>(rng() % 20);
        for (int i = 0; i < n; ++i) {
            std::uint8_t g = static_cast<std::uint8_t>(rng());
            if (g == kStartV1 || g == kStartV2) g = 0x42;
            stream.push_back(g);
            ++garbage;
        }
        append(stream, f);
    }
    Parser parser;
    const Collected got = feedAll(parser, stream);
    EXPECT_EQ(got.verified, frames);
    EXPECT_EQ(parser.stats().framesOk, frames.size());
    EXPECT_EQ(parser.stats().bytesDiscarded, garbage);
    EXPECT_EQ(parser.stats().badChecksums, 0u);
    EXPECT_EQ(parser.stats().unknownMessages, 0u);
    EXPECT_EQ(parser.framesLost(), 0u);
    EXPECT_EQ(parser.pendingBytes(), 0u);
    expectBytesAccountedFor(parser);
}

TEST(Parser, RandomGarbageInterleavedWithFramesLosesNoFrame) {
    std::mt19937 rng(11);
    const auto frames = randomFrames(rng, 2000);
    std::vector<std::uint8_t> stream;
    std::size_t startBytesInGarbage = 0;
    for (const auto& f : frames) {
        const int n = static_cast<int>(rng() % 60);
        for (int i = 0; i < n; ++i) {
            // Plenty of start bytes, so that false starts of every kind happen.
            std::uint8_t g = static_cast<std::uint8_t>(rng());
            if (rng() % 8 == 0) g = (rng() % 2) ? kStartV1 : kStartV2;
            startBytesInGarbage += (g == kStartV1 || g == kStartV2);
            stream.push_back(g);
        }
        append(stream, f);
    }
    stream.resize(stream.size() + kMaxFrameLength, 0x00);  // flush a pending false start
    Parser parser;
    const Collected got = feedAll(parser, stream);
    EXPECT_EQ(got.verified, frames);
    EXPECT_EQ(parser.stats().framesOk, frames.size());
    EXPECT_EQ(parser.framesLost(), 0u);
    EXPECT_EQ(parser.sources().size(), 2u);
    expectBytesAccountedFor(parser);
    const ParserStats& s = parser.stats();
    std::printf(
        "garbage stream: %zu bytes, %zu frames, %zu start bytes in garbage -> %u ok, "
        "%u bad checksums, %u bad headers, %u unknown, %llu bytes discarded\n",
        stream.size(), frames.size(), startBytesInGarbage, s.framesOk, s.badChecksums, s.badHeaders,
        s.unknownMessages, static_cast<unsigned long long>(s.bytesDiscarded));
}

TEST(Parser, EveryBitFlipLosesOnlyTheDamagedFrame) {
    const std::vector<std::vector<std::uint8_t>> frames = {
        frameOf(msg::Attitude{.timeBootMs = 1000, .roll = 0.1f, .yaw = -3}, {0, 1, 1}),
        frameOf(msg::Statustext{.severity = 6, .text = makeText<50>("bit flip victim")}, {1, 1, 1}),
        frameOf(msg::AttitudeQuaternion{.timeBootMs = 1010, .q1 = 1}, {2, 1, 1}),
    };
    const auto& victim = frames[1];
    for (std::size_t byte = 0; byte < victim.size(); ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
            std::vector<std::uint8_t> stream = frames[0];
            std::vector<std::uint8_t> damaged = victim;
            damaged[byte] ^= static_cast<std::uint8_t>(1u << bit);
            append(stream, damaged);
            append(stream, frames[2]);
            stream.resize(stream.size() + kMaxFrameLength, 0x00);
            Parser parser;
            const Collected got = feedAll(parser, stream);
            ASSERT_EQ(got.verified.size(), 2u) << "byte " << byte << " bit " << bit;
            EXPECT_EQ(got.verified[0], frames[0]);
            EXPECT_EQ(got.verified[1], frames[2]);
            const ParserStats& s = parser.stats();
            const bool idOrStartByte = byte == 0 || (byte >= 7 && byte <= 9);
            if (!idOrStartByte && byte != 2) {
                EXPECT_GE(s.badChecksums, 1u) << "byte " << byte << " bit " << bit;
            }
            // A flipped id can make the frame an unknown one, which still counts as received.
            const std::uint32_t lost = parser.source(1, 1)->lost;
            EXPECT_TRUE(lost == 1 || (lost == 0 && s.unknownMessages >= 1))
                << "byte " << byte << " bit " << bit;
            expectBytesAccountedFor(parser);
        }
    }
}

TEST(Parser, SequenceGapsAreCountedPerSourceAcrossTheWrap) {
    Parser parser;
    auto send = [&](std::uint8_t seq, std::uint8_t sysid) {
        for (std::uint8_t b : frameOf(msg::Heartbeat{}, {seq, sysid, 1})) parser.feed(b);
    };
    for (int s = 250; s < 256; ++s) send(static_cast<std::uint8_t>(s), 1);
    send(0, 1);  // wrap without loss
    send(1, 1);
    send(4, 1);  // 2 and 3 lost
    send(254, 2);
    send(1, 2);  // 255 and 0 lost across the wrap
    send(2, 2);
    const SourceStats* a = parser.source(1, 1);
    const SourceStats* b = parser.source(2, 1);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->frames, 9u);
    EXPECT_EQ(a->lost, 2u);
    EXPECT_EQ(a->gaps, 1u);
    EXPECT_EQ(b->frames, 3u);
    EXPECT_EQ(b->lost, 2u);
    EXPECT_EQ(b->gaps, 1u);
    EXPECT_EQ(parser.framesLost(), 4u);
    EXPECT_EQ(parser.source(3, 1), nullptr);
}

TEST(Parser, RepeatedSequenceIsADuplicateNotLoss) {
    // protocol/sequence.hpp: the same number twice is one frame delivered twice, not 255 lost
    // (pymavlink would count 255; QGroundControl, like this, counts none).
    EXPECT_EQ(sequenceStep(7, 7).lost, 0u);
    EXPECT_TRUE(sequenceStep(7, 7).duplicate);
    EXPECT_EQ(sequenceStep(7, 8).lost, 0u);
    EXPECT_EQ(sequenceStep(255, 0).lost, 0u);
    EXPECT_EQ(sequenceStep(254, 1).lost, 2u);
    EXPECT_EQ(sequenceStep(8, 7).lost, 254u);  // a step back is a long gap, as before
    Parser parser;
    auto send = [&](std::uint8_t seq) {
        for (std::uint8_t b : frameOf(msg::Heartbeat{}, {seq, 1, 1})) parser.feed(b);
    };
    send(10);
    send(10);  // duplicate
    send(11);
    send(13);  // 12 lost
    const SourceStats* a = parser.source(1, 1);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->frames, 4u);
    EXPECT_EQ(a->duplicates, 1u);
    EXPECT_EQ(a->lost, 1u);
    EXPECT_EQ(a->gaps, 1u);
    EXPECT_EQ(parser.framesLost(), 1u);
}

TEST(Parser, SourceTableOverflowIsCountedNotFatal) {
    Parser parser;
    for (int sys = 1; sys <= 20; ++sys) {
        for (std::uint8_t b : frameOf(msg::Heartbeat{}, {0, static_cast<std::uint8_t>(sys), 1})) {
            parser.feed(b);
        }
    }
    EXPECT_EQ(parser.sources().size(), Parser::kMaxSources);
    EXPECT_EQ(parser.stats().untrackedFrames, 20 - Parser::kMaxSources);
    EXPECT_EQ(parser.stats().framesOk, 20u);
}

// A device killed mid-frame and reconnected: the old stream's partial header must not join the
// new stream's first bytes into a frame nobody sent, nor the old sequence count as loss.
TEST(Parser, RestartDropsTheOldStreamsPartialFrameAndSequence) {
    Parser parser;
    const auto old = frameOf(msg::Attitude{.timeBootMs = 1}, {0x6b, 1, 1});
    const std::vector<std::uint8_t> tail = {0xFD, 0x1C, 0x00, 0x00, 0x6C, 0x01};
    std::vector<std::uint8_t> before = old;
    append(before, tail);
    EXPECT_EQ(feedAll(parser, before).verified.size(), 1u);
    EXPECT_EQ(parser.pendingBytes(), tail.size());

    parser.restart();
    EXPECT_EQ(parser.pendingBytes(), 0u);
    std::vector<std::uint8_t> after;
    std::vector<std::vector<std::uint8_t>> sent;
    for (std::uint8_t seq = 0; seq < 5; ++seq) {
        sent.push_back(frameOf(msg::Attitude{.timeBootMs = 10u + seq}, {seq, 1, 1}));
        append(after, sent.back());
    }
    const Collected got = feedAll(parser, after);
    EXPECT_EQ(got.verified, sent);
    EXPECT_TRUE(got.unknown.empty());
    EXPECT_EQ(parser.stats().bytesDiscarded, tail.size());
    EXPECT_EQ(parser.framesLost(), 0u);
    expectBytesAccountedFor(parser);
}
