#include "log/host_ekf_replay.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "protocol/msg_attitude.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"

namespace imu::log {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

bool applyParameter(std::string_view name, double v, LoggedParameters& p, unsigned& magMask) {
    struct Entry {
        std::string_view name;
        double* target;
        unsigned magBit;
    };
    const Entry entries[] = {
        {"MAG_SX", &p.magScale[0], 1},
        {"MAG_SY", &p.magScale[1], 2},
        {"MAG_SZ", &p.magScale[2], 4},
        {"MAG_BX", &p.magBias[0], 8},
        {"MAG_BY", &p.magBias[1], 16},
        {"MAG_BZ", &p.magBias[2], 32},
        {"MAG_DEC", &p.declinationDeg, 0},
        {"MAG_INC", &p.inclinationDeg, 0},
        {"MAG_F", &p.fieldUt, 0},
        {"EKF_GYR_NSE", &p.ekf.gyroNoise, 0},
        {"EKF_ACC_NSE", &p.ekf.accelNoise, 0},
        {"EKF_MAG_NSE", &p.ekf.magNoise, 0},
        {"EKF_RATE_RW", &p.ekf.rateRandomWalk, 0},
        {"EKF_BIAS_RW", &p.ekf.biasRandomWalk, 0},
        {"EKF_ACC_REJ", &p.ekf.accelRejectThreshold, 0},
    };
    for (const Entry& e : entries) {
        if (e.name != name) continue;
        *e.target = v;
        magMask |= e.magBit;
        return true;
    }
    return false;
}

double angleDeg(const quat::Quat<double>& a, const quat::Quat<double>& b) {
    const double dot = std::min(1.0, std::abs(a.dot(b)));
    return 2.0 * std::acos(dot) / kDegToRad;
}

bool sameParameters(const LoggedParameters& a, const LoggedParameters& b) {
    return a.magScale == b.magScale && a.magBias == b.magBias &&
           a.declinationDeg == b.declinationDeg && a.inclinationDeg == b.inclinationDeg &&
           a.fieldUt == b.fieldUt && a.ekf.gyroNoise == b.ekf.gyroNoise &&
           a.ekf.accelNoise == b.ekf.accelNoise && a.ekf.magNoise == b.ekf.magNoise &&
           a.ekf.rateRandomWalk == b.ekf.rateRandomWalk &&
           a.ekf.biasRandomWalk == b.ekf.biasRandomWalk &&
           a.ekf.accelRejectThreshold == b.ekf.accelRejectThreshold;
}

void accumulate(AttitudeDifference& d, double deg, double& sumSq) {
    ++d.compared;
    sumSq += deg * deg;
    d.maxDeg = std::max(d.maxDeg, deg);
}

// The PARAM_VALUE in frame i, if any (cheap pre-filter on the message id before decoding).
std::optional<mavlink::msg::ParamValue> paramValueAt(const TlogFile& file, std::size_t i,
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

LoggedParameters loggedParameters(const TlogFile& file) {
    LoggedParameters p;
    std::unordered_map<std::string, bool> done;
    unsigned magMask = 0;
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file.size(); ++i) {
        const auto pv = paramValueAt(file, i, frame);
        if (!pv) continue;
        const std::string name = paramName(*pv);
        if (done.count(name) || !std::isfinite(pv->paramValue)) continue;
        if (applyParameter(name, pv->paramValue, p, magMask)) {
            done[name] = true;
            ++p.seen;
        }
    }
    p.magCalibrationSeen = magMask == 63;
    return p;
}

HostEkfResult runHostEkf(const TlogFile& file, const HostEkfOptions& options) {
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
                    applyParameter(paramName(*pv), pv->paramValue, next, mask) &&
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

}  // namespace imu::log
