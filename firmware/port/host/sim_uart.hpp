#pragma once
// A simulated UART for host tests: the transmit side drains at the baud rate (10 bits per byte)
// against a SimClock, so writeSpace() shrinks when the application queues faster than the link
// carries; drained bytes are collected for the test. The receive side is fed with inject().
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "hal/uart.hpp"
#include "port/host/sim_clock.hpp"

namespace imu::fw::host {

class SimUart final : public hal::Uart {
  public:
    SimUart(const SimClock& clock, uint32_t baud, size_t transmitBufferBytes = 512)
        : clock_(clock),
          baud_(baud),
          capacity_(transmitBufferBytes),
          lastDrainUs_(clock.micros()) {}

    size_t writeSpace() const override {
        drain();
        return capacity_ - pending_.size();
    }
    size_t write(const uint8_t* data, size_t length) override {
        const size_t space = writeSpace();
        const size_t taken = length < space ? length : space;
        if (taken < length) ++shortWrites_;
        pending_.insert(pending_.end(), data, data + taken);
        return taken;
    }
    size_t read(uint8_t* out, size_t capacity) override {
        size_t n = 0;
        while (n < capacity && !received_.empty()) {
            out[n++] = received_.front();
            received_.pop_front();
        }
        return n;
    }

    void inject(const uint8_t* data, size_t length) {
        received_.insert(received_.end(), data, data + length);
    }
    // Bytes that have left the transmitter so far (cleared by the call).
    std::vector<uint8_t> takeTransmitted() {
        drain();
        std::vector<uint8_t> out;
        out.swap(wire_);
        return out;
    }
    uint32_t shortWrites() const { return shortWrites_; }

  private:
    void drain() const {
        const uint64_t now = clock_.micros();
        const uint64_t bytes = (now - lastDrainUs_) * baud_ / 10 / 1000000;
        if (bytes == 0) return;
        lastDrainUs_ += bytes * 10 * 1000000 / baud_;
        for (uint64_t i = 0; i < bytes && !pending_.empty(); ++i) {
            wire_.push_back(pending_.front());
            pending_.pop_front();
        }
        if (pending_.empty()) lastDrainUs_ = now;
    }

    const SimClock& clock_;
    uint32_t baud_;
    size_t capacity_;
    mutable uint64_t lastDrainUs_;
    mutable std::deque<uint8_t> pending_;
    mutable std::vector<uint8_t> wire_;
    std::deque<uint8_t> received_;
    uint32_t shortWrites_{0};
};

}  // namespace imu::fw::host
