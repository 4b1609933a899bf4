#pragma once
// COMMAND_LONG, each answered by a COMMAND_ACK: MAV_CMD_PREFLIGHT_STORAGE (read, write, reset
// the parameters), MAV_CMD_SET_MESSAGE_INTERVAL (the stream rates, kept in the SR_ parameters)
// and MAV_CMD_REQUEST_MESSAGE (one message now).
#include <cstddef>
#include <cstdint>

#include "app/app_counters.hpp"
#include "app/mavlink_tx.hpp"
#include "app/param_service.hpp"
#include "app/status_text.hpp"
#include "app/telemetry.hpp"
#include "hal/clock.hpp"
#include "protocol/enums.hpp"
#include "protocol/msg_command.hpp"

namespace imu::fw::app {

class CommandService {
  public:
    CommandService(ParamService& params, TelemetryMessages& telemetry, MavlinkTx& tx,
                   const hal::Clock& clock, AppCounters& counters)
        : params_(params), telemetry_(telemetry), tx_(tx), clock_(clock), counters_(counters) {}

    void handle(const mavlink::msg::CommandLong& c, uint8_t fromSys, uint8_t fromComp) {
        using namespace mavlink;
        ++counters_.commands;
        uint8_t result = MAV_RESULT_UNSUPPORTED;
        switch (c.command) {
            case MAV_CMD_PREFLIGHT_STORAGE:
                result = storage(static_cast<int>(c.param1 + 0.5f));
                break;
            case MAV_CMD_SET_MESSAGE_INTERVAL:
                result = setMessageInterval(static_cast<uint32_t>(c.param1), c.param2);
                break;
            case MAV_CMD_REQUEST_MESSAGE:
                ack(c.command, MAV_RESULT_ACCEPTED, fromSys, fromComp);
                if (!telemetry_.send(static_cast<uint32_t>(c.param1), Priority::Reply,
                                     clock_.micros()))
                    sendStatusText(tx_, MAV_SEVERITY_WARNING, "REQUEST_MESSAGE: not available");
                return;
            default:
                break;
        }
        ack(c.command, result, fromSys, fromComp);
    }

  private:
    void ack(uint16_t command, uint8_t result, uint8_t toSys, uint8_t toComp) {
        mavlink::msg::CommandAck m;
        m.command = command;
        m.result = result;
        m.targetSystem = toSys;
        m.targetComponent = toComp;
        tx_.send(m, Priority::Reply);
    }

    uint8_t storage(int action) {
        using namespace mavlink;
        if (action == PREFLIGHT_STORAGE_READ) {
            const bool loaded = params_.load(false);
            params_.apply();
            return loaded ? MAV_RESULT_ACCEPTED : MAV_RESULT_FAILED;
        }
        if (action == PREFLIGHT_STORAGE_WRITE)
            return params_.save() ? MAV_RESULT_ACCEPTED : MAV_RESULT_FAILED;
        if (action == PREFLIGHT_STORAGE_RESET_DEFAULTS) {
            params_.resetDefaults();
            sendStatusText(tx_, MAV_SEVERITY_INFO, "params reset to defaults (not saved)");
            return MAV_RESULT_ACCEPTED;
        }
        return MAV_RESULT_DENIED;
    }

    // The SR_ parameter behind a stream, or -1.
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
            hz = kParamTable[i].defaultValue;
        else
            hz = 1e6f / intervalUs;
        if (i == static_cast<size_t>(Param::SrGps)) hz = hz > 0.0f ? 1.0f : 0.0f;
        if (hz > kParamTable[i].max) hz = kParamTable[i].max;
        return params_.set(i, hz) ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED;
    }

    ParamService& params_;
    TelemetryMessages& telemetry_;
    MavlinkTx& tx_;
    const hal::Clock& clock_;
    AppCounters& counters_;
};

}  // namespace imu::fw::app
