#pragma once
// CRC-16/MCRF4XX ("X.25" in the MAVLink documentation): poly 0x1021 reflected, init 0xFFFF,
// no final xor. Check value of ASCII "123456789" is 0x6F91.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace imu::mavlink {

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

constexpr std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc) {
    std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
    tmp ^= static_cast<std::uint8_t>(tmp << 4);
    return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

constexpr std::uint16_t crcAccumulate(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
    for (std::uint8_t b : bytes) crc = crcAccumulate(b, crc);
    return crc;
}

constexpr std::uint16_t crcAccumulate(std::string_view text, std::uint16_t crc) {
    for (char c : text) crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
    return crc;
}

constexpr std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
    return crcAccumulate(bytes, kCrcInit);
}

constexpr std::uint16_t crc16(std::string_view text) {
    return crcAccumulate(text, kCrcInit);
}

}  // namespace imu::mavlink
