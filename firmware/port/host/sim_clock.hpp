#pragma once
// A manually advanced microsecond clock for tests and the simulated board.
#include <cstdint>

#include "hal/clock.hpp"

namespace imu::fw::host {

class SimClock final : public hal::Clock {
  public:
    uint64_t micros() const override { return now_; }
    void advance(uint64_t microseconds) { now_ += microseconds; }
    void set(uint64_t microseconds) { now_ = microseconds; }

  private:
    uint64_t now_{0};
};

}  // namespace imu::fw::host
