#pragma once
// The IMU firmware: a 100 Hz loop (read the GY-85, run the EKF, send telemetry), MAVLink on COM2
// (telemetry, parameters, commands), NMEA from the GPS on COM1, parameters in non-volatile
// storage. Portable: only HAL interfaces, no heap, no exceptions. This file is the loop and the
// wiring; the services are telemetry.hpp (the messages), param_service.hpp (the parameter set,
// its protocol and storage), command_service.hpp (COMMAND_LONG) and sensor_events.hpp (the
// drivers' events as STATUSTEXT).
//
//   FirmwareApp app(hal);
//   app.boot();
//   for (;;) app.poll();   // as often as possible; the cycle runs when due
#include <cstddef>
#include <cstdint>

#include "app/app_counters.hpp"
#include "app/attitude_filter.hpp"
#include "app/command_service.hpp"
#include "app/mavlink_tx.hpp"
#include "app/param_service.hpp"
#include "app/params.hpp"
#include "app/sensor_events.hpp"
#include "app/sensor_frontend.hpp"
#include "app/status_text.hpp"
#include "app/stream_schedule.hpp"
#include "app/telemetry.hpp"
#include "gps/nmea.hpp"
#include "hal/clock.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/nvm.hpp"
#include "hal/uart.hpp"
#include "protocol/enums.hpp"
#include "protocol/msg_command.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/parser.hpp"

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

inline constexpr const char* kFirmwareBanner = "imu-fw 0.1 GY-85 EKF 100Hz";

class FirmwareApp {
  public:
    static constexpr uint32_t kLoopPeriodUs = 10000;
    static constexpr uint8_t kSysId = 1;
    static constexpr uint8_t kCompId = 1;
    static constexpr uint16_t kParamPayloadVersion = ParamService::kPayloadVersion;
    static constexpr uint64_t kCostReportUs = 1000000;

    explicit FirmwareApp(const FirmwareHal& hal)
        : hal_(hal),
          sensors_(hal.i2c),
          tx_(hal.com2, kSysId, kCompId),
          telemetry_(filter_, sample_, sensors_, gps_, parser_, tx_, hal.cycleCounter),
          params_(filter_, schedule_, tx_, hal.nvm, counters_),
          commands_(params_, telemetry_, tx_, hal.clock, counters_) {}

    void boot() {
        sendStatusText(tx_, mavlink::MAV_SEVERITY_INFO, kFirmwareBanner);
        params_.load(true);
        params_.apply();
        sensors_.init();
        events_.report(sensors_, tx_, hal_.clock.micros(), booted_);
        nextCycleUs_ = hal_.clock.micros();
        telemetry_.startLoadWindow(nextCycleUs_);
        booted_ = true;
    }

    void poll() {
        uint64_t now = hal_.clock.micros();
        pollCom2();
        pollCom1(now);
        if (now >= nextCycleUs_) {
            if (now >= nextCycleUs_ + kLoopPeriodUs) {
                counters_.cyclesSkipped +=
                    static_cast<uint32_t>((now - nextCycleUs_) / kLoopPeriodUs);
                nextCycleUs_ = now;
            }
            runCycle(nextCycleUs_);
            nextCycleUs_ += kLoopPeriodUs;
        }
        tx_.flush();
        params_.serviceList();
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
            telemetry_.addBusyCycles(cost_.cycleLast);
        } else {
            const uint64_t start = hal_.clock.micros();
            readSensors();
            estimate(cycleUs);
            sendTelemetry(cycleUs);
            telemetry_.addBusyUs(hal_.clock.micros() - start);
        }
        ++counters_.cycles;
    }

    // The cycle's three parts (public for the benchmark).
    void readSensors() { sensors_.read(params_.params(), sample_); }
    void estimate(uint64_t cycleUs) { filter_.update(sample_, cycleUs); }
    void sendTelemetry(uint64_t nowUs) {
        events_.report(sensors_, tx_, nowUs, booted_);
        TelemetryMessages& t = telemetry_;
        if (schedule_.due(Stream::Heartbeat, nowUs)) tx_.send(t.heartbeat(), Priority::Stream);
        if (schedule_.due(Stream::SysStatus, nowUs)) tx_.send(t.sysStatus(nowUs), Priority::Stream);
        if (schedule_.due(Stream::AttitudeQuaternion, nowUs))
            tx_.send(t.attitudeQuaternion(nowUs), Priority::Stream);
        if (schedule_.due(Stream::Attitude, nowUs)) tx_.send(t.attitude(nowUs), Priority::Stream);
        if (schedule_.due(Stream::RawImu, nowUs)) tx_.send(t.rawImu(nowUs), Priority::Stream);
        if (schedule_.due(Stream::ScaledImu, nowUs)) tx_.send(t.scaledImu(nowUs), Priority::Stream);
        if (hal_.cycleCounter != nullptr && nowUs >= nextCostReportUs_) {
            nextCostReportUs_ = nowUs + kCostReportUs;
            t.sendCost(nowUs, cost_, counters_.cyclesSkipped);
        }
        if (gpsEpochDone_) {
            gpsEpochDone_ = false;
            if (params_.params().get(Param::SrGps) > 0.0f) {
                tx_.send(t.gpsRawInt(nowUs), Priority::Stream);
                ++counters_.gpsMessages;
            }
        }
    }

    // A NAMED_VALUE_INT as telemetry (dropped when COM2 is full), e.g. a port measurement.
    void sendNamedInt(uint32_t timeBootMs, const char* name, uint32_t value) {
        telemetry_.sendNamedInt(timeBootMs, name, value);
    }
    // A STATUSTEXT from the port (e.g. the cause of the last reset), queued as a reply.
    void report(uint8_t severity, const char* text) { sendStatusText(tx_, severity, text); }

    // --- State for tools, tests and the benchmark ---
    const Parameters& params() const { return params_.params(); }
    const AttitudeFilter& filter() const { return filter_; }
    const BodySample& sample() const { return sample_; }
    const SensorFrontend& sensors() const { return sensors_; }
    const gps::NmeaParser& gps() const { return gps_; }
    const MavlinkTx& tx() const { return tx_; }
    const StreamSchedule& schedule() const { return schedule_; }
    const AppCounters& counters() const { return counters_; }
    const CycleCost& cost() const { return cost_; }
    const mavlink::ParserStats& rxStats() const { return parser_.stats(); }
    TelemetryMessages& telemetry() { return telemetry_; }
    bool booted() const { return booted_; }

    // Feeds MAVLink bytes as if received on COM2 (the benchmark and unit tests).
    void receive(const uint8_t* data, size_t length) {
        for (size_t i = 0; i < length; ++i)
            if (const mavlink::Frame* f = parser_.feed(data[i])) handleFrame(*f);
    }

  private:
    void pollCom2() {
        uint8_t buffer[64];
        for (int round = 0; round < 8; ++round) {
            const size_t n = hal_.com2.read(buffer, sizeof buffer);
            if (n == 0) return;
            counters_.com2Bytes += static_cast<uint32_t>(n);
            receive(buffer, n);
        }
    }

    // A GGA closes the receiver's epoch: GPS_RAW_INT goes out with the next cycle.
    void pollCom1(uint64_t nowUs) {
        uint8_t buffer[64];
        const size_t n = hal_.com1.read(buffer, sizeof buffer);
        counters_.com1Bytes += static_cast<uint32_t>(n);
        for (size_t i = 0; i < n; ++i)
            if (gps_.feed(buffer[i], nowUs) && gps_.lastSentence() == gps::SentenceType::Gga)
                gpsEpochDone_ = true;
    }

    template <typename M>
    bool forUs(const M& m) const {
        return (m.targetSystem == 0 || m.targetSystem == kSysId) &&
               (m.targetComponent == 0 || m.targetComponent == kCompId);
    }

    void handleFrame(const mavlink::Frame& frame) {
        using namespace mavlink::msg;
        if (auto list = frame.as<ParamRequestList>()) {
            if (forUs(*list)) params_.startList();
        } else if (auto read = frame.as<ParamRequestRead>()) {
            if (forUs(*read)) params_.handleRead(*read);
        } else if (auto set = frame.as<ParamSet>()) {
            if (forUs(*set)) params_.handleSet(*set);
        } else if (auto cmd = frame.as<CommandLong>()) {
            if (forUs(*cmd)) commands_.handle(*cmd, frame.sysid, frame.compid);
        }
    }

    FirmwareHal hal_;
    SensorFrontend sensors_;
    AttitudeFilter filter_{};
    BodySample sample_{};
    MavlinkTx tx_;
    StreamSchedule schedule_{};
    mavlink::Parser parser_{};
    gps::NmeaParser gps_{};
    AppCounters counters_{};
    TelemetryMessages telemetry_;
    ParamService params_;
    CommandService commands_;
    SensorEvents events_{};
    uint64_t nextCycleUs_{0};
    CycleCost cost_{};
    uint64_t nextCostReportUs_{0};
    bool gpsEpochDone_{false};
    bool booted_{false};
};

}  // namespace imu::fw::app
