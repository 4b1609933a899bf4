#pragma once
// Monotonic microsecond clock.
#include <cstdint>

namespace imu::fw::hal {

class Clock {
  public:
    virtual uint64_t micros() const = 0;

  protected:
    ~Clock() = default;
};

}  // namespace imu::fw::hal
