#pragma once
// A simulated I2C chip: a 256-byte register file with an auto-incrementing pointer. Chips
// override the hooks to make registers read-only, give writes an effect, or wrap the pointer.
#include <array>
#include <cstddef>
#include <cstdint>

namespace imu::fw::host {

class SimI2cDevice {
  public:
    virtual ~SimI2cDevice() = default;

    void write(uint8_t reg, const uint8_t* data, size_t length) {
        uint8_t pointer = reg;
        for (size_t i = 0; i < length; ++i) {
            writeRegister(pointer, data[i]);
            pointer = nextPointer(pointer);
        }
        ++writeTransfers_;
    }

    void read(uint8_t reg, uint8_t* out, size_t length) {
        uint8_t pointer = reg;
        for (size_t i = 0; i < length; ++i) {
            out[i] = readRegister(pointer);
            pointer = nextPointer(pointer);
        }
        afterRead();
        ++readTransfers_;
    }

    // Direct access for tests (no side effects).
    uint8_t peek(uint8_t reg) const { return registers_[reg]; }
    void poke(uint8_t reg, uint8_t value) { registers_[reg] = value; }
    uint32_t writeTransfers() const { return writeTransfers_; }
    uint32_t readTransfers() const { return readTransfers_; }

  protected:
    virtual void writeRegister(uint8_t reg, uint8_t value) { registers_[reg] = value; }
    virtual uint8_t readRegister(uint8_t reg) { return registers_[reg]; }
    virtual uint8_t nextPointer(uint8_t reg) const { return static_cast<uint8_t>(reg + 1); }
    virtual void afterRead() {}

    void putBigEndian(uint8_t reg, int16_t value) {
        registers_[reg] = static_cast<uint8_t>(static_cast<uint16_t>(value) >> 8);
        registers_[reg + 1] = static_cast<uint8_t>(static_cast<uint16_t>(value) & 0xFF);
    }
    void putLittleEndian(uint8_t reg, int16_t value) {
        registers_[reg] = static_cast<uint8_t>(static_cast<uint16_t>(value) & 0xFF);
        registers_[reg + 1] = static_cast<uint8_t>(static_cast<uint16_t>(value) >> 8);
    }

    std::array<uint8_t, 256> registers_{};

  private:
    uint32_t writeTransfers_{0};
    uint32_t readTransfers_{0};
};

}  // namespace imu::fw::host
