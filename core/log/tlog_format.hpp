#pragma once
// The .tlog record format (the de-facto standard read by MAVProxy, QGroundControl, pymavlink):
//   [uint64 big-endian microseconds since the Unix epoch][one complete MAVLink frame]
// repeated, nothing else: no header, no direction, no record length. A reader finds record
// boundaries by parsing each frame's header, and after damaged bytes by scanning for a
// plausible timestamp followed by a frame whose checksum verifies.
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/crc.hpp"
#include "protocol/frame.hpp"
#include "protocol/registry.hpp"

namespace imu::log {

inline constexpr std::size_t kTimestampLength = 8;
// 2001-09-09 .. 2100-01-01: timestamps outside are taken for damaged bytes.
inline constexpr std::uint64_t kMinPlausibleUs = 1'000'000'000ull * 1'000'000ull;
inline constexpr std::uint64_t kMaxPlausibleUs = 4'102'444'800ull * 1'000'000ull;

inline void putTimestamp(std::uint64_t us, std::uint8_t* out) {
    for (int i = 7; i >= 0; --i) {
        out[i] = static_cast<std::uint8_t>(us);
        us >>= 8;
    }
}

inline std::uint64_t getTimestamp(const std::uint8_t* in) {
    std::uint64_t us = 0;
    for (int i = 0; i < 8; ++i) us = (us << 8) | in[i];
    return us;
}

inline bool plausibleTimestamp(std::uint64_t us) {
    return us >= kMinPlausibleUs && us < kMaxPlausibleUs;
}

enum class FrameCheck {
    Verified,      // known message, checksum correct
    Unverifiable,  // well-formed header, unknown message id: checksum cannot be checked
    Bad,           // not a frame (bad start, flags, length or checksum)
    Truncated,     // the bytes end before the frame does
};

// Length of the MAVLink frame starting at `bytes[0]` (0 when the header is not one), and
// whether its checksum verifies. No payload is decoded.
struct FrameProbe {
    FrameCheck check = FrameCheck::Bad;
    std::size_t length = 0;
    std::uint32_t msgid = 0;
};

inline FrameProbe probeFrame(std::span<const std::uint8_t> bytes) {
    using namespace imu::mavlink;
    FrameProbe p;
    if (bytes.size() < 2) {
        p.check = bytes.empty() || bytes[0] == kStartV2 || bytes[0] == kStartV1
                      ? FrameCheck::Truncated
                      : FrameCheck::Bad;
        return p;
    }
    const bool v2 = bytes[0] == kStartV2;
    if (!v2 && bytes[0] != kStartV1) return p;
    const std::size_t header = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
    const std::size_t payload = bytes[1];
    if (bytes.size() < header) {
        p.check = FrameCheck::Truncated;
        return p;
    }
    std::uint8_t incompat = 0;
    if (v2) {
        incompat = bytes[2];
        if ((incompat & ~kKnownIncompatFlags) != 0) return p;
        p.msgid = static_cast<std::uint32_t>(bytes[7] | (bytes[8] << 8) | (bytes[9] << 16));
    } else {
        p.msgid = bytes[5];
    }
    const std::size_t checksumAt = header + payload;
    const std::size_t total =
        checksumAt + kChecksumLength + ((incompat & kIncompatSigned) ? kSignatureLength : 0);
    if (bytes.size() < total) {
        p.check = FrameCheck::Truncated;
        return p;
    }
    p.length = total;
    const MessageInfo* info = findMessage(p.msgid);
    if (info == nullptr) {
        p.check = FrameCheck::Unverifiable;
        return p;
    }
    std::uint16_t crc = crcAccumulate(bytes.subspan(1, checksumAt - 1), kCrcInit);
    crc = crcAccumulate(info->crcExtra, crc);
    const auto received =
        static_cast<std::uint16_t>(bytes[checksumAt] | (bytes[checksumAt + 1] << 8));
    p.check = crc == received ? FrameCheck::Verified : FrameCheck::Bad;
    if (p.check == FrameCheck::Bad) p.length = 0;
    return p;
}

// Fills `frame` from the bytes of a frame probeFrame() accepted (no checks repeated).
inline void frameFromBytes(std::span<const std::uint8_t> bytes, FrameCheck check,
                           mavlink::Frame& frame) {
    using namespace imu::mavlink;
    const bool v2 = bytes[0] == kStartV2;
    frame.kind = check == FrameCheck::Verified ? FrameKind::Verified : FrameKind::UnknownMessage;
    frame.version = v2 ? 2 : 1;
    frame.payloadLength = bytes[1];
    if (v2) {
        frame.incompatFlags = bytes[2];
        frame.compatFlags = bytes[3];
        frame.seq = bytes[4];
        frame.sysid = bytes[5];
        frame.compid = bytes[6];
        frame.msgid = static_cast<std::uint32_t>(bytes[7] | (bytes[8] << 8) | (bytes[9] << 16));
    } else {
        frame.incompatFlags = 0;
        frame.compatFlags = 0;
        frame.seq = bytes[2];
        frame.sysid = bytes[3];
        frame.compid = bytes[4];
        frame.msgid = bytes[5];
    }
    const std::size_t checksumAt = frame.headerLength() + frame.payloadLength;
    frame.checksum = static_cast<std::uint16_t>(bytes[checksumAt] | (bytes[checksumAt + 1] << 8));
    const std::size_t n = bytes.size() < kMaxFrameLength ? bytes.size() : kMaxFrameLength;
    frame.rawLength = static_cast<std::uint16_t>(n);
    for (std::size_t i = 0; i < n; ++i) frame.raw[i] = bytes[i];
}

}  // namespace imu::log
