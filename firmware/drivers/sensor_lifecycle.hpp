#pragma once
// The init / read / fail / re-init state machine shared by the drivers. A driver never loops on
// the bus: each read() costs at most one init (a handful of transfers) or one burst read, each
// with the policy's bounded retries.
#include <cstdint>

#include "drivers/sensor_health.hpp"
#include "hal/i2c.hpp"

namespace imu::fw::drivers {

class SensorLifecycle {
  public:
    SensorLifecycle(const char* name, RecoveryPolicy policy) : name_(name), policy_(policy) {}

    const RecoveryPolicy& policy() const { return policy_; }
    SensorHealth& health() { return health_; }
    const SensorHealth& health() const { return health_; }
    const char* name() const { return name_; }

    // True when the chip is configured; otherwise runs `init` if the back-off has elapsed.
    template <typename Init>
    bool readyToRead(Init&& init) {
        if (health_.configured) return true;
        if (initCountdown_ > 0) {
            --initCountdown_;
            return false;
        }
        return init();
    }

    void beginInit() {
        ++health_.initAttempts;
        health_.configured = false;
        health_.healthy = false;
    }

    // Records a failed init; the next attempt happens after the policy's interval.
    bool initFailed(const FixedText<50>& why) {
        health_.configured = false;
        health_.healthy = false;
        initCountdown_ = policy_.reinitIntervalReads;
        postIfNew(why);
        return false;
    }

    bool initSucceeded() {
        health_.present = true;
        health_.configured = true;
        health_.consecutiveFailures = 0;
        initCountdown_ = 0;
        FixedText<50> text;
        text.append(name_);
        if (everConfigured_) {
            ++health_.reinitCount;
            text.append(" recovered");
        } else {
            text.append(" ok");
        }
        everConfigured_ = true;
        health_.post(text, mavlink::MAV_SEVERITY_INFO);
        return true;
    }

    ReadStatus transferFailed(hal::I2cStatus status) {
        health_.healthy = false;
        ++health_.consecutiveFailures;
        if (health_.consecutiveFailures == 1) {
            FixedText<50> text;
            text.append(name_).append(" read failed (").append(describe(status)).append(")");
            health_.post(text, mavlink::MAV_SEVERITY_WARNING);
        }
        if (health_.consecutiveFailures >= policy_.reinitAfterFailures) {
            health_.configured = false;
            initCountdown_ = 0;  // re-init on the next read()
            FixedText<50> text;
            text.append(name_).append(" lost, re-init");
            health_.post(text, mavlink::MAV_SEVERITY_WARNING);
            health_.consecutiveFailures = 0;
        }
        return ReadStatus::Failed;
    }

    ReadStatus sampleDone(bool valid, const char* invalidReason) {
        health_.consecutiveFailures = 0;
        if (valid) {
            health_.healthy = true;
            ++health_.goodSamples;
            lastInvalid_ = false;
            return ReadStatus::Ok;
        }
        health_.healthy = false;
        ++health_.invalidSamples;
        ++health_.errorCount;
        if (!lastInvalid_) {
            FixedText<50> text;
            text.append(name_).append(" ").append(invalidReason);
            health_.post(text, mavlink::MAV_SEVERITY_WARNING);
        }
        lastInvalid_ = true;
        return ReadStatus::Invalid;
    }

  private:
    void postIfNew(const FixedText<50>& text) {
        const char* a = text.c_str();
        const char* b = health_.message.c_str();
        while (*a != '\0' && *a == *b) ++a, ++b;
        if (*a != *b || health_.messageSequence == 0)
            health_.post(text, mavlink::MAV_SEVERITY_WARNING);
    }

    const char* name_;
    RecoveryPolicy policy_;
    SensorHealth health_{};
    uint16_t initCountdown_{0};
    bool everConfigured_{false};
    bool lastInvalid_{false};
};

// Writes one configuration register and reads it back (each transfer with retries).
inline bool writeRegisterVerified(hal::I2cBus& bus, uint8_t address, SensorLifecycle& life,
                                  uint8_t reg, uint8_t value) {
    if (withRetries(life.policy(), life.health(),
                    [&] { return bus.writeRegister(address, reg, value); }) != hal::I2cStatus::Ok)
        return false;
    uint8_t readBack = 0;
    if (withRetries(life.policy(), life.health(),
                    [&] { return bus.readRegister(address, reg, readBack); }) != hal::I2cStatus::Ok)
        return false;
    return readBack == value;
}

// Reads a one-byte identity register (with retries). A chip that does not answer or answers
// with the wrong identity is marked absent and the reason posted; returns true when it matches.
template <typename IsExpected>
bool checkIdentityRegister(hal::I2cBus& bus, uint8_t address, uint8_t reg, SensorLifecycle& life,
                           IsExpected&& isExpected) {
    uint8_t id = 0;
    const auto status = withRetries(life.policy(), life.health(),
                                    [&] { return bus.readRegister(address, reg, id); });
    if (status == hal::I2cStatus::Ok && isExpected(id)) return true;
    life.health().present = false;
    FixedText<50> why;
    why.append(life.name());
    if (status != hal::I2cStatus::Ok)
        why.append(" not found at ").appendHex(address);
    else
        why.append(" bad id ").appendHex(id);
    life.initFailed(why);
    return false;
}

// Big- and little-endian int16 from two bytes.
inline int16_t int16FromBigEndian(const uint8_t* p) {
    return static_cast<int16_t>(static_cast<uint16_t>((p[0] << 8) | p[1]));
}
inline int16_t int16FromLittleEndian(const uint8_t* p) {
    return static_cast<int16_t>(static_cast<uint16_t>((p[1] << 8) | p[0]));
}

}  // namespace imu::fw::drivers
