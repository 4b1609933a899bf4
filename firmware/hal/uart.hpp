#pragma once
// Non-blocking UART. The application asks how much room the transmit side has before queueing a
// message, so it never queues more than the link carries.
#include <cstddef>
#include <cstdint>

namespace imu::fw::hal {

class Uart {
  public:
    // Bytes that write() accepts right now without blocking.
    virtual size_t writeSpace() const = 0;
    // Queues up to `length` bytes; returns how many were taken (never blocks).
    virtual size_t write(const uint8_t* data, size_t length) = 0;
    // Copies up to `capacity` received bytes into `out`; returns how many (0 when none).
    virtual size_t read(uint8_t* out, size_t capacity) = 0;

  protected:
    ~Uart() = default;
};

}  // namespace imu::fw::hal
