#include "sim/gps_fix.hpp"

#include <cmath>

#include "math/units.hpp"

namespace imu::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
// WGS84
constexpr double kSemiMajorM = 6378137.0;
constexpr double kEccentricitySq = 6.69437999014e-3;
}  // namespace

GpsSimulator::GpsSimulator(const GpsConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {
    errNorth_ = rng_.gaussian(config_.horizontalSigmaM / std::sqrt(2.0));
    errEast_ = rng_.gaussian(config_.horizontalSigmaM / std::sqrt(2.0));
    errDown_ = rng_.gaussian(config_.verticalSigmaM);
}

GpsFix GpsSimulator::fix(const TruthState& truth) {
    // First-order Gauss-Markov position error: slowly wandering, as receivers' errors do.
    const double dt = lastT_ < 0 ? 0.0 : std::max(0.0, truth.t - lastT_);
    lastT_ = truth.t;
    const double phi =
        config_.errorCorrelationS > 0 ? std::exp(-dt / config_.errorCorrelationS) : 0;
    const double drive = std::sqrt(std::max(0.0, 1 - phi * phi));
    const double hSigma = config_.horizontalSigmaM / std::sqrt(2.0);
    errNorth_ = phi * errNorth_ + drive * rng_.gaussian(hSigma);
    errEast_ = phi * errEast_ + drive * rng_.gaussian(hSigma);
    errDown_ = phi * errDown_ + drive * rng_.gaussian(config_.verticalSigmaM);
    const double speedNoiseN = rng_.gaussian(config_.speedSigmaMps);
    const double speedNoiseE = rng_.gaussian(config_.speedSigmaMps);

    GpsFix f;
    f.t = truth.t;
    for (const auto& o : config_.outages) {
        if (truth.t >= o.startS && truth.t < o.endS) {
            f.fixType = GpsFixType::None;
            f.satellites = 2;
            f.hdop = 99.99;
            return f;
        }
    }
    const double lat = units::degToRad(truth.latDeg);
    const double w = std::sqrt(1 - kEccentricitySq * std::sin(lat) * std::sin(lat));
    const double meridianM = kSemiMajorM * (1 - kEccentricitySq) / (w * w * w) + truth.altM;
    const double primeM = kSemiMajorM / w + truth.altM;
    f.latDeg = truth.latDeg + units::radToDeg(errNorth_ / meridianM);
    f.lonDeg = truth.lonDeg + units::radToDeg(errEast_ / (primeM * std::cos(lat)));
    f.altM = truth.altM - errDown_;
    const double vn = truth.velocityNed[0] + speedNoiseN, ve = truth.velocityNed[1] + speedNoiseE;
    f.speedMps = std::hypot(vn, ve);
    double course = std::atan2(ve, vn);
    if (course < 0) course += 2 * kPi;
    f.courseRad = course;
    f.fixType = GpsFixType::Fix3D;
    f.satellites = config_.satellites;
    f.hdop = config_.hdop;
    return f;
}

}  // namespace imu::sim
