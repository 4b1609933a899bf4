#pragma once
// HMC5883L magnetometer on I2C, registers only. Data registers are X, Z, Y (big-endian); -4096 on
// an axis means overflow and invalidates the sample. Boards sold as HMC5883L often carry a
// QMC5883L at 0x0D instead: it is detected and reported, never read as if it were an HMC5883L.
#include <array>
#include <cstdint>

#include "drivers/sensor_lifecycle.hpp"
#include "hal/i2c.hpp"
#include "math/quaternion.hpp"
#include "sensors/gy85.hpp"

namespace imu::fw::drivers {

namespace hmc5883l {
inline constexpr uint8_t kAddress = 0x1E;
inline constexpr uint8_t kQmc5883lAddress = 0x0D;
inline constexpr uint8_t kQmcChipIdRegister = 0x0D;
inline constexpr uint8_t kQmcChipIdValue = 0xFF;
inline constexpr uint8_t kCra = 0x00;
inline constexpr uint8_t kCrb = 0x01;
inline constexpr uint8_t kMode = 0x02;
inline constexpr uint8_t kDataXMsb = 0x03;
inline constexpr uint8_t kStatus = 0x09;
inline constexpr uint8_t kIdA = 0x0A;
inline constexpr uint8_t kModeContinuous = 0x00;
inline constexpr uint8_t kModeSingle = 0x01;
}  // namespace hmc5883l

struct Hmc5883lConfig {
    uint8_t cra{0x18};  // 1 sample averaged, 75 Hz (used in continuous mode), normal measurement
    uint8_t gain{gy85::hmc5883l::kDefaultGain};  // GN1: +-1.3 Ga, 1090 LSB/Ga
    // Single-measurement mode: each read() triggers the next conversion (~6 ms), so a 100 Hz
    // loop gets a fresh sample every cycle; continuous mode tops out at 75 Hz.
    bool singleMeasurement{true};
};

template <typename T>
struct MagSample {
    std::array<int16_t, 3> raw{};                // counts in X, Y, Z order (reordered from X, Z, Y)
    quat::Vec3<T> field{quat::Vec3<T>::Zero()};  // uT, chip axes
    bool overflow{false};
};

template <typename T>
class Hmc5883l {
  public:
    explicit Hmc5883l(hal::I2cBus& bus, Hmc5883lConfig config = {}, RecoveryPolicy policy = {})
        : bus_(bus), config_(config), life_("HMC5883L", policy) {}

    bool init() {
        life_.beginInit();
        auto& health = life_.health();
        uint8_t id[3] = {0, 0, 0};
        const auto status = withRetries(life_.policy(), health, [&] {
            return bus_.readRegisters(hmc5883l::kAddress, hmc5883l::kIdA, id, sizeof id);
        });
        FixedText<50> why;
        if (status != hal::I2cStatus::Ok) {
            health.present = false;
            qmcDetected_ = probeQmc5883l();
            if (qmcDetected_)
                why.append("QMC5883L found, not supported");
            else
                why.append("HMC5883L not found at ").appendHex(hmc5883l::kAddress);
            return life_.initFailed(why);
        }
        qmcDetected_ = false;
        if (id[0] != 'H' || id[1] != '4' || id[2] != '3') {
            health.present = false;
            why.append("HMC5883L bad id ").appendHex(id[0]).appendChar(' ').appendHex(id[1]);
            why.appendChar(' ').appendHex(id[2]);
            return life_.initFailed(why);
        }
        const uint8_t crb = static_cast<uint8_t>((config_.gain & 0x07) << 5);
        if (!writeRegisterVerified(bus_, hmc5883l::kAddress, life_, hmc5883l::kCra, config_.cra) ||
            !writeRegisterVerified(bus_, hmc5883l::kAddress, life_, hmc5883l::kCrb, crb) ||
            !writeMode()) {
            why.append("HMC5883L config failed");
            return life_.initFailed(why);
        }
        return life_.initSucceeded();
    }

    ReadStatus read(MagSample<T>& out) {
        if (!life_.readyToRead([&] { return init(); })) return ReadStatus::Unavailable;
        uint8_t bytes[6];
        auto status = withRetries(life_.policy(), life_.health(), [&] {
            return bus_.readRegisters(hmc5883l::kAddress, hmc5883l::kDataXMsb, bytes, sizeof bytes);
        });
        if (status != hal::I2cStatus::Ok) return life_.transferFailed(status);
        out.raw[0] = int16FromBigEndian(bytes);      // X
        out.raw[2] = int16FromBigEndian(bytes + 2);  // Z
        out.raw[1] = int16FromBigEndian(bytes + 4);  // Y
        constexpr int16_t kOverflow = gy85::hmc5883l::kOverflow;
        out.overflow =
            out.raw[0] == kOverflow || out.raw[1] == kOverflow || out.raw[2] == kOverflow;
        scale(out, config_.gain);
        if (config_.singleMeasurement) {
            status = withRetries(life_.policy(), life_.health(), [&] {
                return bus_.writeRegister(hmc5883l::kAddress, hmc5883l::kMode,
                                          hmc5883l::kModeSingle);
            });
            if (status != hal::I2cStatus::Ok) return life_.transferFailed(status);
        }
        return life_.sampleDone(!out.overflow, "overflow");
    }

    static void scale(MagSample<T>& sample, uint8_t gain) {
        // uT per count for the gain, computed in double at compile time (gy85.hpp): the same
        // values as dividing at run time, without double arithmetic on a part that has no FPU.
        const T perCount = gy85::hmc5883l::kMicroTeslaPerLsb<T>[gain & 0x07];
        for (int axis = 0; axis < 3; ++axis) sample.field[axis] = T(sample.raw[axis]) * perCount;
    }

    const SensorHealth& health() const { return life_.health(); }
    bool qmc5883lDetected() const { return qmcDetected_; }

  private:
    bool writeMode() {
        if (!config_.singleMeasurement)
            return writeRegisterVerified(bus_, hmc5883l::kAddress, life_, hmc5883l::kMode,
                                         hmc5883l::kModeContinuous);
        // In single mode the chip returns to idle by itself, so there is nothing to read back.
        return withRetries(life_.policy(), life_.health(), [&] {
                   return bus_.writeRegister(hmc5883l::kAddress, hmc5883l::kMode,
                                             hmc5883l::kModeSingle);
               }) == hal::I2cStatus::Ok;
    }

    // One transfer, no retries: only tells an absent HMC5883L from a QMC5883L lookalike.
    bool probeQmc5883l() {
        uint8_t chipId = 0;
        return bus_.readRegister(hmc5883l::kQmc5883lAddress, hmc5883l::kQmcChipIdRegister,
                                 chipId) == hal::I2cStatus::Ok &&
               chipId == hmc5883l::kQmcChipIdValue;
    }

    hal::I2cBus& bus_;
    Hmc5883lConfig config_;
    SensorLifecycle life_;
    bool qmcDetected_{false};
};

}  // namespace imu::fw::drivers
