#pragma once
// Wire constants and a received frame: header fields plus the complete raw bytes (checksum and
// signature included), so a log recorder can write the frame exactly as it arrived.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace imu::mavlink {

inline constexpr std::uint8_t kStartV2 = 0xFD;
inline constexpr std::uint8_t kStartV1 = 0xFE;
inline constexpr std::size_t kHeaderLengthV2 = 10;  // start byte included
inline constexpr std::size_t kHeaderLengthV1 = 6;
inline constexpr std::size_t kChecksumLength = 2;
inline constexpr std::size_t kSignatureLength = 13;
inline constexpr std::size_t kMaxPayloadLength = 255;
inline constexpr std::size_t kMaxFrameLength =
    kHeaderLengthV2 + kMaxPayloadLength + kChecksumLength + kSignatureLength;  // 280
inline constexpr std::uint8_t kIncompatSigned = 0x01;
inline constexpr std::uint8_t kKnownIncompatFlags = kIncompatSigned;

enum class FrameKind : std::uint8_t {
    Verified,        // known message id, checksum correct
    UnknownMessage,  // id not in the parser's table: CRC_EXTRA unknown, checksum not checked
};

struct Frame {
    FrameKind kind = FrameKind::Verified;
    std::uint8_t version = 2;  // 2 (0xFD) or 1 (0xFE)
    std::uint8_t incompatFlags = 0;
    std::uint8_t compatFlags = 0;
    std::uint8_t seq = 0;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint32_t msgid = 0;
    std::uint8_t payloadLength = 0;  // as received (after zero truncation)
    std::uint16_t checksum = 0;
    std::uint16_t rawLength = 0;
    std::array<std::uint8_t, kMaxFrameLength> raw{};

    bool verified() const { return kind == FrameKind::Verified; }
    bool isSigned() const { return (incompatFlags & kIncompatSigned) != 0; }
    std::size_t headerLength() const { return version == 1 ? kHeaderLengthV1 : kHeaderLengthV2; }

    // The complete frame as received, start byte to signature.
    std::span<const std::uint8_t> bytes() const { return {raw.data(), rawLength}; }
    // The payload bytes as received; decoders read missing bytes as zero.
    std::span<const std::uint8_t> payload() const {
        return {raw.data() + headerLength(), payloadLength};
    }

    template <typename M>
    bool is() const {
        return verified() && msgid == M::id;
    }
    template <typename M>
    std::optional<M> as() const {
        if (!is<M>()) return std::nullopt;
        return M::decode(payload());
    }
};

}  // namespace imu::mavlink
