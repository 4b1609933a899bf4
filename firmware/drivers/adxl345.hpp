#pragma once
// ADXL345 accelerometer on I2C, registers only.
#include <array>
#include <cstdint>

#include "drivers/sensor_lifecycle.hpp"
#include "hal/i2c.hpp"
#include "math/quaternion.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::drivers {

namespace adxl345 {
inline constexpr uint8_t kAddress = 0x53;
inline constexpr uint8_t kDevId = 0x00;
inline constexpr uint8_t kBwRate = 0x2C;
inline constexpr uint8_t kPowerCtl = 0x2D;
inline constexpr uint8_t kDataFormat = 0x31;
inline constexpr uint8_t kDataX0 = 0x32;
inline constexpr uint8_t kDevIdValue = 0xE5;
inline constexpr uint8_t kMeasure = 0x08;
inline constexpr uint8_t kFullResolution = 0x08;
}  // namespace adxl345

struct Adxl345Config {
    uint8_t bwRate{0x0A};  // 100 Hz output rate
    uint8_t range{3};      // DATA_FORMAT bits 1:0: 0 +-2 g, 1 +-4, 2 +-8, 3 +-16 (full resolution)
};

template <typename T>
struct AccelSample {
    std::array<int16_t, 3> raw{};                // counts, chip axes
    quat::Vec3<T> accel{quat::Vec3<T>::Zero()};  // m/s^2, chip axes (specific force)
};

template <typename T>
class Adxl345 {
  public:
    explicit Adxl345(hal::I2cBus& bus, uint8_t address = adxl345::kAddress,
                     Adxl345Config config = {}, RecoveryPolicy policy = {})
        : bus_(bus), address_(address), config_(config), life_("ADXL345", policy) {}

    bool init() {
        life_.beginInit();
        if (!checkIdentityRegister(bus_, address_, adxl345::kDevId, life_,
                                   [](uint8_t id) { return id == adxl345::kDevIdValue; }))
            return false;
        const uint8_t format = static_cast<uint8_t>(adxl345::kFullResolution | (config_.range & 3));
        // Rate and format first, then leave standby.
        if (!writeVerified(adxl345::kBwRate, config_.bwRate) ||
            !writeVerified(adxl345::kDataFormat, format) ||
            !writeVerified(adxl345::kPowerCtl, adxl345::kMeasure)) {
            FixedText<50> why;
            why.append("ADXL345 config failed");
            return life_.initFailed(why);
        }
        return life_.initSucceeded();
    }

    ReadStatus read(AccelSample<T>& out) {
        if (!life_.readyToRead([&] { return init(); })) return ReadStatus::Unavailable;
        uint8_t bytes[6];
        const auto status = withRetries(life_.policy(), life_.health(), [&] {
            return bus_.readRegisters(address_, adxl345::kDataX0, bytes, sizeof bytes);
        });
        if (status != hal::I2cStatus::Ok) return life_.transferFailed(status);
        for (int axis = 0; axis < 3; ++axis)
            out.raw[axis] = int16FromLittleEndian(bytes + 2 * axis);
        scale(out);
        return life_.sampleDone(true, "");
    }

    static void scale(AccelSample<T>& sample) {
        const T perCount = gy85::adxl345::kMetresPerSecond2PerLsb<T>;  // full resolution
        for (int axis = 0; axis < 3; ++axis) sample.accel[axis] = T(sample.raw[axis]) * perCount;
    }

    const SensorHealth& health() const { return life_.health(); }

  private:
    bool writeVerified(uint8_t reg, uint8_t value) {
        return writeRegisterVerified(bus_, address_, life_, reg, value);
    }

    hal::I2cBus& bus_;
    uint8_t address_;
    Adxl345Config config_;
    SensorLifecycle life_;
};

}  // namespace imu::fw::drivers
