#include "vehicle/mavlink_calibration_transport.hpp"

#include "protocol/msg_command.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/text.hpp"

namespace imu::vehicle {

namespace msg = mavlink::msg;

void MavlinkCalibrationTransport::sendParamRead(const std::string& name) {
    msg::ParamRequestRead m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.paramIndex = -1;
    m.paramId = mavlink::makeText<16>(name);
    source_.send(m);
}

void MavlinkCalibrationTransport::sendParamSet(const std::string& name, float value) {
    msg::ParamSet m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.paramId = mavlink::makeText<16>(name);
    m.paramValue = value;
    m.paramType = mavlink::MAV_PARAM_TYPE_REAL32;
    source_.send(m);
}

void MavlinkCalibrationTransport::sendStorageWrite() {
    msg::CommandLong m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.command = mavlink::MAV_CMD_PREFLIGHT_STORAGE;
    m.param1 = 1;
    source_.send(m);
}

void WritebackFeed::skipCurrent(const VehicleSnapshot& s) {
    for (const auto& [name, entry] : s.parameters) seenParamAt_[name] = entry.updatedAt;
    seenAckAt_ = s.commandAck.updatedAt;
}

void WritebackFeed::feed(const VehicleSnapshot& s, CalibrationWriteback& writeback) {
    for (const char* name : kMagCalParamNames) {
        const auto it = s.parameters.find(name);
        if (it == s.parameters.end()) continue;
        double& seen = seenParamAt_[name];
        if (it->second.updatedAt > seen) {
            seen = it->second.updatedAt;
            writeback.onParamValue(
                {name, it->second.value, it->second.type, s.parameterCount, it->second.index},
                it->second.updatedAt);
        }
    }
    if (s.commandAck.updatedAt > seenAckAt_) {
        seenAckAt_ = s.commandAck.updatedAt;
        writeback.onCommandAck(s.commandAck.value, s.commandAck.updatedAt);
    }
}

}  // namespace imu::vehicle
