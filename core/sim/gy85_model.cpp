#include "sim/gy85_model.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
using Mat3 = quat::Mat3<double>;

// Seed streams: one per random source, so that e.g. changing magEvery leaves the gyro unchanged.
enum Stream : std::uint64_t { kDistortion = 0, kGyro = 1, kAccel = 2, kMag = 3 };

std::int16_t clampCount(double value, int lo, int hi) {
    const double r = std::nearbyint(value);
    if (!(r == r)) return 0;  // NaN
    return static_cast<std::int16_t>(
        std::clamp(r, static_cast<double>(lo), static_cast<double>(hi)));
}

Vec3 uniformVec(Rng& rng, double maxAbs) {
    return Vec3(rng.uniform(-maxAbs, maxAbs), rng.uniform(-maxAbs, maxAbs),
                rng.uniform(-maxAbs, maxAbs));
}

// I + diag(scale errors) + off-diagonal cross-axis terms.
Mat3 misalignment(Rng& rng, double scaleMax, double crossMax) {
    Mat3 m = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) +=
                (i == j) ? rng.uniform(-scaleMax, scaleMax) : rng.uniform(-crossMax, crossMax);
    return m;
}

}  // namespace

Gy85Config Gy85Config::ideal() {
    Gy85Config c;
    c.gyroBiasMaxRadS = 0;
    c.gyroBiasRandomWalk = 0;
    c.gyroNoiseDensity = 0;
    c.accelNoiseLsbXY = 0;
    c.accelNoiseLsbZ = 0;
    c.magHardIronMaxUt = 0;
    c.magSoftIronDiagMax = 0;
    c.magSoftIronOffDiagMax = 0;
    c.magNoiseUt = 0;
    return c;
}

Gy85Config Gy85Config::datasheetWorstCase() {
    Gy85Config c;
    c.gyroBiasMaxRadS = gy85::itg3205::kBiasMaxDegS * units::kRadPerDeg;
    c.gyroScaleErrorMax = gy85::itg3205::kScaleTolerance;
    c.gyroCrossAxisMax = gy85::itg3205::kCrossAxis;
    c.accelOffsetMaxXY = gy85::adxl345::kOffsetMaxXYG * units::kStandardGravity;
    c.accelOffsetMaxZ = gy85::adxl345::kOffsetMaxZG * units::kStandardGravity;
    return c;
}

Gy85Model::Gy85Model(const Gy85Config& config, const Vec3& earthFieldNedUt, std::uint64_t seed)
    : config_(config),
      earthField_(earthFieldNedUt),
      gyroRng_(deriveSeed(seed, kGyro)),
      accelRng_(deriveSeed(seed, kAccel)),
      magRng_(deriveSeed(seed, kMag)) {
    Rng rng(deriveSeed(seed, kDistortion));
    Gy85Distortion& d = distortion_;
    d.gyroBiasRadS = uniformVec(rng, config.gyroBiasMaxRadS);
    d.gyroMisalignment = misalignment(rng, config.gyroScaleErrorMax, config.gyroCrossAxisMax);
    d.accelOffset = Vec3(rng.uniform(-config.accelOffsetMaxXY, config.accelOffsetMaxXY),
                         rng.uniform(-config.accelOffsetMaxXY, config.accelOffsetMaxXY),
                         rng.uniform(-config.accelOffsetMaxZ, config.accelOffsetMaxZ));
    d.accelMisalignment = misalignment(rng, config.accelScaleErrorMax, 0.0);
    d.magHardIronUt = uniformVec(rng, config.magHardIronMaxUt);
    Mat3 a = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
        a(i, i) += rng.uniform(-config.magSoftIronDiagMax, config.magSoftIronDiagMax);
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            a(i, j) = a(j, i) =
                rng.uniform(-config.magSoftIronOffDiagMax, config.magSoftIronOffDiagMax);
    d.magSoftIron = a;
    softIronInverse_ = a.inverse();
    gyroBias_ = d.gyroBiasRadS;
}

RawCounts Gy85Model::sample(const TruthState& truth, double dt) {
    RawCounts c;
    const double rateHz = dt > 0 ? 1.0 / dt : 100.0;
    if (sampleIndex_ > 0 && dt > 0 && config_.gyroBiasRandomWalk > 0) {
        for (int i = 0; i < 3; ++i)
            gyroBias_[i] += gyroRng_.gaussian(config_.gyroBiasRandomWalk * std::sqrt(dt));
    }

    // ITG-3205: a white-noise density over the Nyquist band of the sample rate.
    const double gyroSigma = config_.gyroNoiseDensity * std::sqrt(rateHz / 2.0);
    const Vec3 gyro = distortion_.gyroMisalignment * truth.bodyRate + gyroBias_;
    for (int i = 0; i < 3; ++i) {
        const double radS = gyro[i] + gyroRng_.gaussian(gyroSigma);
        c.gyro[i] = clampCount(radS / units::kRadPerDeg * gy85::itg3205::kLsbPerDegPerSecond,
                               gy85::itg3205::kMinCount, gy85::itg3205::kMaxCount);
    }
    c.gyroTemperature = clampCount(
        (config_.temperatureC - gy85::itg3205::kTempOffsetC) * gy85::itg3205::kTempLsbPerC -
            gy85::itg3205::kTempRawOffset,
        gy85::itg3205::kMinCount, gy85::itg3205::kMaxCount);

    // ADXL345: specific force f = R^T (a - g), g = (0, 0, +g) NED; noise figures are at 100 Hz.
    const quat::Mat3<double> rT = quat::toRotationMatrix(truth.attitude).transpose();
    const Vec3 specificForce = rT * (truth.linearAccelNed - Vec3(0, 0, units::kStandardGravity));
    const Vec3 accel = distortion_.accelMisalignment * specificForce + distortion_.accelOffset;
    const double noiseScale = std::sqrt(rateHz / 100.0);
    for (int i = 0; i < 3; ++i) {
        const double sigmaLsb =
            (i == 2 ? config_.accelNoiseLsbZ : config_.accelNoiseLsbXY) * noiseScale;
        const double lsb = accel[i] / units::kStandardGravity * gy85::adxl345::kLsbPerG +
                           accelRng_.gaussian(sigmaLsb);
        c.accel[i] = clampCount(lsb, gy85::adxl345::kMinCount, gy85::adxl345::kMaxCount);
    }

    // HMC5883L: A (R^T (m_earth + disturbance)) + b; an axis beyond its range reads -4096.
    const int every = std::max(1, config_.magEvery);
    c.magNew = (sampleIndex_ % every) == 0;
    if (c.magNew) {
        Vec3 field = earthField_;
        for (const auto& d : config_.magDisturbances)
            field += magDisturbanceWeight(d, truth.t) * d.fieldNedUt;
        lastMagTrue_ = distortion_.magSoftIron * (rT * field) + distortion_.magHardIronUt;
        for (int i = 0; i < 3; ++i) {
            const double lsb = (lastMagTrue_[i] + magRng_.gaussian(config_.magNoiseUt)) *
                               gy85::hmc5883l::kLsbPerMicroTesla;
            const double r = std::nearbyint(lsb);
            c.mag[i] = (r < gy85::hmc5883l::kMinCount || r > gy85::hmc5883l::kMaxCount || !(r == r))
                           ? gy85::hmc5883l::kOverflow
                           : static_cast<std::int16_t>(r);
        }
        lastMag_ = c.mag;
    } else {
        c.mag = lastMag_;  // the data registers keep the previous reading
    }
    ++sampleIndex_;
    return c;
}

ImuSample<double> Gy85Model::toSi(double t, const RawCounts& counts) {
    ImuSample<double> s;
    s.t = t;
    for (int i = 0; i < 3; ++i) {
        s.gyro[i] = counts.gyro[i] / gy85::itg3205::kLsbPerDegPerSecond * units::kRadPerDeg;
        s.accel[i] = counts.accel[i] / gy85::adxl345::kLsbPerG * units::kStandardGravity;
        s.mag[i] = counts.mag[i] / gy85::hmc5883l::kLsbPerMicroTesla;
    }
    s.gyroValid = true;
    s.accelValid = true;
    s.magValid = counts.magNew && !counts.magOverflow();
    return s;
}

Vec3 Gy85Model::removeIron(const Vec3& magUt) const {
    return softIronInverse_ * (magUt - distortion_.magHardIronUt);
}

}  // namespace imu::sim
