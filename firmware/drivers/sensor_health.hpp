#pragma once
// Health bookkeeping shared by the sensor drivers: what the application reports in SYS_STATUS
// (flags, error counter) and STATUSTEXT (the latest message and its severity, with a sequence
// number that changes whenever a new message is posted, so each event is sent once).
#include <cstdint>

#include "drivers/fixed_text.hpp"
#include "hal/i2c.hpp"
#include "protocol/enums.hpp"

namespace imu::fw::drivers {

// Retry and recovery policy, identical for the three chips.
struct RecoveryPolicy {
    uint8_t attemptsPerTransfer{3};   // one transfer is tried at most this many times
    uint16_t reinitAfterFailures{5};  // consecutive failed reads before the chip is re-initialised
    uint16_t reinitIntervalReads{100};  // while absent, try init again every this many read() calls
};

enum class ReadStatus : uint8_t {
    Ok,           // a fresh, valid sample
    Invalid,      // the chip answered but the sample is unusable (e.g. magnetometer overflow)
    Failed,       // the transfer failed after the retries
    Unavailable,  // the chip is not initialised (absent, wrong identity, or waiting to re-init)
};

struct SensorHealth {
    bool present{false};     // identity confirmed
    bool configured{false};  // configuration written and read back
    bool healthy{false};     // the last read() produced a valid sample
    uint32_t errorCount{0};  // failed I2C transfers (after retries) + invalid samples
    uint32_t failedTransfers{0};
    uint32_t invalidSamples{0};
    uint32_t goodSamples{0};
    uint32_t initAttempts{0};
    uint32_t reinitCount{0};  // successful inits after the first one
    uint16_t consecutiveFailures{0};
    uint32_t messageSequence{0};  // incremented with every new message
    FixedText<50> message;
    // MAV_SEVERITY of the message: INFO for good news (found, recovered), WARNING for a fault.
    uint8_t messageSeverity{mavlink::MAV_SEVERITY_WARNING};

    void post(const FixedText<50>& text, uint8_t severity) {
        message = text;
        messageSeverity = severity;
        ++messageSequence;
    }
};

// Runs one transfer with the policy's retries; counts the failure once if all attempts fail.
template <typename Transfer>
hal::I2cStatus withRetries(const RecoveryPolicy& policy, SensorHealth& health,
                           Transfer&& transfer) {
    hal::I2cStatus status = hal::I2cStatus::Nack;
    for (uint8_t attempt = 0; attempt < policy.attemptsPerTransfer; ++attempt) {
        status = transfer();
        if (status == hal::I2cStatus::Ok) return status;
    }
    ++health.failedTransfers;
    ++health.errorCount;
    return status;
}

inline const char* describe(hal::I2cStatus status) {
    switch (status) {
        case hal::I2cStatus::Ok:
            return "ok";
        case hal::I2cStatus::Nack:
            return "nack";
        case hal::I2cStatus::Timeout:
            return "timeout";
    }
    return "?";
}

}  // namespace imu::fw::drivers
