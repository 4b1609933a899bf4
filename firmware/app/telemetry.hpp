#pragma once
// The telemetry messages, built from the firmware's current state: HEARTBEAT, SYS_STATUS,
// ATTITUDE_QUATERNION, ATTITUDE, RAW_IMU, SCALED_IMU, GPS_RAW_INT, and the cycle cost as
// NAMED_VALUE_INT. The streams and MAV_CMD_REQUEST_MESSAGE send the same messages.
#include <cstddef>
#include <cstdint>

#include "app/attitude_filter.hpp"
#include "app/mavlink_tx.hpp"
#include "app/sensor_frontend.hpp"
#include "gps/nmea.hpp"
#include "hal/cycle_counter.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "protocol/enums.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"
#include "protocol/parser.hpp"

namespace imu::fw::app {

// The cost of the last cycles in counts of hal::CycleCounter.
struct CycleCost {
    uint32_t ekfLast{0};
    uint32_t cycleLast{0};
    uint32_t ekfMax{0};    // since the last report
    uint32_t cycleMax{0};  // since the last report
};

inline uint16_t saturate16(uint32_t v) {
    return v > 0xFFFF ? 0xFFFF : uint16_t(v);
}
inline int16_t clamp16(float v) {
    if (!(v == v)) return 0;
    if (v > 32767.0f) return 32767;
    if (v < -32768.0f) return -32768;
    return static_cast<int16_t>(v < 0 ? v - 0.5f : v + 0.5f);
}

class TelemetryMessages {
  public:
    // With a cycle counter SYS_STATUS.load is the share of its targetHz(), else of the time.
    TelemetryMessages(const AttitudeFilter& filter, const BodySample& sample,
                      const SensorFrontend& sensors, const gps::NmeaParser& gps,
                      const mavlink::Parser& rx, MavlinkTx& tx,
                      const hal::CycleCounter* cycleCounter)
        : filter_(filter),
          sample_(sample),
          sensors_(sensors),
          gps_(gps),
          rx_(rx),
          tx_(tx),
          cycleCounter_(cycleCounter) {}

    // The time (or target cycles) spent in the cycle, for SYS_STATUS.load.
    void startLoadWindow(uint64_t nowUs) { loadWindowStartUs_ = nowUs; }
    void addBusyUs(uint64_t us) { busyUs_ += us; }
    void addBusyCycles(uint32_t cycles) { busyCycles_ += cycles; }

    mavlink::msg::Heartbeat heartbeat() const {
        mavlink::msg::Heartbeat m;
        m.type = mavlink::MAV_TYPE_ONBOARD_CONTROLLER;
        m.autopilot = mavlink::MAV_AUTOPILOT_INVALID;
        m.systemStatus =
            filter_.initialised() ? mavlink::MAV_STATE_ACTIVE : mavlink::MAV_STATE_STANDBY;
        return m;
    }

    // Starts a new load window.
    mavlink::msg::SysStatus sysStatus(uint64_t nowUs) {
        using namespace mavlink;
        const uint32_t fitted = MAV_SYS_STATUS_SENSOR_3D_GYRO | MAV_SYS_STATUS_SENSOR_3D_ACCEL |
                                MAV_SYS_STATUS_SENSOR_3D_MAG | MAV_SYS_STATUS_SENSOR_GPS |
                                MAV_SYS_STATUS_SENSOR_AHRS;
        uint32_t health = 0;
        if (sensors_.gyroHealth().healthy) health |= MAV_SYS_STATUS_SENSOR_3D_GYRO;
        if (sensors_.accelHealth().healthy) health |= MAV_SYS_STATUS_SENSOR_3D_ACCEL;
        if (sensors_.magHealth().healthy) health |= MAV_SYS_STATUS_SENSOR_3D_MAG;
        const auto fix = gps_.fixTypeAt(nowUs);
        if (fix >= gps::FixType::Fix2D) health |= MAV_SYS_STATUS_SENSOR_GPS;
        if (filter_.initialised()) health |= MAV_SYS_STATUS_SENSOR_AHRS;
        msg::SysStatus m;
        m.onboardControlSensorsPresent = fitted;
        m.onboardControlSensorsEnabled = fitted;
        m.onboardControlSensorsHealth = health;
        const uint64_t window = nowUs - loadWindowStartUs_;
        if (cycleCounter_ != nullptr) {
            // Per mille of the target's cycles in the window: busy / (window_s * targetHz).
            const uint64_t available = window * cycleCounter_->targetHz() / 1000000u;
            const uint64_t perMille = available > 0 ? busyCycles_ * 1000 / available : 0;
            m.load = perMille > 0xFFFF ? uint16_t(0xFFFF) : static_cast<uint16_t>(perMille);
        } else {
            m.load = window > 0 ? static_cast<uint16_t>(busyUs_ * 1000 / window) : 0;
        }
        busyUs_ = 0;
        busyCycles_ = 0;
        loadWindowStartUs_ = nowUs;
        const auto& c = tx_.counters();
        const uint32_t attempted = c.framesSent + c.streamDropped + c.replyDropped;
        m.dropRateComm = attempted > 0
                             ? static_cast<uint16_t>(
                                   (uint64_t(c.streamDropped + c.replyDropped) * 10000) / attempted)
                             : 0;
        m.errorsComm = saturate16(rx_.stats().badChecksums);
        m.errorsCount1 = saturate16(sensors_.gyroHealth().errorCount);
        m.errorsCount2 = saturate16(sensors_.accelHealth().errorCount);
        m.errorsCount3 = saturate16(sensors_.magHealth().errorCount);
        m.errorsCount4 = saturate16(c.streamDropped);
        m.batteryRemaining = -1;
        return m;
    }

    mavlink::msg::AttitudeQuaternion attitudeQuaternion(uint64_t nowUs) const {
        const auto q = filter_.attitude();
        const auto w = filter_.rate();
        mavlink::msg::AttitudeQuaternion m;
        m.timeBootMs = static_cast<uint32_t>(nowUs / 1000);
        m.q1 = q[0];
        m.q2 = q[1];
        m.q3 = q[2];
        m.q4 = q[3];
        m.rollspeed = w[0];
        m.pitchspeed = w[1];
        m.yawspeed = w[2];
        return m;
    }

    mavlink::msg::Attitude attitude(uint64_t nowUs) const {
        const auto e = quat::toEuler(filter_.attitude());
        const auto w = filter_.rate();
        mavlink::msg::Attitude m;
        m.timeBootMs = static_cast<uint32_t>(nowUs / 1000);
        m.roll = e.roll;
        m.pitch = e.pitch;
        m.yaw = e.yaw;
        m.rollspeed = w[0];
        m.pitchspeed = w[1];
        m.yawspeed = w[2];
        return m;
    }

    mavlink::msg::RawImu rawImu(uint64_t nowUs) const {
        mavlink::msg::RawImu m;
        m.timeUsec = nowUs;
        m.xacc = sample_.accelCounts[0];
        m.yacc = sample_.accelCounts[1];
        m.zacc = sample_.accelCounts[2];
        m.xgyro = sample_.gyroCounts[0];
        m.ygyro = sample_.gyroCounts[1];
        m.zgyro = sample_.gyroCounts[2];
        m.xmag = sample_.magCounts[0];
        m.ymag = sample_.magCounts[1];
        m.zmag = sample_.magCounts[2];
        m.temperature = clamp16(sample_.temperatureC * 100.0f);
        return m;
    }

    mavlink::msg::ScaledImu scaledImu(uint64_t nowUs) const {
        mavlink::msg::ScaledImu m;
        m.timeBootMs = static_cast<uint32_t>(nowUs / 1000);
        const float mgPerMs2 = float(units::kMilliGPerG) / units::standardGravity<float>;
        m.xacc = clamp16(sample_.accel[0] * mgPerMs2);
        m.yacc = clamp16(sample_.accel[1] * mgPerMs2);
        m.zacc = clamp16(sample_.accel[2] * mgPerMs2);
        m.xgyro = clamp16(sample_.gyro[0] * 1000.0f);
        m.ygyro = clamp16(sample_.gyro[1] * 1000.0f);
        m.zgyro = clamp16(sample_.gyro[2] * 1000.0f);
        m.xmag = clamp16(sample_.mag[0] * 10.0f);  // 1 uT = 10 mgauss
        m.ymag = clamp16(sample_.mag[1] * 10.0f);
        m.zmag = clamp16(sample_.mag[2] * 10.0f);
        m.temperature = clamp16(sample_.temperatureC * 100.0f);
        return m;
    }

    mavlink::msg::GpsRawInt gpsRawInt(uint64_t nowUs) const {
        const gps::GpsFix& f = gps_.fix();
        mavlink::msg::GpsRawInt m;
        m.timeUsec = nowUs;
        const auto type = gps_.fixTypeAt(nowUs);
        m.fixType = static_cast<uint8_t>(type);
        const bool hasFix = type >= gps::FixType::Fix2D && f.positionValid;
        if (hasFix) {
            m.lat = f.latE7;
            m.lon = f.lonE7;
        }
        m.alt = hasFix && f.altitudeValid ? static_cast<int32_t>(f.altitudeMslM * 1000.0f) : 0;
        m.altEllipsoid = hasFix && f.altitudeValid
                             ? static_cast<int32_t>((f.altitudeMslM + f.geoidSeparationM) * 1000.0f)
                             : 0;
        m.eph = f.hdopValid && hasFix ? saturate16(static_cast<uint32_t>(f.hdop * 100.0f)) : 0xFFFF;
        m.epv = f.vdopValid && hasFix ? saturate16(static_cast<uint32_t>(f.vdop * 100.0f)) : 0xFFFF;
        m.vel = f.speedValid && hasFix ? saturate16(static_cast<uint32_t>(f.speedMps * 100.0f))
                                       : 0xFFFF;
        m.cog = f.courseValid && hasFix
                    ? saturate16(static_cast<uint32_t>(f.courseRad * units::centidegPerRad<float>))
                    : 0xFFFF;
        m.satellitesVisible = f.satellitesUsed;
        return m;
    }

    // The message `msgid` now (MAV_CMD_REQUEST_MESSAGE); false for one we do not send or when
    // it found no room.
    bool send(uint32_t msgid, Priority priority, uint64_t nowUs) {
        using namespace mavlink::msg;
        switch (msgid) {
            case Heartbeat::id:
                return tx_.send(heartbeat(), priority);
            case SysStatus::id:
                return tx_.send(sysStatus(nowUs), priority);
            case Attitude::id:
                return tx_.send(attitude(nowUs), priority);
            case AttitudeQuaternion::id:
                return tx_.send(attitudeQuaternion(nowUs), priority);
            case RawImu::id:
                return tx_.send(rawImu(nowUs), priority);
            case ScaledImu::id:
                return tx_.send(scaledImu(nowUs), priority);
            case GpsRawInt::id:
                return tx_.send(gpsRawInt(nowUs), priority);
            default:
                return false;
        }
    }

    // EKF_INSN, CYC_INSN (the last EKF step and whole cycle), EKF_MAX, CYC_MAX (the largest
    // since the last report, then reset), in counts of the port's cycle counter; CYC_SKIP, the
    // cycles skipped since boot (AppCounters::cyclesSkipped).
    void sendCost(uint64_t nowUs, CycleCost& cost, uint32_t cyclesSkipped) {
        const uint32_t ms = static_cast<uint32_t>(nowUs / 1000);
        sendNamedInt(ms, "EKF_INSN", cost.ekfLast);
        sendNamedInt(ms, "CYC_INSN", cost.cycleLast);
        sendNamedInt(ms, "EKF_MAX", cost.ekfMax);
        sendNamedInt(ms, "CYC_MAX", cost.cycleMax);
        sendNamedInt(ms, "CYC_SKIP", cyclesSkipped);
        cost.ekfMax = 0;
        cost.cycleMax = 0;
    }

    // A NAMED_VALUE_INT as telemetry (dropped when COM2 is full), e.g. a port measurement.
    void sendNamedInt(uint32_t timeBootMs, const char* name, uint32_t value) {
        mavlink::msg::NamedValueInt m;
        m.timeBootMs = timeBootMs;
        m.value = value > 0x7FFFFFFFu ? 0x7FFFFFFF : static_cast<int32_t>(value);
        for (size_t k = 0; k < m.valueName.size() && name[k] != '\0'; ++k) m.valueName[k] = name[k];
        tx_.send(m, Priority::Stream);
    }

  private:
    const AttitudeFilter& filter_;
    const BodySample& sample_;
    const SensorFrontend& sensors_;
    const gps::NmeaParser& gps_;
    const mavlink::Parser& rx_;
    MavlinkTx& tx_;
    const hal::CycleCounter* cycleCounter_;
    uint64_t busyUs_{0};
    uint64_t busyCycles_{0};
    uint64_t loadWindowStartUs_{0};
};

}  // namespace imu::fw::app
