#include "reference_floor.hpp"

#include <algorithm>
#include <cmath>

#include "math/quaternion.hpp"
#include "math/units.hpp"

namespace imu::bench {

namespace {

using Vec3 = quat::Vec3<double>;

// The record nearest to t (records sorted by time); nullptr when t is outside them by more than
// half a sample of 100 Hz.
const estimation::AttitudeRecord* nearest(const std::vector<estimation::AttitudeRecord>& r,
                                          double t) {
    const auto it =
        std::lower_bound(r.begin(), r.end(), t, [](const auto& a, double v) { return a.t < v; });
    const estimation::AttitudeRecord* best = nullptr;
    if (it != r.end()) best = &*it;
    if (it != r.begin() && (!best || t - std::prev(it)->t < best->t - t)) best = &*std::prev(it);
    return best && std::abs(best->t - t) <= 0.005 ? best : nullptr;
}

double angleDeg(const Vec3& a, const Vec3& b) {
    return units::radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

// The world's up in body axes for a body-to-(z-up world) attitude.
Vec3 upInBody(const quat::Quat<double>& q) {
    return quat::rotateEarthToBody<double>(q, Vec3(0, 0, 1));
}

}  // namespace

ReferenceFloor referenceFloor(const std::vector<ImuSample<double>>& samples,
                              const std::vector<estimation::AttitudeRecord>& truth,
                              const std::vector<estimation::AttitudeRecord>& estimate,
                              double gravity) {
    ReferenceFloor out;
    double accelSq = 0, estimateSq = 0;
    for (const auto& s : samples) {
        if (!s.accelValid || !s.gyroValid) continue;
        if (!(std::abs(s.accel.norm() - gravity) < kStaticAccelMs2)) continue;
        if (!(s.gyro.norm() < kStaticRateRadS)) continue;
        const auto* t = nearest(truth, s.t);
        const auto* e = nearest(estimate, s.t);
        if (!t || !e) continue;
        // The specific force at rest points up; FRD to FLU turns y and z.
        const Vec3 upMeasured(s.accel[0], -s.accel[1], -s.accel[2]);
        const Vec3 upTrue = upInBody(t->q);
        const double a = angleDeg(upMeasured, upTrue);
        const double f = angleDeg(upInBody(e->q), upTrue);
        accelSq += a * a;
        estimateSq += f * f;
        ++out.samples;
    }
    if (out.samples > 0) {
        out.accelRmsDeg = std::sqrt(accelSq / double(out.samples));
        out.estimateRmsDeg = std::sqrt(estimateSq / double(out.samples));
    }
    return out;
}

}  // namespace imu::bench
