#pragma once
// ITG-3205 (ITG-3200) gyroscope on I2C, registers only.
#include <array>
#include <cstdint>

#include "drivers/sensor_lifecycle.hpp"
#include "hal/i2c.hpp"
#include "math/quaternion.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::drivers {

namespace itg3205 {
inline constexpr uint8_t kAddress = 0x68;  // 0x69 with AD0 high
inline constexpr uint8_t kWhoAmI = 0x00;
inline constexpr uint8_t kSmplrtDiv = 0x15;
inline constexpr uint8_t kDlpfFs = 0x16;
inline constexpr uint8_t kIntCfg = 0x17;
inline constexpr uint8_t kIntStatus = 0x1A;
inline constexpr uint8_t kTempOutH = 0x1B;
inline constexpr uint8_t kPwrMgm = 0x3E;
inline constexpr uint8_t kWhoAmIValue = 0x34;     // bits 6:1 of WHO_AM_I
inline constexpr uint8_t kFsSel2000 = 0x03 << 3;  // FS_SEL must be 3
inline constexpr uint8_t kClockPllX = 0x01;
}  // namespace itg3205

struct Itg3205Config {
    uint8_t dlpfCfg{3};            // 3 = 42 Hz low-pass, internal rate 1 kHz
    uint8_t sampleRateDivider{9};  // 1 kHz / (9 + 1) = 100 Hz
};

template <typename T>
struct GyroSample {
    std::array<int16_t, 3> raw{};  // counts, chip axes
    int16_t rawTemperature{0};
    quat::Vec3<T> rate{quat::Vec3<T>::Zero()};  // rad/s, chip axes
    T temperatureC{0};
};

template <typename T>
class Itg3205 {
  public:
    explicit Itg3205(hal::I2cBus& bus, uint8_t address = itg3205::kAddress,
                     Itg3205Config config = {}, RecoveryPolicy policy = {})
        : bus_(bus), address_(address), config_(config), life_("ITG3205", policy) {}

    // Identity check and configuration; false (with a message in health()) when it fails.
    bool init() {
        life_.beginInit();
        if (!checkIdentityRegister(bus_, address_, itg3205::kWhoAmI, life_, [](uint8_t id) {
                return ((id >> 1) & 0x3F) == itg3205::kWhoAmIValue;
            }))
            return false;
        const uint8_t dlpfFs = static_cast<uint8_t>(itg3205::kFsSel2000 | (config_.dlpfCfg & 0x07));
        if (!writeVerified(itg3205::kPwrMgm, itg3205::kClockPllX) ||
            !writeVerified(itg3205::kSmplrtDiv, config_.sampleRateDivider) ||
            !writeVerified(itg3205::kDlpfFs, dlpfFs)) {
            FixedText<50> why;
            why.append("ITG3205 config failed");
            return life_.initFailed(why);
        }
        return life_.initSucceeded();
    }

    // One burst read of temperature and the three rates.
    ReadStatus read(GyroSample<T>& out) {
        if (!life_.readyToRead([&] { return init(); })) return ReadStatus::Unavailable;
        uint8_t bytes[8];
        const auto status = withRetries(life_.policy(), life_.health(), [&] {
            return bus_.readRegisters(address_, itg3205::kTempOutH, bytes, sizeof bytes);
        });
        if (status != hal::I2cStatus::Ok) return life_.transferFailed(status);
        out.rawTemperature = int16FromBigEndian(bytes);
        for (int axis = 0; axis < 3; ++axis)
            out.raw[axis] = int16FromBigEndian(bytes + 2 + 2 * axis);
        scale(out);
        return life_.sampleDone(true, "");
    }

    static void scale(GyroSample<T>& sample) {
        const T radPerCount = gy85::itg3205::kRadPerSecondPerLsb<T>;
        for (int axis = 0; axis < 3; ++axis) sample.rate[axis] = T(sample.raw[axis]) * radPerCount;
        sample.temperatureC = T(gy85::itg3205::kTempOffsetC) +
                              (T(sample.rawTemperature) + T(gy85::itg3205::kTempRawOffset)) /
                                  T(gy85::itg3205::kTempLsbPerC);
    }

    const SensorHealth& health() const { return life_.health(); }

  private:
    bool writeVerified(uint8_t reg, uint8_t value) {
        return writeRegisterVerified(bus_, address_, life_, reg, value);
    }

    hal::I2cBus& bus_;
    uint8_t address_;
    Itg3205Config config_;
    SensorLifecycle life_;
};

}  // namespace imu::fw::drivers
