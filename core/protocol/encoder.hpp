#pragma once
// Framing: a message into a complete MAVLink frame in a caller-provided buffer (at most
// kMaxFrameLength bytes). v2 frames are zero-truncated: trailing 0x00 payload bytes are not
// sent, at least one byte is. Signing is not supported (incompat_flags is 0).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/crc.hpp"
#include "protocol/frame.hpp"

namespace imu::mavlink {

struct FrameHeader {
    std::uint8_t seq = 0;
    std::uint8_t sysid = 1;
    std::uint8_t compid = 1;
};

// Frames an already encoded payload; returns the frame length, or 0 if `out` is too small or
// the payload longer than 255 bytes.
constexpr std::size_t encodeFrameV2(std::uint32_t msgid, std::uint8_t crcExtra,
                                    std::span<const std::uint8_t> payload, FrameHeader header,
                                    std::span<std::uint8_t> out) {
    std::size_t length = payload.size();
    if (length > kMaxPayloadLength) return 0;
    while (length > 1 && payload[length - 1] == 0) --length;
    const std::size_t total = kHeaderLengthV2 + length + kChecksumLength;
    if (out.size() < total) return 0;
    out[0] = kStartV2;
    out[1] = static_cast<std::uint8_t>(length);
    out[2] = 0;  // incompat_flags
    out[3] = 0;  // compat_flags
    out[4] = header.seq;
    out[5] = header.sysid;
    out[6] = header.compid;
    out[7] = static_cast<std::uint8_t>(msgid);
    out[8] = static_cast<std::uint8_t>(msgid >> 8);
    out[9] = static_cast<std::uint8_t>(msgid >> 16);
    for (std::size_t i = 0; i < length; ++i) out[kHeaderLengthV2 + i] = payload[i];
    std::uint16_t crc = crcAccumulate(out.subspan(1, kHeaderLengthV2 - 1 + length), kCrcInit);
    crc = crcAccumulate(crcExtra, crc);
    out[kHeaderLengthV2 + length] = static_cast<std::uint8_t>(crc);
    out[kHeaderLengthV2 + length + 1] = static_cast<std::uint8_t>(crc >> 8);
    return total;
}

template <typename M>
constexpr std::size_t encodeFrame(const M& msg, FrameHeader header, std::span<std::uint8_t> out) {
    std::array<std::uint8_t, M::maxLength> payload{};
    msg.encode(payload);
    return encodeFrameV2(M::id, M::crcExtra, payload, header, out);
}

// MAVLink v1 framing (0xFE, 8-bit id, base fields only, no truncation), for links shared with
// old equipment and for tests. Returns 0 if the id does not fit in 8 bits or `out` is too small.
template <typename M>
constexpr std::size_t encodeFrameV1(const M& msg, FrameHeader header, std::span<std::uint8_t> out) {
    if constexpr (M::id > 0xFF) {
        return 0;
    } else {
        std::array<std::uint8_t, M::maxLength> payload{};
        msg.encode(payload);
        const std::size_t length = M::minLength;
        const std::size_t total = kHeaderLengthV1 + length + kChecksumLength;
        if (out.size() < total) return 0;
        out[0] = kStartV1;
        out[1] = static_cast<std::uint8_t>(length);
        out[2] = header.seq;
        out[3] = header.sysid;
        out[4] = header.compid;
        out[5] = static_cast<std::uint8_t>(M::id);
        for (std::size_t i = 0; i < length; ++i) out[kHeaderLengthV1 + i] = payload[i];
        std::uint16_t crc = crcAccumulate(out.subspan(1, kHeaderLengthV1 - 1 + length), kCrcInit);
        crc = crcAccumulate(M::crcExtra, crc);
        out[kHeaderLengthV1 + length] = static_cast<std::uint8_t>(crc);
        out[kHeaderLengthV1 + length + 1] = static_cast<std::uint8_t>(crc >> 8);
        return total;
    }
}

// A sender's framing state: its system/component ids and the running sequence number.
class Encoder {
  public:
    constexpr Encoder(std::uint8_t sysid, std::uint8_t compid) : sysid_(sysid), compid_(compid) {}

    // Frames `msg` with the next sequence number; returns the frame length (0: `out` too small,
    // and the sequence number is not used up).
    template <typename M>
    constexpr std::size_t encode(const M& msg, std::span<std::uint8_t> out) {
        const std::size_t n = encodeFrame(msg, FrameHeader{seq_, sysid_, compid_}, out);
        if (n != 0) ++seq_;
        return n;
    }

    constexpr std::uint8_t nextSequence() const { return seq_; }
    constexpr std::uint8_t sysid() const { return sysid_; }
    constexpr std::uint8_t compid() const { return compid_; }

  private:
    std::uint8_t sysid_;
    std::uint8_t compid_;
    std::uint8_t seq_ = 0;
};

}  // namespace imu::mavlink
