#pragma once
// A free-running count of CPU cycles (on the STM32F103 the DWT cycle counter at 72 MHz; under
// QEMU with -icount shift=0 the instructions executed). Optional: the firmware measures the cost
// of its EKF step and of each 100 Hz cycle with it when the port has one.
#include <cstdint>

namespace imu::fw::hal {

class CycleCounter {
  public:
    // Cycles (or instructions) since some start; wraps at 2^32.
    virtual uint32_t cycles() const = 0;
    // The target clock the counts are a share of (SYS_STATUS.load): 72 MHz on the STM32F103.
    virtual uint32_t targetHz() const = 0;

  protected:
    ~CycleCounter() = default;
};

}  // namespace imu::fw::hal
