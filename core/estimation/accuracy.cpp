#include "estimation/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/euler.hpp"

namespace imu::estimation {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

quat::Quat<double> slerp(const quat::Quat<double>& a, quat::Quat<double> b, double f) {
    double d = a.dot(b);
    if (d < 0) {
        b = -b;
        d = -d;
    }
    if (d > 0.9995) return quat::normalized<double>(a + f * (b - a));
    const double theta = std::acos(std::min(1.0, d));
    const double s = std::sin(theta);
    return quat::normalized<double>((std::sin((1 - f) * theta) / s) * a +
                                    (std::sin(f * theta) / s) * b);
}

struct Accumulator {
    double sum = 0, sumSq = 0, maxAbs = 0;
    std::size_t n = 0;
    void add(double e) {
        sum += e;
        sumSq += e * e;
        maxAbs = std::max(maxAbs, std::abs(e));
        ++n;
    }
    ErrorStats stats() const {
        ErrorStats s;
        s.count = n;
        if (n == 0) return s;
        s.mean = sum / double(n);
        s.rms = std::sqrt(sumSq / double(n));
        s.max = maxAbs;
        return s;
    }
};

}  // namespace

AccuracyReport compareAttitudes(const std::vector<AttitudeRecord>& truth,
                                const std::vector<AttitudeRecord>& estimate, double settleS) {
    AccuracyReport report;
    if (truth.empty() || estimate.empty()) return report;
    const double start = estimate.front().t + settleS;
    const double gimbalLimit = 80.0 / kRadToDeg;
    Accumulator roll, pitch, yaw, total;
    std::size_t j = 0;
    for (const auto& e : estimate) {
        if (!(e.t >= start) || e.t < truth.front().t || e.t > truth.back().t) continue;
        while (j + 1 < truth.size() && truth[j + 1].t < e.t) ++j;
        if (j > 0 && truth[j].t > e.t) j = 0;  // estimate times out of order: search again
        while (j + 1 < truth.size() && truth[j + 1].t < e.t) ++j;
        quat::Quat<double> qt = truth[j].q;
        if (j + 1 < truth.size()) {
            const double span = truth[j + 1].t - truth[j].t;
            const double f = span > 0 ? std::clamp((e.t - truth[j].t) / span, 0.0, 1.0) : 0.0;
            qt = slerp(truth[j].q, truth[j + 1].q, f);
        }
        ++report.compared;
        total.add(quat::angleBetween(qt, e.q));
        const Euler<double> et = quat::toEuler(qt), ee = quat::toEuler(e.q);
        pitch.add(ee.pitch - et.pitch);
        if (std::abs(et.pitch) > gimbalLimit) {
            ++report.nearGimbalLock;
            continue;
        }
        roll.add(wrapPi(ee.roll - et.roll));
        yaw.add(wrapPi(ee.yaw - et.yaw));
    }
    report.roll = roll.stats();
    report.pitch = pitch.stats();
    report.yaw = yaw.stats();
    report.total = total.stats();
    return report;
}

std::string formatAccuracyTable(const std::vector<AccuracyRow>& rows) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%-22s %27s %27s %27s %9s\n", "", "roll (deg)", "pitch (deg)",
                  "yaw (deg)", "total");
    out += line;
    std::snprintf(line, sizeof line, "%-22s %9s%9s%9s %9s%9s%9s %9s%9s%9s %9s\n", "filter", "rms",
                  "mean", "max", "rms", "mean", "max", "rms", "mean", "max", "rms");
    out += line;
    for (const auto& r : rows) {
        const auto& a = r.report;
        std::snprintf(line, sizeof line,
                      "%-22s %9.4f%9.4f%9.4f %9.4f%9.4f%9.4f %9.4f%9.4f%9.4f %9.4f\n",
                      r.label.c_str(), a.roll.rms * kRadToDeg, a.roll.mean * kRadToDeg,
                      a.roll.max * kRadToDeg, a.pitch.rms * kRadToDeg, a.pitch.mean * kRadToDeg,
                      a.pitch.max * kRadToDeg, a.yaw.rms * kRadToDeg, a.yaw.mean * kRadToDeg,
                      a.yaw.max * kRadToDeg, a.total.rms * kRadToDeg);
        out += line;
    }
    return out;
}

}  // namespace imu::estimation
