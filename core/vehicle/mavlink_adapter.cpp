#include "vehicle/mavlink_adapter.hpp"

#include <array>
#include <cmath>

#include "math/units.hpp"
#include "protocol/inspect.hpp"
#include "protocol/registry.hpp"
#include "protocol/text.hpp"

namespace imu::vehicle {
namespace {

constexpr uint8_t kMavTypeGcs = 6;
constexpr uint16_t kUnknown16 = 0xFFFF;

}  // namespace

HeartbeatInput toInput(const mavlink::msg::Heartbeat& m) {
    return {m.type, m.autopilot, m.baseMode, m.systemStatus, m.customMode};
}

SysStatusInput toInput(const mavlink::msg::SysStatus& m) {
    return {m.onboardControlSensorsPresent, m.onboardControlSensorsEnabled,
            m.onboardControlSensorsHealth, m.load / 1000.0};  // load is in d% (0.1 %)
}

AttitudeInput toInput(const mavlink::msg::Attitude& m) {
    AttitudeInput a;
    a.timeBootS = m.timeBootMs * 1e-3;
    a.q = quat::fromEuler<double>(m.roll, m.pitch, m.yaw);
    a.bodyRate = Vec3(m.rollspeed, m.pitchspeed, m.yawspeed);
    return a;
}

AttitudeInput toInput(const mavlink::msg::AttitudeQuaternion& m) {
    AttitudeInput a;
    a.timeBootS = m.timeBootMs * 1e-3;
    a.q = Quat(m.q1, m.q2, m.q3, m.q4);  // q1 = w: the project's [w x y z]
    a.bodyRate = Vec3(m.rollspeed, m.pitchspeed, m.yawspeed);
    return a;
}

ScaledImuInput toInput(const mavlink::msg::ScaledImu& m) {
    ScaledImuInput s;
    s.timeBootS = m.timeBootMs * 1e-3;
    s.accel = Vec3(m.xacc, m.yacc, m.zacc) * units::kMetresPerSecond2PerMilliG;
    s.gyro = Vec3(m.xgyro, m.ygyro, m.zgyro) * 1e-3;                               // mrad/s
    s.mag = Vec3(m.xmag, m.ymag, m.zmag) * (1 / units::kMilliGaussPerMicroTesla);  // mgauss
    return s;
}

RawImuInput toInput(const mavlink::msg::RawImu& m) {
    RawImuInput r;
    r.timeS = m.timeUsec * 1e-6;
    r.accel = {m.xacc, m.yacc, m.zacc};
    r.gyro = {m.xgyro, m.ygyro, m.zgyro};
    r.mag = {m.xmag, m.ymag, m.zmag};
    return r;
}

GpsInput toInput(const mavlink::msg::GpsRawInt& m) {
    GpsInput g;
    g.timeS = m.timeUsec * 1e-6;
    g.fixType = m.fixType;
    g.satellites = m.satellitesVisible == 255 ? 0 : m.satellitesVisible;
    g.hdop = m.eph == kUnknown16 ? -1.0 : m.eph / 100.0;
    g.latDeg = m.lat * 1e-7;
    g.lonDeg = m.lon * 1e-7;
    g.altM = m.alt * 1e-3;
    g.speedMps = m.vel == kUnknown16 ? 0.0 : m.vel / 100.0;
    g.courseRad = m.cog == kUnknown16 ? 0.0 : units::degToRad(m.cog / 100.0);
    return g;
}

StatusTextInput toInput(const mavlink::msg::Statustext& m) {
    return {m.severity, std::string(mavlink::textOf(m.text))};
}

ParamValueInput toInput(const mavlink::msg::ParamValue& m) {
    ParamValueInput p;
    p.name = std::string(mavlink::textOf(m.paramId));
    p.value = m.paramValue;
    p.type = m.paramType;
    p.count = m.paramCount;
    p.index = m.paramIndex;
    return p;
}

CommandAckInput toInput(const mavlink::msg::CommandAck& m) {
    return {m.command, m.result, m.progress};
}

void MavlinkAdapter::reset() {
    lastQuaternionAt_ = -1e9;
    vehicleSysid_ = vehicleCompid_ = 0;
}

void MavlinkAdapter::recordFields(const mavlink::Frame& frame, double now) {
    // Field names are string literals of the message definitions: they outlive the stats.
    std::array<MessageField, 48> fields;
    std::size_t n = 0;
    const bool known = mavlink::visitFrameFields(frame, [&](const mavlink::FieldValue& v) {
        if (v.isText || n == fields.size()) return;
        fields[n++] = {v.name.data(), v.number};
    });
    if (!known) return;
    vehicle_.messages().record(frame.msgid, mavlink::messageName(frame.msgid).data(), now,
                               fields.data(), n);
}

bool MavlinkAdapter::ingest(const mavlink::Frame& frame, double now) {
    using namespace mavlink::msg;
    if (!frame.verified()) return false;
    ++counters_.frames;
    recordFields(frame, now);

    if (auto hb = frame.as<Heartbeat>(); hb && vehicleSysid_ == 0 && hb->type != kMavTypeGcs) {
        vehicleSysid_ = frame.sysid;
        vehicleCompid_ = frame.compid;
    }
    if (vehicleSysid_ != 0 && frame.sysid != vehicleSysid_) {
        ++counters_.fromOthers;
        return false;
    }

    bool used = true;
    if (auto m = frame.as<AttitudeQuaternion>()) {
        lastQuaternionAt_ = now;
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<Attitude>()) {
        used = now - lastQuaternionAt_ > quaternionHoldS_;
        if (used) vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<ScaledImu>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<RawImu>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<GpsRawInt>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<Heartbeat>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<SysStatus>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<Statustext>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<ParamValue>()) {
        vehicle_.ingest(toInput(*m), now);
    } else if (auto m = frame.as<CommandAck>()) {
        vehicle_.ingest(toInput(*m), now);
    } else {
        used = false;
    }
    if (used) ++counters_.ingested;
    return used;
}

}  // namespace imu::vehicle
