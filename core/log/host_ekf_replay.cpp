#include "log/host_ekf_replay.hpp"

#include <cmath>
#include <string_view>
#include <unordered_map>

#include "estimation/ekf.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"

namespace imu::log {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kGravity = 9.80665;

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

void accumulate(AttitudeDifference& d, double deg, double& sumSq) {
    ++d.compared;
    sumSq += deg * deg;
    d.maxDeg = std::max(d.maxDeg, deg);
}

}  // namespace

LoggedParameters loggedParameters(const TlogFile& file) {
    LoggedParameters p;
    std::unordered_map<std::string, bool> done;
    unsigned magMask = 0;
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file.size(); ++i) {
        const auto rec = file.record(i);
        // Cheap pre-filter on the message id before decoding.
        if (rec.frame.size() < 10 || rec.frame[0] != mavlink::kStartV2 || rec.frame[7] != 22 ||
            rec.frame[8] != 0 || rec.frame[9] != 0)
            continue;
        file.frame(i, frame);
        const auto pv = frame.as<mavlink::msg::ParamValue>();
        if (!pv) continue;
        std::size_t n = 0;
        while (n < pv->paramId.size() && pv->paramId[n] != '\0') ++n;
        const std::string name(pv->paramId.data(), n);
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
    const LoggedParameters& p = result.parameters;
    const quat::Quat<double> turn(std::cos(p.declinationDeg * kDegToRad / 2), 0, 0,
                                  std::sin(p.declinationDeg * kDegToRad / 2));
    auto makeEkf = [&] {
        EkfParams<float> params;
        params.gyroNoise = float(p.ekf.gyroNoise);
        params.accelNoise = float(p.ekf.accelNoise);
        params.magNoise = float(p.ekf.magNoise);
        params.rateRandomWalk = float(p.ekf.rateRandomWalk);
        params.biasRandomWalk = float(p.ekf.biasRandomWalk);
        params.accelRejectThreshold = float(p.ekf.accelRejectThreshold);
        Ekf<float> ekf(params);
        if (p.fieldUt > 0) {
            const float inc = float(p.inclinationDeg * kDegToRad);
            const float f = float(p.fieldUt);
            ekf.setMagneticReference({f * std::cos(inc), 0.0f, f * std::sin(inc)});
        }
        return ekf;
    };
    Ekf<float> ekf = makeEkf();
    std::uint64_t lastUs = 0;
    const double gyroScale = kDegToRad / kGyroLsbPerDegS;
    const double accelScale = kGravity / kAccelLsbPerG;
    const double magScale = 1.0 / kMagLsbPerUt;

    std::unordered_map<std::uint32_t, quat::Quat<double>> firmware;  // by time_boot_ms
    std::vector<std::uint32_t> hostBootMs;
    result.attitudes.reserve(file.size() / 4);
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file.size(); ++i) {
        if (!file.frame(i, frame)) continue;
        if (frame.msgid == mavlink::msg::AttitudeQuaternion::id) {
            const auto a = *frame.as<mavlink::msg::AttitudeQuaternion>();
            firmware[a.timeBootMs] = quat::Quat<double>(a.q1, a.q2, a.q3, a.q4);
            ++result.firmwareAttitudes;
            continue;
        }
        if (frame.msgid != mavlink::msg::RawImu::id) continue;
        const auto r = *frame.as<mavlink::msg::RawImu>();
        ++result.rawSamples;
        const quat::Vec3<double> gyro(r.xgyro * gyroScale, r.ygyro * gyroScale,
                                      r.zgyro * gyroScale);
        const quat::Vec3<double> accel(r.xacc * accelScale, r.yacc * accelScale,
                                       r.zacc * accelScale);
        const bool magOk = r.xmag != kMagOverflowCount && r.ymag != kMagOverflowCount &&
                           r.zmag != kMagOverflowCount;
        if (!magOk) ++result.magOverflows;
        const quat::Vec3<double> magRaw(r.xmag * magScale, r.ymag * magScale, r.zmag * magScale);
        const quat::Vec3<double> mag = p.magScale.cwiseProduct(magRaw) + p.magBias;
        if (!ekf.initialised()) {
            if (ekf.initialise(accel.cast<float>(), mag.cast<float>(), magOk)) lastUs = r.timeUsec;
            continue;
        }
        const double dt = r.timeUsec > lastUs ? double(r.timeUsec - lastUs) * 1e-6 : 0.0;
        lastUs = r.timeUsec;
        ekf.predict(float(dt));
        ekf.updateGyro(gyro.cast<float>());
        ekf.updateAccel(accel.cast<float>());
        if (magOk) ekf.updateMag(mag.cast<float>());
        if (!ekf.state().x.allFinite()) {
            ++result.restarts;
            ekf = makeEkf();
            continue;
        }
        result.attitudes.push_back(
            {file.timeUs(i), r.timeUsec,
             quat::multiply(turn, quat::Quat<double>(ekf.attitude().cast<double>()))});
    }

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
