#pragma once
// The IMU firmware: a 100 Hz loop (read the GY-85, run the EKF, send telemetry), MAVLink on COM2
// (telemetry, parameters, commands), NMEA from the GPS on COM1, parameters in non-volatile
// storage. Portable: only HAL interfaces, no heap, no exceptions.
//
//   FirmwareApp app(hal);
//   app.boot();
//   for (;;) app.poll();   // as often as possible; the cycle runs when due
#include <cstddef>
#include <cstdint>

#include "app/attitude_filter.hpp"
#include "app/mavlink_tx.hpp"
#include "app/params.hpp"
#include "app/sensor_frontend.hpp"
#include "app/stream_schedule.hpp"
#include "app/text_format.hpp"
#include "gps/nmea.hpp"
#include "hal/clock.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/nvm.hpp"
#include "hal/uart.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "protocol/enums.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_command.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"
#include "protocol/parser.hpp"
#include "storage/param_storage.hpp"

namespace imu::fw::app {

struct FirmwareHal {
    hal::I2cBus& i2c;
    hal::Uart& com1;  // GPS, NMEA 9600 baud
    hal::Uart& com2;  // MAVLink, 921600 baud
    const hal::Clock& clock;
    hal::Nvm& nvm;
    // Optional: with it the cycle's cost is measured in target cycles, SYS_STATUS.load is the
    // share of targetHz(), and NAMED_VALUE_INT EKF_INSN / CYC_INSN (last EKF step, last whole
    // cycle) and EKF_MAX / CYC_MAX (largest in the last second) go out once a second.
    const hal::CycleCounter* cycleCounter = nullptr;
};

// The cost of the last cycles in counts of hal::CycleCounter.
struct CycleCost {
    uint32_t ekfLast{0};
    uint32_t cycleLast{0};
    uint32_t ekfMax{0};    // since the last report
    uint32_t cycleMax{0};  // since the last report
};

struct AppCounters {
    uint32_t cycles{0};
    uint32_t overruns{0};  // cycles started more than one period late
    uint32_t paramSets{0};
    uint32_t paramRejected{0};
    uint32_t unknownParams{0};
    uint32_t commands{0};
    uint32_t gpsMessages{0};
    uint32_t com2Bytes{0};
    uint32_t com1Bytes{0};
};

inline constexpr const char* kFirmwareBanner = "imu-fw 0.1 GY-85 EKF 100Hz";

class FirmwareApp {
  public:
    static constexpr uint32_t kLoopPeriodUs = 10000;
    static constexpr uint8_t kSysId = 1;
    static constexpr uint8_t kCompId = 1;
    static constexpr uint16_t kParamPayloadVersion = 1;
    static constexpr uint64_t kFaultRepeatUs = 5000000;
    static constexpr uint64_t kCostReportUs = 1000000;

    explicit FirmwareApp(const FirmwareHal& hal)
        : hal_(hal),
          sensors_(hal.i2c),
          tx_(hal.com2, kSysId, kCompId),
          storage_(hal.nvm, kParamPayloadVersion) {}

    void boot() {
        statusText(mavlink::MAV_SEVERITY_INFO, kFirmwareBanner);
        loadParams(true);
        applyParams();
        sensors_.init();
        reportSensorEvents(hal_.clock.micros());
        nextCycleUs_ = hal_.clock.micros();
        loadWindowStartUs_ = nextCycleUs_;
        booted_ = true;
    }

    void poll() {
        uint64_t now = hal_.clock.micros();
        pollCom2();
        pollCom1(now);
        if (now >= nextCycleUs_) {
            if (now >= nextCycleUs_ + kLoopPeriodUs) {
                ++counters_.overruns;
                nextCycleUs_ = now;
            }
            runCycle(nextCycleUs_);
            nextCycleUs_ += kLoopPeriodUs;
        }
        tx_.flush();
        serviceParamList();
    }

    // One 100 Hz cycle at `cycleUs` (its scheduled start).
    void runCycle(uint64_t cycleUs) {
        const hal::CycleCounter* counter = hal_.cycleCounter;
        if (counter != nullptr) {
            const uint32_t c0 = counter->cycles();
            readSensors();
            const uint32_t e0 = counter->cycles();
            estimate(cycleUs);
            const uint32_t e1 = counter->cycles();
            sendTelemetry(cycleUs);
            const uint32_t c1 = counter->cycles();
            cost_.ekfLast = e1 - e0;
            cost_.cycleLast = c1 - c0;
            if (cost_.ekfLast > cost_.ekfMax) cost_.ekfMax = cost_.ekfLast;
            if (cost_.cycleLast > cost_.cycleMax) cost_.cycleMax = cost_.cycleLast;
            busyCycles_ += cost_.cycleLast;
        } else {
            const uint64_t start = hal_.clock.micros();
            readSensors();
            estimate(cycleUs);
            sendTelemetry(cycleUs);
            busyUs_ += hal_.clock.micros() - start;
        }
        ++counters_.cycles;
    }

    // The cycle's three parts (public for the benchmark).
    void readSensors() { sensors_.read(params_, sample_); }
    void estimate(uint64_t cycleUs) { filter_.update(sample_, cycleUs); }
    void sendTelemetry(uint64_t nowUs) {
        reportSensorEvents(nowUs);
        if (schedule_.due(Stream::Heartbeat, nowUs)) tx_.send(heartbeat(), Priority::Stream);
        if (schedule_.due(Stream::SysStatus, nowUs)) tx_.send(sysStatus(nowUs), Priority::Stream);
        if (schedule_.due(Stream::AttitudeQuaternion, nowUs))
            tx_.send(attitudeQuaternion(nowUs), Priority::Stream);
        if (schedule_.due(Stream::Attitude, nowUs)) tx_.send(attitude(nowUs), Priority::Stream);
        if (schedule_.due(Stream::RawImu, nowUs)) tx_.send(rawImu(nowUs), Priority::Stream);
        if (schedule_.due(Stream::ScaledImu, nowUs)) tx_.send(scaledImu(nowUs), Priority::Stream);
        if (hal_.cycleCounter != nullptr && nowUs >= nextCostReportUs_) {
            nextCostReportUs_ = nowUs + kCostReportUs;
            sendCost(nowUs);
        }
        if (gpsEpochDone_) {
            gpsEpochDone_ = false;
            if (params_.get(Param::SrGps) > 0.0f) {
                tx_.send(gpsRawInt(nowUs), Priority::Stream);
                ++counters_.gpsMessages;
            }
        }
    }

    // --- Messages from the current state ---
    mavlink::msg::Heartbeat heartbeat() const {
        mavlink::msg::Heartbeat m;
        m.type = mavlink::MAV_TYPE_ONBOARD_CONTROLLER;
        m.autopilot = mavlink::MAV_AUTOPILOT_INVALID;
        m.systemStatus =
            filter_.initialised() ? mavlink::MAV_STATE_ACTIVE : mavlink::MAV_STATE_STANDBY;
        return m;
    }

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
        if (hal_.cycleCounter != nullptr) {
            // Per mille of the target's cycles in the window: busy / (window_s * targetHz).
            const uint64_t available = window * hal_.cycleCounter->targetHz() / 1000000u;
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
        m.errorsComm = saturate16(parser_.stats().badChecksums);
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

    // EKF_INSN, CYC_INSN (the last EKF step and whole cycle), EKF_MAX, CYC_MAX (the largest since
    // the last report), in counts of the port's cycle counter.
    void sendCost(uint64_t nowUs) {
        const uint32_t ms = static_cast<uint32_t>(nowUs / 1000);
        sendNamedInt(ms, "EKF_INSN", cost_.ekfLast);
        sendNamedInt(ms, "CYC_INSN", cost_.cycleLast);
        sendNamedInt(ms, "EKF_MAX", cost_.ekfMax);
        sendNamedInt(ms, "CYC_MAX", cost_.cycleMax);
        cost_.ekfMax = 0;
        cost_.cycleMax = 0;
    }

    // A NAMED_VALUE_INT as telemetry (dropped when COM2 is full), e.g. a port measurement.
    void sendNamedInt(uint32_t timeBootMs, const char* name, uint32_t value) {
        mavlink::msg::NamedValueInt m;
        m.timeBootMs = timeBootMs;
        m.value = value > 0x7FFFFFFFu ? 0x7FFFFFFF : static_cast<int32_t>(value);
        for (size_t k = 0; k < m.valueName.size() && name[k] != '\0'; ++k) m.valueName[k] = name[k];
        tx_.send(m, Priority::Stream);
    }

    // A STATUSTEXT from the port (e.g. the cause of the last reset), queued as a reply.
    void report(uint8_t severity, const char* text) { statusText(severity, text); }

    // --- State for tools, tests and the benchmark ---
    const Parameters& params() const { return params_; }
    const AttitudeFilter& filter() const { return filter_; }
    const BodySample& sample() const { return sample_; }
    const SensorFrontend& sensors() const { return sensors_; }
    const gps::NmeaParser& gps() const { return gps_; }
    const MavlinkTx& tx() const { return tx_; }
    const StreamSchedule& schedule() const { return schedule_; }
    const AppCounters& counters() const { return counters_; }
    const CycleCost& cost() const { return cost_; }
    const mavlink::ParserStats& rxStats() const { return parser_.stats(); }
    bool booted() const { return booted_; }

    // Feeds MAVLink bytes as if received on COM2 (the benchmark and unit tests).
    void receive(const uint8_t* data, size_t length) {
        for (size_t i = 0; i < length; ++i)
            if (const mavlink::Frame* f = parser_.feed(data[i])) handleFrame(*f);
    }

  private:
    static uint16_t saturate16(uint32_t v) { return v > 0xFFFF ? 0xFFFF : uint16_t(v); }
    static int16_t clamp16(float v) {
        if (!(v == v)) return 0;
        if (v > 32767.0f) return 32767;
        if (v < -32768.0f) return -32768;
        return static_cast<int16_t>(v < 0 ? v - 0.5f : v + 0.5f);
    }

    // --- Inputs ---
    void pollCom2() {
        uint8_t buffer[64];
        for (int round = 0; round < 8; ++round) {
            const size_t n = hal_.com2.read(buffer, sizeof buffer);
            if (n == 0) return;
            counters_.com2Bytes += static_cast<uint32_t>(n);
            receive(buffer, n);
        }
    }

    void pollCom1(uint64_t nowUs) {
        uint8_t buffer[64];
        const size_t n = hal_.com1.read(buffer, sizeof buffer);
        counters_.com1Bytes += static_cast<uint32_t>(n);
        for (size_t i = 0; i < n; ++i) {
            const uint8_t b = buffer[i];
            // The sentence type (3 letters after the 2-letter talker): GGA closes an epoch.
            if (b == '$') {
                typeLength_ = 0;
            } else if (typeLength_ < 5) {
                sentenceType_[typeLength_++] = static_cast<char>(b);
            }
            if (gps_.feed(b, nowUs) && typeLength_ == 5 && sentenceType_[2] == 'G' &&
                sentenceType_[3] == 'G' && sentenceType_[4] == 'A')
                gpsEpochDone_ = true;
        }
    }

    template <typename M>
    bool forUs(const M& m) const {
        return (m.targetSystem == 0 || m.targetSystem == kSysId) &&
               (m.targetComponent == 0 || m.targetComponent == kCompId);
    }

    void handleFrame(const mavlink::Frame& frame) {
        using namespace mavlink::msg;
        if (auto list = frame.as<ParamRequestList>()) {
            if (forUs(*list)) listCursor_ = 0;
        } else if (auto read = frame.as<ParamRequestRead>()) {
            if (forUs(*read)) handleParamRead(*read);
        } else if (auto set = frame.as<ParamSet>()) {
            if (forUs(*set)) handleParamSet(*set);
        } else if (auto cmd = frame.as<CommandLong>()) {
            if (forUs(*cmd)) handleCommand(*cmd, frame.sysid, frame.compid);
        }
    }

    // --- Parameters ---
    void sendParamValue(size_t index) {
        mavlink::msg::ParamValue m;
        m.paramValue = params_.at(index);
        m.paramCount = static_cast<uint16_t>(kParamCount);
        m.paramIndex = static_cast<uint16_t>(index);
        const char* name = Parameters::name(index);
        for (size_t k = 0; k < kParamIdLength && name[k] != '\0'; ++k) m.paramId[k] = name[k];
        m.paramType = mavlink::MAV_PARAM_TYPE_REAL32;
        tx_.send(m, Priority::Reply);
    }

    void serviceParamList() {
        while (listCursor_ < kParamCount && tx_.replyRoom(40)) sendParamValue(listCursor_++);
    }

    void handleParamRead(const mavlink::msg::ParamRequestRead& m) {
        int index = m.paramIndex;
        if (index < 0) index = Parameters::find(m.paramId.data());
        if (index < 0 || static_cast<size_t>(index) >= kParamCount) {
            ++counters_.unknownParams;
            FixedText<50> t;
            t.append("unknown param ").append(idText(m.paramId).c_str());
            statusText(mavlink::MAV_SEVERITY_WARNING, t.c_str());
            return;
        }
        sendParamValue(static_cast<size_t>(index));
    }

    void handleParamSet(const mavlink::msg::ParamSet& m) {
        const int index = Parameters::find(m.paramId.data());
        if (index < 0) {
            ++counters_.unknownParams;
            FixedText<50> t;
            t.append("unknown param ").append(idText(m.paramId).c_str());
            statusText(mavlink::MAV_SEVERITY_WARNING, t.c_str());
            return;
        }
        const size_t i = static_cast<size_t>(index);
        if (params_.set(i, m.paramValue) != SetResult::Ok) {
            ++counters_.paramRejected;
            FixedText<50> t;
            t.append(Parameters::name(i)).append(" ");
            appendFloat(t, m.paramValue).append(" rejected: ");
            appendFloat(t, kParamInfo[i].min, 4).append("..");
            appendFloat(t, kParamInfo[i].max, 4);
            statusText(mavlink::MAV_SEVERITY_WARNING, t.c_str());
        } else {
            ++counters_.paramSets;
            applyParams();
        }
        sendParamValue(i);
    }

    static FixedText<16> idText(const std::array<char, 16>& id) {
        FixedText<16> t;
        for (size_t k = 0; k < 16 && id[k] != '\0'; ++k) t.appendChar(id[k] >= 0x20 ? id[k] : '?');
        return t;
    }

    void applyParams() {
        filter_.configure(params_);
        schedule_.setRate(Stream::Heartbeat, 1.0f);
        schedule_.setRate(Stream::SysStatus, params_.get(Param::SrSysStat));
        schedule_.setRate(Stream::Attitude, params_.get(Param::SrAtt));
        schedule_.setRate(Stream::AttitudeQuaternion, params_.get(Param::SrAttQ));
        schedule_.setRate(Stream::RawImu, params_.get(Param::SrRawImu));
        schedule_.setRate(Stream::ScaledImu, params_.get(Param::SrScaledImu));
    }

    bool loadParams(bool atBoot) {
        uint8_t blob[Parameters::kBlobCapacity + 64];
        const storage::LoadResult r = storage_.load(blob, sizeof blob);
        FixedText<50> t;
        if (r.status != storage::StorageStatus::Ok) {
            if (atBoot) params_.resetDefaults();
            t.append("params: ").append(storage::describe(r.status));
            t.append(atBoot ? ", defaults" : ", unchanged");
            statusText(r.status == storage::StorageStatus::NoValidCopy
                           ? mavlink::MAV_SEVERITY_NOTICE
                           : mavlink::MAV_SEVERITY_ERROR,
                       t.c_str());
            return false;
        }
        const ParamLoadReport report = params_.deserialize(blob, r.length);
        if (report.malformed) {
            params_.resetDefaults();
            statusText(mavlink::MAV_SEVERITY_ERROR, "params: stored set malformed, defaults");
            return false;
        }
        t.append("params loaded: ").appendUnsigned(report.applied).append(" set");
        if (report.outOfRange > 0)
            t.append(", ").appendUnsigned(report.outOfRange).append(" out of range");
        statusText(
            report.outOfRange > 0 ? mavlink::MAV_SEVERITY_WARNING : mavlink::MAV_SEVERITY_INFO,
            t.c_str());
        return true;
    }

    bool saveParams() {
        uint8_t blob[Parameters::kBlobCapacity];
        const size_t n = params_.serialize(blob, sizeof blob);
        const storage::StorageStatus s = storage_.save(blob, n);
        FixedText<50> t;
        t.append("params save: ").append(storage::describe(s));
        statusText(s == storage::StorageStatus::Ok ? mavlink::MAV_SEVERITY_INFO
                                                   : mavlink::MAV_SEVERITY_ERROR,
                   t.c_str());
        return s == storage::StorageStatus::Ok;
    }

    // --- Commands ---
    void ack(uint16_t command, uint8_t result, uint8_t toSys, uint8_t toComp) {
        mavlink::msg::CommandAck m;
        m.command = command;
        m.result = result;
        m.targetSystem = toSys;
        m.targetComponent = toComp;
        tx_.send(m, Priority::Reply);
    }

    void handleCommand(const mavlink::msg::CommandLong& c, uint8_t fromSys, uint8_t fromComp) {
        using namespace mavlink;
        ++counters_.commands;
        uint8_t result = MAV_RESULT_UNSUPPORTED;
        switch (c.command) {
            case MAV_CMD_PREFLIGHT_STORAGE: {
                const int action = static_cast<int>(c.param1 + 0.5f);
                if (action == PREFLIGHT_STORAGE_READ) {
                    result = loadParams(false) ? MAV_RESULT_ACCEPTED : MAV_RESULT_FAILED;
                    applyParams();
                } else if (action == PREFLIGHT_STORAGE_WRITE) {
                    result = saveParams() ? MAV_RESULT_ACCEPTED : MAV_RESULT_FAILED;
                } else if (action == PREFLIGHT_STORAGE_RESET_DEFAULTS) {
                    params_.resetDefaults();
                    applyParams();
                    statusText(MAV_SEVERITY_INFO, "params reset to defaults (not saved)");
                    result = MAV_RESULT_ACCEPTED;
                } else {
                    result = MAV_RESULT_DENIED;
                }
                break;
            }
            case MAV_CMD_SET_MESSAGE_INTERVAL:
                result = setMessageInterval(static_cast<uint32_t>(c.param1), c.param2);
                break;
            case MAV_CMD_REQUEST_MESSAGE:
                ack(c.command, MAV_RESULT_ACCEPTED, fromSys, fromComp);
                if (!sendRequested(static_cast<uint32_t>(c.param1)))
                    statusText(MAV_SEVERITY_WARNING, "REQUEST_MESSAGE: not available");
                return;
            default:
                break;
        }
        ack(c.command, result, fromSys, fromComp);
    }

    static int streamParam(uint32_t msgid) {
        switch (msgid) {
            case mavlink::msg::Attitude::id:
                return static_cast<int>(Param::SrAtt);
            case mavlink::msg::AttitudeQuaternion::id:
                return static_cast<int>(Param::SrAttQ);
            case mavlink::msg::RawImu::id:
                return static_cast<int>(Param::SrRawImu);
            case mavlink::msg::ScaledImu::id:
                return static_cast<int>(Param::SrScaledImu);
            case mavlink::msg::SysStatus::id:
                return static_cast<int>(Param::SrSysStat);
            case mavlink::msg::GpsRawInt::id:
                return static_cast<int>(Param::SrGps);
            default:
                return -1;
        }
    }

    // The rate lives in the SR_ parameter, so it shows in the parameter list and can be saved.
    uint8_t setMessageInterval(uint32_t msgid, float intervalUs) {
        using namespace mavlink;
        if (msgid == msg::Heartbeat::id)
            return (intervalUs == 0.0f || intervalUs == 1e6f) ? MAV_RESULT_ACCEPTED
                                                              : MAV_RESULT_DENIED;
        const int index = streamParam(msgid);
        if (index < 0) return MAV_RESULT_UNSUPPORTED;
        const size_t i = static_cast<size_t>(index);
        float hz;
        if (intervalUs < 0.0f)
            hz = 0.0f;
        else if (intervalUs == 0.0f)
            hz = kParamInfo[i].defaultValue;
        else
            hz = 1e6f / intervalUs;
        if (i == static_cast<size_t>(Param::SrGps)) hz = hz > 0.0f ? 1.0f : 0.0f;
        if (hz > kParamInfo[i].max) hz = kParamInfo[i].max;
        if (params_.set(i, hz) != SetResult::Ok) return MAV_RESULT_DENIED;
        applyParams();
        return MAV_RESULT_ACCEPTED;
    }

    bool sendRequested(uint32_t msgid) {
        using namespace mavlink::msg;
        const uint64_t now = hal_.clock.micros();
        switch (msgid) {
            case Heartbeat::id:
                return tx_.send(heartbeat(), Priority::Reply);
            case SysStatus::id:
                return tx_.send(sysStatus(now), Priority::Reply);
            case Attitude::id:
                return tx_.send(attitude(now), Priority::Reply);
            case AttitudeQuaternion::id:
                return tx_.send(attitudeQuaternion(now), Priority::Reply);
            case RawImu::id:
                return tx_.send(rawImu(now), Priority::Reply);
            case ScaledImu::id:
                return tx_.send(scaledImu(now), Priority::Reply);
            case GpsRawInt::id:
                return tx_.send(gpsRawInt(now), Priority::Reply);
            default:
                return false;
        }
    }

    // --- Events ---
    void statusText(uint8_t severity, const char* text) {
        mavlink::msg::Statustext m;
        m.severity = severity;
        for (size_t k = 0; k < m.text.size() && text[k] != '\0'; ++k) m.text[k] = text[k];
        tx_.send(m, Priority::Reply);
    }

    // New driver messages once; while a sensor is not healthy its message every 5 s, so a
    // ground station that connects later still learns about it.
    void reportSensorEvents(uint64_t nowUs) {
        const drivers::SensorHealth* health[3] = {&sensors_.gyroHealth(), &sensors_.accelHealth(),
                                                  &sensors_.magHealth()};
        for (int i = 0; i < 3; ++i) {
            const drivers::SensorHealth& h = *health[i];
            const bool fresh = h.messageSequence != reportedSequence_[i];
            const bool repeat = !h.healthy && booted_ && h.messageSequence != 0 &&
                                nowUs - lastReportUs_[i] >= kFaultRepeatUs;
            if (!fresh && !repeat) continue;
            reportedSequence_[i] = h.messageSequence;
            lastReportUs_[i] = nowUs;
            if (h.messageSequence == 0) continue;
            statusText(h.configured && (fresh ? !endsWithFailure(h) : false)
                           ? mavlink::MAV_SEVERITY_INFO
                           : mavlink::MAV_SEVERITY_WARNING,
                       h.message.c_str());
        }
    }

    // "... ok" and "... recovered" are good news; everything else the drivers post is a fault.
    static bool endsWithFailure(const drivers::SensorHealth& h) {
        const char* s = h.message.c_str();
        const size_t n = h.message.size();
        auto endsWith = [&](const char* suffix, size_t k) {
            if (n < k) return false;
            for (size_t i = 0; i < k; ++i)
                if (s[n - k + i] != suffix[i]) return false;
            return true;
        };
        return !(endsWith(" ok", 3) || endsWith(" recovered", 10));
    }

    FirmwareHal hal_;
    Parameters params_{};
    SensorFrontend sensors_;
    AttitudeFilter filter_{};
    BodySample sample_{};
    MavlinkTx tx_;
    StreamSchedule schedule_{};
    storage::ParamStorage storage_;
    mavlink::Parser parser_{};
    gps::NmeaParser gps_{};
    AppCounters counters_{};
    uint64_t nextCycleUs_{0};
    uint64_t busyUs_{0};
    uint64_t busyCycles_{0};
    CycleCost cost_{};
    uint64_t nextCostReportUs_{0};
    uint64_t loadWindowStartUs_{0};
    size_t listCursor_{kParamCount};
    char sentenceType_[5]{};
    uint8_t typeLength_{5};
    bool gpsEpochDone_{false};
    bool booted_{false};
    uint32_t reportedSequence_[3]{};
    uint64_t lastReportUs_[3]{};
};

}  // namespace imu::fw::app
