// fitReferenceFrames: a reference with a known mounting and world tilt is corrected back onto
// the sensor's attitude; an error that follows no fixed frame is left in the score.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/accuracy.hpp"
#include "estimation/reference_frames.hpp"
#include "math/units.hpp"

namespace {

using namespace imu;
using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

double angleDeg(const Quat& a, const Quat& b) {
    return units::radToDeg(quat::angleBetween(a, b));
}

// W matters only by how it tilts the vertical (its part about the vertical is heading).
double tiltApartDeg(const Quat& a, const Quat& b) {
    const Vec3 z(0, 0, 1);
    return units::radToDeg(quat::angleBetweenVectors<double>(quat::rotateBodyToEarth(a, z),
                                                             quat::rotateBodyToEarth(b, z)));
}

// 60 s at 100 Hz of a board turning about all three axes (the sensor's attitude, ENU/FLU).
std::vector<estimation::AttitudeRecord> tumbling() {
    std::vector<estimation::AttitudeRecord> out;
    Quat q = quat::identity<double>();
    for (int k = 0; k < 6000; ++k) {
        const double t = 0.01 * k;
        const Vec3 w(0.6 * std::sin(0.3 * t), 0.5 * std::cos(0.21 * t), 0.4);
        q = quat::normalized<double>(quat::multiply(q, quat::fromRotationVector<double>(w * 0.01)));
        out.push_back({t, q});
    }
    return out;
}

// The reference a motion capture system would give: q_ref = W^-1 q M^-1.
std::vector<estimation::AttitudeRecord> misaligned(const std::vector<estimation::AttitudeRecord>& s,
                                                   const Quat& w, const Quat& m) {
    std::vector<estimation::AttitudeRecord> out = s;
    for (auto& r : out)
        r.q = quat::multiply(quat::multiply(quat::conjugate(w), r.q), quat::conjugate(m));
    return out;
}

double inclinationRmsDeg(const std::vector<estimation::AttitudeRecord>& truth,
                         const std::vector<estimation::AttitudeRecord>& estimate) {
    return units::radToDeg(
        estimation::compareAttitudes(truth, estimate, 0.0, estimation::HeadingReference::Free)
            .inclination.rms);
}

struct Fitted {
    estimation::ReferenceFrames frames;
    double inclinationDeg;  // the estimate's RMS against the corrected reference
};

Fitted fitAndScore(const std::vector<estimation::AttitudeRecord>& reference,
                   const std::vector<estimation::AttitudeRecord>& estimate) {
    const estimation::ReferenceFrames f =
        estimation::fitReferenceFrames(estimation::pairWithTruth(reference, estimate, 0.0));
    return {f, inclinationRmsDeg(estimation::correctedReference(reference, f), estimate)};
}

const Quat kMounting = quat::fromRotationVector<double>(Vec3(2.5, 0.3, -1.2) * units::kRadPerDeg);
const Quat kWorldTilt = quat::fromRotationVector<double>(Vec3(-0.8, 1.4, 0) * units::kRadPerDeg);

TEST(ReferenceFrames, RecoversAKnownMountingAndWorldTilt) {
    const auto sensor = tumbling();
    const auto reference = misaligned(sensor, kWorldTilt, kMounting);
    const double before = inclinationRmsDeg(reference, sensor);
    const auto [f, after] = fitAndScore(reference, sensor);
    std::printf(
        "mounting off by %.2e deg, world tilt by %.2e deg after %d steps; inclination RMS "
        "%.3f -> %.2e deg\n",
        angleDeg(f.mounting, kMounting), tiltApartDeg(f.worldTilt, kWorldTilt), f.iterations,
        before, after);
    EXPECT_GT(before, 1.5);
    EXPECT_LT(angleDeg(f.mounting, kMounting), 1e-4);
    EXPECT_LT(tiltApartDeg(f.worldTilt, kWorldTilt), 1e-4);
    EXPECT_LT(after, 1e-4);
}

// An estimate whose tilt error comes and goes with time (no fixed frame holds it) keeps its
// score: the fit takes out the reference's frames, not the filter's error.
TEST(ReferenceFrames, LeavesAnErrorNoFixedFrameExplains) {
    const auto sensor = tumbling();
    std::vector<estimation::AttitudeRecord> estimate = sensor;
    for (auto& r : estimate) {
        const double a = units::degToRad(2.0) * std::sin(2.0 * r.t);
        r.q = quat::multiply(quat::fromRotationVector<double>(Vec3(a, 0, 0)), r.q);
    }
    const double own = inclinationRmsDeg(sensor, estimate);
    const auto [f, after] = fitAndScore(misaligned(sensor, kWorldTilt, kMounting), estimate);
    std::printf(
        "the estimate's own inclination RMS %.3f deg, %.3f deg against the corrected "
        "reference (mounting off by %.3f deg)\n",
        own, after, angleDeg(f.mounting, kMounting));
    EXPECT_NEAR(after, own, 0.05);
    EXPECT_LT(angleDeg(f.mounting, kMounting), 0.1);
}

TEST(ReferenceFrames, NoPairsLeaveTheReferenceAsItIs) {
    const estimation::ReferenceFrames f = estimation::fitReferenceFrames({});
    EXPECT_EQ(f.pairs, 0u);
    EXPECT_EQ(f.mounting, quat::identity<double>());
    EXPECT_EQ(f.worldTilt, quat::identity<double>());
}

}  // namespace
