#include "hostekf/host_ekf_replay.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "math/units.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"

namespace imu::hostekf {

namespace {

double angleDeg(const quat::Quat<double>& a, const quat::Quat<double>& b) {
    const double dot = std::min(1.0, std::abs(a.dot(b)));
    return 2.0 * std::acos(dot) / units::kRadPerDeg;
}

void accumulate(AttitudeDifference& d, double deg, double& sumSq) {
    ++d.compared;
    sumSq += deg * deg;
    d.maxDeg = std::max(d.maxDeg, deg);
}

// The PARAM_VALUE in frame i, if any (cheap pre-filter on the message id before decoding).
std::optional<mavlink::msg::ParamValue> paramValueAt(const log::TlogFile& file, std::size_t i,
                                                     mavlink::Frame& frame) {
    const auto rec = file.record(i);
    if (rec.frame.size() < 10 || rec.frame[0] != mavlink::kStartV2 || rec.frame[7] != 22 ||
        rec.frame[8] != 0 || rec.frame[9] != 0)
        return std::nullopt;
    if (!file.frame(i, frame)) return std::nullopt;
    return frame.as<mavlink::msg::ParamValue>();
}

std::string paramName(const mavlink::msg::ParamValue& pv) {
    std::size_t n = 0;
    while (n < pv.paramId.size() && pv.paramId[n] != '\0') ++n;
    return std::string(pv.paramId.data(), n);
}

}  // namespace

LoggedParameters loggedParameters(const log::TlogFile& file) {
    LoggedParameters p;
    std::unordered_map<std::string, bool> done;
    unsigned magMask = 0;
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file.size(); ++i) {
        const auto pv = paramValueAt(file, i, frame);
        if (!pv) continue;
        const std::string name = paramName(*pv);
        if (done.count(name) || !std::isfinite(pv->paramValue)) continue;
        if (applyFirmwareParameter(name, pv->paramValue, p, magMask)) {
            done[name] = true;
            ++p.seen;
        }
    }
    p.magCalibrationSeen = magMask == 63;
    return p;
}

HostEkfResult runHostEkf(const log::TlogFile& file, const HostEkfOptions& options) {
    HostEkfResult result;
    result.parameters = options.useLoggedParameters ? loggedParameters(file) : LoggedParameters{};
    LoggedParameters current = result.parameters;
    HostEkf ekf(current);

    std::unordered_map<std::uint32_t, quat::Quat<double>> firmware;  // by time_boot_ms
    result.attitudes.reserve(file.size() / 4);
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file.size(); ++i) {
        if (options.useLoggedParameters) {
            if (const auto pv = paramValueAt(file, i, frame)) {
                LoggedParameters next = current;
                unsigned mask = 0;
                if (std::isfinite(pv->paramValue) &&
                    applyFirmwareParameter(paramName(*pv), pv->paramValue, next, mask) &&
                    !sameParameters(next, current)) {
                    current = next;
                    ekf.setParameters(current);
                    ++result.parameterChanges;
                }
                continue;
            }
        }
        if (!file.frame(i, frame)) continue;
        if (frame.msgid == mavlink::msg::AttitudeQuaternion::id) {
            const auto a = *frame.as<mavlink::msg::AttitudeQuaternion>();
            firmware[a.timeBootMs] = quat::Quat<double>(a.q1, a.q2, a.q3, a.q4);
            ++result.firmwareAttitudes;
            continue;
        }
        if (frame.msgid != mavlink::msg::RawImu::id) continue;
        const auto r = *frame.as<mavlink::msg::RawImu>();
        if (const auto e = ekf.step(RawImuSample::from(r)))
            result.attitudes.push_back({file.timeUs(i), r.timeUsec, e->q});
    }
    const HostEkfCounters& c = ekf.counters();
    result.rawSamples = c.samples;
    result.magOverflows = c.magOverflows;
    result.restarts = c.divergences;
    result.gaps = c.gaps;
    result.timeResets = c.timeResets;
    result.referenceRelearns = c.referenceRelearns;

    double sumAll = 0, sumSettled = 0;
    const std::uint64_t firstUs = result.attitudes.empty() ? 0 : result.attitudes.front().sampleUs;
    for (const HostAttitude& h : result.attitudes) {
        const auto it = firmware.find(static_cast<std::uint32_t>(h.sampleUs / 1000));
        if (it == firmware.end()) continue;
        const double deg = angleDeg(h.q, quat::normalized<double>(it->second));
        accumulate(result.all, deg, sumAll);
        if (double(h.sampleUs - firstUs) * 1e-6 >= options.settleS)
            accumulate(result.settled, deg, sumSettled);
    }
    if (result.all.compared) result.all.rmsDeg = std::sqrt(sumAll / double(result.all.compared));
    if (result.settled.compared)
        result.settled.rmsDeg = std::sqrt(sumSettled / double(result.settled.compared));
    return result;
}

}  // namespace imu::hostekf
