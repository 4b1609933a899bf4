#pragma once
// A simulated I2C bus routing addresses to simulated chips, with faults for tests: a chip can be
// absent (address NACK), fail the next N transfers, or stretch the clock beyond the bus timeout.
#include <array>
#include <cstdint>

#include "hal/i2c.hpp"
#include "port/host/sim_clock.hpp"
#include "port/host/sim_i2c_device.hpp"

namespace imu::fw::host {

enum class SimFault : uint8_t {
    None,
    Absent,  // nothing answers at the address
    Nack,    // the address is acknowledged, the data is not
    Slow,    // the chip stretches the clock for stretchMicros (a timeout if beyond the limit)
};

class SimI2cBus final : public hal::I2cBus {
  public:
    // `clock` (optional) is advanced by each transfer's duration: ~100 us per byte at 100 kHz.
    explicit SimI2cBus(SimClock* clock = nullptr, uint32_t timeoutMicros = 2000)
        : clock_(clock), timeoutMicros_(timeoutMicros) {}

    void attach(uint8_t address, SimI2cDevice& device) { slot(address).device = &device; }
    void detach(uint8_t address) { slot(address).device = nullptr; }

    void setFault(uint8_t address, SimFault fault, uint32_t stretchMicros = 0) {
        slot(address).fault = fault;
        slot(address).stretchMicros = stretchMicros;
    }
    // The next `count` transfers to the address NACK, then the chip answers again.
    void failNext(uint8_t address, uint32_t count) { slot(address).failNext = count; }

    hal::I2cStatus writeRegisters(uint8_t address, uint8_t reg, const uint8_t* data,
                                  size_t length) override {
        const auto status = begin(address, length + 1);
        if (status == hal::I2cStatus::Ok) slot(address).device->write(reg, data, length);
        return status;
    }

    hal::I2cStatus readRegisters(uint8_t address, uint8_t reg, uint8_t* out,
                                 size_t length) override {
        const auto status = begin(address, length + 2);
        if (status == hal::I2cStatus::Ok) slot(address).device->read(reg, out, length);
        return status;
    }

    uint32_t transfers() const { return transfers_; }
    uint32_t failedTransfers() const { return failed_; }
    uint32_t transfersTo(uint8_t address) const { return slots_[address & 0x7F].transfers; }

  private:
    struct Slot {
        SimI2cDevice* device{nullptr};
        SimFault fault{SimFault::None};
        uint32_t stretchMicros{0};
        uint32_t failNext{0};
        uint32_t transfers{0};
    };

    Slot& slot(uint8_t address) { return slots_[address & 0x7F]; }

    hal::I2cStatus begin(uint8_t address, size_t bytes) {
        ++transfers_;
        Slot& s = slot(address);
        ++s.transfers;
        uint64_t duration = 100 * static_cast<uint64_t>(bytes);
        hal::I2cStatus status = hal::I2cStatus::Ok;
        if (s.device == nullptr || s.fault == SimFault::Absent) {
            duration = 100;
            status = hal::I2cStatus::Nack;
        } else if (s.fault == SimFault::Nack) {
            status = hal::I2cStatus::Nack;
        } else if (s.failNext > 0) {
            --s.failNext;
            status = hal::I2cStatus::Nack;
        } else if (s.fault == SimFault::Slow) {
            duration += s.stretchMicros;
            if (duration > timeoutMicros_) {
                duration = timeoutMicros_;
                status = hal::I2cStatus::Timeout;
            }
        }
        if (clock_ != nullptr) clock_->advance(duration);
        if (status != hal::I2cStatus::Ok) ++failed_;
        return status;
    }

    SimClock* clock_;
    uint32_t timeoutMicros_;
    std::array<Slot, 128> slots_{};
    uint32_t transfers_{0};
    uint32_t failed_{0};
};

}  // namespace imu::fw::host
