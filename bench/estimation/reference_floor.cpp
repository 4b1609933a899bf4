#include "reference_floor.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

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
    return units::radToDeg(quat::angleBetweenVectors(a, b));
}

// The world's up in body axes for a body-to-(z-up world) attitude.
Vec3 upInBody(const quat::Quat<double>& q) {
    return quat::rotateEarthToBody<double>(q, Vec3(0, 0, 1));
}

// A sample still enough for the accelerometer to give the vertical: that vertical (body FLU, unit)
// and the reference record nearest in time; false otherwise.
bool stillVertical(const ImuSample<double>& s, const std::vector<estimation::AttitudeRecord>& truth,
                   double gravity, StillThresholds still, Vec3& upMeasured,
                   const estimation::AttitudeRecord*& record) {
    if (!s.accelValid || !s.gyroValid) return false;
    if (!(std::abs(s.accel.norm() - gravity) < still.accelMs2)) return false;
    if (!(s.gyro.norm() < still.rateRadS)) return false;
    record = nearest(truth, s.t);
    if (!record) return false;
    // The specific force at rest points up; FRD to FLU turns y and z.
    upMeasured = Vec3(s.accel[0], -s.accel[1], -s.accel[2]).normalized();
    return true;
}

}  // namespace

ReferenceFloor referenceFloor(const std::vector<ImuSample<double>>& samples,
                              const std::vector<estimation::AttitudeRecord>& truth,
                              const std::vector<estimation::AttitudeRecord>& estimate,
                              double gravity, StillThresholds still) {
    ReferenceFloor out;
    double accelSq = 0, estimateSq = 0;
    for (const auto& s : samples) {
        Vec3 upMeasured;
        const estimation::AttitudeRecord* t = nullptr;
        if (!stillVertical(s, truth, gravity, still, upMeasured, t)) continue;
        const auto* e = nearest(estimate, s.t);
        if (!e) continue;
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

ReferenceAlignment alignReference(const std::vector<ImuSample<double>>& samples,
                                  const std::vector<estimation::AttitudeRecord>& truth,
                                  double gravity) {
    // Pseudo-observations of each axis onto itself, 1 % of the weight of the rest samples: they
    // decide only the rotation about a vertical that every rest sample shares.
    constexpr double kIdentityWeight = 0.01;
    ReferenceAlignment out;
    quat::Mat3<double> b = quat::Mat3<double>::Zero();
    std::size_t pairs = 0;
    for (const auto& s : samples) {
        Vec3 upMeasured;
        const estimation::AttitudeRecord* t = nullptr;
        if (!stillVertical(s, truth, gravity, kAtRest, upMeasured, t)) continue;
        const Vec3 upReference = upInBody(t->q);
        b += upMeasured * upReference.transpose();
        ++pairs;
    }
    out.samples = pairs;
    if (pairs == 0) return out;
    b += kIdentityWeight * double(pairs) * quat::Mat3<double>::Identity();
    const Eigen::JacobiSVD<quat::Mat3<double>> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    quat::Mat3<double> d = quat::Mat3<double>::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    const quat::Mat3<double> m = svd.matrixU() * d * svd.matrixV().transpose();
    out.q = quat::normalized(quat::fromRotationMatrix<double>(m));
    out.angleDeg = units::radToDeg(2 * std::acos(std::min(1.0, std::abs(out.q[0]))));
    return out;
}

std::vector<estimation::AttitudeRecord> alignedTruth(
    const std::vector<estimation::AttitudeRecord>& truth, const ReferenceAlignment& alignment) {
    // Sensor to world = reference body to world after sensor to reference body (R(q)^T).
    const quat::Quat<double> sensorToReference = quat::conjugate(alignment.q);
    std::vector<estimation::AttitudeRecord> out = truth;
    for (auto& r : out) r.q = quat::normalized(quat::multiply(r.q, sensorToReference));
    return out;
}

}  // namespace imu::bench
