#pragma once
// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320); check value of "123456789" is 0xCBF43926.
#include <cstddef>
#include <cstdint>

namespace imu::fw::storage {

// Continues a CRC: pass the previous return value as `crc` (start with 0).
constexpr uint32_t crc32(const uint8_t* data, size_t length, uint32_t crc = 0) {
    // Bit by bit, without a 1 kB table: the STM32 image has no flash to spare, and the CRC runs
    // only when the parameters are loaded or saved.
    crc = ~crc;
    for (size_t i = 0; i < length; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

}  // namespace imu::fw::storage
