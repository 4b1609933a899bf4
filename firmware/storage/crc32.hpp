#pragma once
// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320); check value of "123456789" is 0xCBF43926.
#include <array>
#include <cstddef>
#include <cstdint>

namespace imu::fw::storage {

namespace detail {
constexpr std::array<uint32_t, 256> makeCrc32Table() {
    std::array<uint32_t, 256> table{};
    for (uint32_t i = 0; i < 256; ++i) {
        uint32_t crc = i;
        for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
        table[i] = crc;
    }
    return table;
}
inline constexpr std::array<uint32_t, 256> kCrc32Table = makeCrc32Table();
}  // namespace detail

// Continues a CRC: pass the previous return value as `crc` (start with 0).
constexpr uint32_t crc32(const uint8_t* data, size_t length, uint32_t crc = 0) {
    crc = ~crc;
    for (size_t i = 0; i < length; ++i)
        crc = detail::kCrc32Table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

}  // namespace imu::fw::storage
