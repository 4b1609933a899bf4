#pragma once
// Non-volatile storage: a byte-addressed region of size() bytes. On flash the port maps erase()
// to whole pages; callers keep their regions page-aligned (storage uses two halves of the region).
#include <cstddef>
#include <cstdint>

namespace imu::fw::hal {

enum class NvmStatus : uint8_t {
    Ok,
    OutOfRange,  // offset + length beyond size()
    Error,       // the device failed (or power was lost) during the operation
};

class Nvm {
  public:
    virtual size_t size() const = 0;
    virtual NvmStatus read(size_t offset, uint8_t* out, size_t length) = 0;
    virtual NvmStatus write(size_t offset, const uint8_t* data, size_t length) = 0;
    // Sets the range to the erased state (0xFF).
    virtual NvmStatus erase(size_t offset, size_t length) = 0;

  protected:
    ~Nvm() = default;
};

}  // namespace imu::fw::hal
