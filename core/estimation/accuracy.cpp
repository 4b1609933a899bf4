#include "estimation/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/euler.hpp"
#include "math/units.hpp"

namespace imu::estimation {

namespace {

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

std::vector<AttitudePair> pairWithTruth(const std::vector<AttitudeRecord>& truth,
                                        const std::vector<AttitudeRecord>& estimate,
                                        double settleS) {
    std::vector<AttitudePair> pairs;
    if (truth.empty() || estimate.empty()) return pairs;
    pairs.reserve(estimate.size());
    const double start = estimate.front().t + settleS;
    std::size_t j = 0;
    for (const auto& e : estimate) {
        if (!(e.t >= start) || e.t < truth.front().t || e.t > truth.back().t) continue;
        if (j > 0 && truth[j].t > e.t) j = 0;  // estimate times out of order: search again
        while (j + 1 < truth.size() && truth[j + 1].t < e.t) ++j;
        quat::Quat<double> qt = truth[j].q;
        if (j + 1 < truth.size()) {
            const double span = truth[j + 1].t - truth[j].t;
            const double f = span > 0 ? std::clamp((e.t - truth[j].t) / span, 0.0, 1.0) : 0.0;
            qt = slerp(truth[j].q, truth[j + 1].q, f);
        }
        pairs.push_back({qt, e.q});
    }
    return pairs;
}

namespace {

// e = q_est * inv(q_true), scalar part made non-negative.
quat::Quat<double> errorQuaternion(const AttitudePair& p) {
    quat::Quat<double> e = quat::multiply(p.estimate, quat::conjugate(p.truth));
    if (e[0] < 0) e = -e;
    return e;
}

double signedHeading(const quat::Quat<double>& e) {
    return 2.0 * std::atan2(e[3], e[0]);
}

double inclination(const quat::Quat<double>& e) {
    return 2.0 * std::acos(std::min(1.0, std::sqrt(e[0] * e[0] + e[3] * e[3])));
}

// Circular mean of the heading error over the run.
double meanHeadingOffset(const std::vector<AttitudePair>& pairs) {
    double s = 0, c = 0;
    for (const auto& p : pairs) {
        const double h = signedHeading(errorQuaternion(p));
        s += std::sin(h);
        c += std::cos(h);
    }
    return (s == 0 && c == 0) ? 0.0 : std::atan2(s, c);
}

}  // namespace

AccuracyReport compareAttitudes(const std::vector<AttitudeRecord>& truth,
                                const std::vector<AttitudeRecord>& estimate, double settleS,
                                HeadingReference heading) {
    AccuracyReport report;
    std::vector<AttitudePair> pairs = pairWithTruth(truth, estimate, settleS);
    if (heading == HeadingReference::Free) {
        report.headingOffset = meanHeadingOffset(pairs);
        const double h = report.headingOffset / 2;
        const quat::Quat<double> turn(std::cos(h), 0, 0, std::sin(h));
        for (auto& p : pairs) p.truth = quat::normalized<double>(quat::multiply(turn, p.truth));
    }
    const double gimbalLimit = units::degToRad(80.0);
    Accumulator roll, pitch, yaw, total, headingErr, inclinationErr;
    for (const auto& p : pairs) {
        ++report.compared;
        const quat::Quat<double> e = errorQuaternion(p);
        total.add(2.0 * std::acos(std::min(1.0, e[0])));
        headingErr.add(wrapPi(signedHeading(e)));
        inclinationErr.add(inclination(e));
        const Euler<double> et = quat::toEuler(p.truth), ee = quat::toEuler(p.estimate);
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
    report.heading = headingErr.stats();
    report.inclination = inclinationErr.stats();
    return report;
}

std::string formatAccuracyTable(const std::vector<AccuracyRow>& rows) {
    std::string out;
    char line[320];
    std::snprintf(line, sizeof line, "%-22s %24s %24s %24s %16s %8s %16s\n", "", "roll (deg)",
                  "pitch (deg)", "yaw (deg)", "total", "heading", "inclination");
    out += line;
    std::snprintf(line, sizeof line, "%-22s %8s%8s%8s %8s%8s%8s %8s%8s%8s %8s%8s %8s %8s%8s\n",
                  "filter", "rms", "mean", "max", "rms", "mean", "max", "rms", "mean", "max", "rms",
                  "max", "rms", "rms", "max");
    out += line;
    for (const auto& r : rows) {
        const auto& a = r.report;
        const auto d = [](double rad) { return units::radToDeg(rad); };
        std::snprintf(line, sizeof line,
                      "%-22s %8.3f%8.3f%8.3f %8.3f%8.3f%8.3f %8.3f%8.3f%8.3f %8.3f%8.3f %8.3f "
                      "%8.3f%8.3f\n",
                      r.label.c_str(), d(a.roll.rms), d(a.roll.mean), d(a.roll.max), d(a.pitch.rms),
                      d(a.pitch.mean), d(a.pitch.max), d(a.yaw.rms), d(a.yaw.mean), d(a.yaw.max),
                      d(a.total.rms), d(a.total.max), d(a.heading.rms), d(a.inclination.rms),
                      d(a.inclination.max));
        out += line;
    }
    return out;
}

}  // namespace imu::estimation
