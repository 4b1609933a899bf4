#include "log/synthetic_tlog.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "log/tlog_format.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"
#include "sensors/gy85.hpp"

namespace imu::log {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::int16_t count(double v) {
    return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0)));
}
}  // namespace

quat::Quat<double> syntheticAttitude(const SyntheticTlogOptions& o, double t) {
    const double yaw = std::remainder(units::degToRad(o.yawRateDegS) * t, 2 * kPi);
    return quat::Quat<double>(std::cos(yaw / 2), 0, 0, std::sin(yaw / 2));
}

SyntheticTlogCounts generateSyntheticTlog(const SyntheticTlogOptions& o, const RecordSink& sink) {
    SyntheticTlogCounts counts;
    mavlink::Encoder encoder(1, 1);
    std::uint8_t frame[mavlink::kMaxFrameLength];
    std::uint64_t timeUs = o.startUs;
    auto emit = [&](const auto& msg) {
        using M = std::decay_t<decltype(msg)>;
        const std::size_t n = encoder.encode(msg, frame);
        sink(timeUs, {frame, n});
        ++counts.framesById[M::id];
        ++counts.records;
        counts.bytes += kTimestampLength + n;
        timeUs += 20;  // the frames of one cycle arrive one after the other
    };
    if (o.includeParameters) {
        const char* names[] = {"MAG_SX", "MAG_SY", "MAG_SZ", "MAG_BX", "MAG_BY", "MAG_BZ"};
        for (int i = 0; i < 6; ++i) {
            mavlink::msg::ParamValue pv;
            pv.paramValue = i < 3 ? 1.0f : 0.0f;
            pv.paramCount = 6;
            pv.paramIndex = static_cast<std::uint16_t>(i);
            for (std::size_t c = 0; names[i][c] != '\0'; ++c) pv.paramId[c] = names[i][c];
            pv.paramType = 9;  // MAV_PARAM_TYPE_REAL32
            emit(pv);
        }
    }
    const long cycles = std::lround(o.seconds * 100.0);
    const double rate = units::degToRad(o.yawRateDegS);
    for (long k = 0; k < cycles; ++k) {
        const double t = double(k) * 0.01;
        const std::uint64_t bootUs = static_cast<std::uint64_t>(k) * 10000 + 1'000'000;
        timeUs = o.startUs + static_cast<std::uint64_t>(k) * 10000 + 1000;
        const auto q = syntheticAttitude(o, t);
        if (k % 100 == 0) {
            mavlink::msg::Heartbeat hb;
            hb.type = 18;         // MAV_TYPE_ONBOARD_CONTROLLER
            hb.autopilot = 8;     // MAV_AUTOPILOT_INVALID
            hb.systemStatus = 4;  // MAV_STATE_ACTIVE
            hb.mavlinkVersion = 3;
            emit(hb);
            mavlink::msg::SysStatus ss;
            ss.load = 120;
            ss.batteryRemaining = -1;
            emit(ss);
        }
        mavlink::msg::AttitudeQuaternion aq;
        aq.timeBootMs = static_cast<std::uint32_t>(bootUs / 1000);
        aq.q1 = float(q[0]);
        aq.q2 = float(q[1]);
        aq.q3 = float(q[2]);
        aq.q4 = float(q[3]);
        aq.yawspeed = float(rate);
        emit(aq);
        const auto e = quat::toEuler(q);
        mavlink::msg::Attitude at;
        at.timeBootMs = aq.timeBootMs;
        at.roll = float(e.roll);
        at.pitch = float(e.pitch);
        at.yaw = float(e.yaw);
        at.yawspeed = float(rate);
        emit(at);
        const quat::Vec3<double> magBody = quat::rotateEarthToBody(q, o.fieldNedUt);
        mavlink::msg::RawImu raw;
        raw.timeUsec = bootUs;
        raw.xacc = 0;
        raw.yacc = 0;
        raw.zacc = count(-gy85::adxl345::kLsbPerG);
        raw.zgyro = count(rate / units::kRadPerDeg * gy85::itg3205::kLsbPerDegPerSecond);
        raw.xmag = count(magBody[0] * gy85::hmc5883l::kLsbPerMicroTesla);
        raw.ymag = count(magBody[1] * gy85::hmc5883l::kLsbPerMicroTesla);
        raw.zmag = count(magBody[2] * gy85::hmc5883l::kLsbPerMicroTesla);
        raw.temperature = 2500;
        emit(raw);
        mavlink::msg::ScaledImu si;
        si.timeBootMs = aq.timeBootMs;
        si.zacc = -1000;
        si.zgyro = count(rate * 1000);
        si.xmag = count(magBody[0] * units::kMilliGaussPerMicroTesla);
        si.ymag = count(magBody[1] * units::kMilliGaussPerMicroTesla);
        si.zmag = count(magBody[2] * units::kMilliGaussPerMicroTesla);
        si.temperature = 2500;
        emit(si);
        if (k % 20 == 0) {
            mavlink::msg::GpsRawInt gps;
            gps.timeUsec = bootUs;
            const double east = 5.0 * t;  // m
            gps.lat = static_cast<std::int32_t>(std::lround(o.latDeg * 1e7));
            gps.lon = static_cast<std::int32_t>(
                std::lround((o.lonDeg + east / (6378137.0 * std::cos(units::degToRad(o.latDeg))) /
                                            units::kRadPerDeg) *
                            1e7));
            gps.alt = 12345;
            gps.eph = 120;
            gps.epv = 180;
            gps.vel = 500;
            gps.cog = 9000;
            gps.fixType = 3;
            gps.satellitesVisible = 9;
            emit(gps);
        }
    }
    return counts;
}

bool writeSyntheticTlog(const std::string& path, const SyntheticTlogOptions& options,
                        SyntheticTlogCounts* counts) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    std::vector<std::uint8_t> buffer;
    buffer.reserve(1 << 20);
    bool ok = true;
    const auto result = generateSyntheticTlog(options, [&](std::uint64_t t, auto frame) {
        std::uint8_t ts[kTimestampLength];
        putTimestamp(t, ts);
        buffer.insert(buffer.end(), ts, ts + kTimestampLength);
        buffer.insert(buffer.end(), frame.begin(), frame.end());
        if (buffer.size() >= (1u << 20)) {
            ok = ok && std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
            buffer.clear();
        }
    });
    ok = ok && std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
    ok = (std::fclose(f) == 0) && ok;
    if (counts) *counts = result;
    return ok;
}

}  // namespace imu::log
