#pragma once
// I2C master interface. Every call must return within a bounded time (the port enforces a
// timeout); the drivers retry a limited number of times on top of it.
#include <cstddef>
#include <cstdint>

namespace imu::fw::hal {

enum class I2cStatus : uint8_t {
    Ok,
    Nack,     // address or data byte not acknowledged (device absent or busy)
    Timeout,  // bus stuck or clock stretched beyond the port's limit
};

class I2cBus {
  public:
    // Writes `length` bytes to consecutive registers starting at `reg`.
    virtual I2cStatus writeRegisters(uint8_t address, uint8_t reg, const uint8_t* data,
                                     size_t length) = 0;
    // Sets the register pointer to `reg` and reads `length` bytes (repeated start).
    virtual I2cStatus readRegisters(uint8_t address, uint8_t reg, uint8_t* out, size_t length) = 0;

    I2cStatus writeRegister(uint8_t address, uint8_t reg, uint8_t value) {
        return writeRegisters(address, reg, &value, 1);
    }
    I2cStatus readRegister(uint8_t address, uint8_t reg, uint8_t& value) {
        return readRegisters(address, reg, &value, 1);
    }

  protected:
    ~I2cBus() = default;
};

}  // namespace imu::fw::hal
