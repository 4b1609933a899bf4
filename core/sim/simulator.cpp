#include "sim/simulator.hpp"

#include <cmath>

namespace imu::sim {
namespace {
enum Stream : std::uint64_t { kSensor = 10, kGps = 11 };

// The caller's configuration plus what the profile brings (magnetic disturbances).
SimConfig withProfileExtras(SimConfig config, const Trajectory& trajectory) {
    for (const auto& d : trajectory.magDisturbances(config.earthFieldNedUt))
        config.sensor.magDisturbances.push_back(d);
    return config;
}
}  // namespace

Simulator::Simulator(ProfileKind profile, const SimConfig& config, std::uint64_t seed)
    : Simulator(makeTrajectory(profile, config.profile), config, seed) {}

Simulator::Simulator(std::unique_ptr<Trajectory> trajectory, const SimConfig& config,
                     std::uint64_t seed)
    : trajectory_(std::move(trajectory)),
      config_(withProfileExtras(config, *trajectory_)),
      seed_(seed),
      sensor_(config_.sensor, config_.earthFieldNedUt, deriveSeed(seed, kSensor)) {
    if (trajectory_->kind() == ProfileKind::Drive) config_.gpsEnabled = true;
    if (!(config_.rateHz > 0)) config_.rateHz = 100.0;
    if (config_.gpsEnabled && config_.gps.rateHz > 0)
        gps_.emplace(config_.gps, deriveSeed(seed, kGps));
}

long Simulator::sampleCount() const {
    const double n = std::floor(config_.durationS * config_.rateHz + 1e-9);
    return n > 0 ? static_cast<long>(n) : 0;
}

bool Simulator::next(SimStep& step) {
    if (index_ >= sampleCount()) return false;
    const double dt = 1.0 / config_.rateHz;
    const double t = static_cast<double>(index_) * dt;
    step.index = index_;
    step.truth = trajectory_->at(t);
    // The gyro reads the mean rate over the interval that ends with the sample: the ITG-3205's
    // 42 Hz low-pass (the firmware's DLPF setting) delays its rate by 4.8 ms, half a 100 Hz
    // sample, and integrating IMUs report that mean exactly. The instantaneous rate (this
    // simulator until session 19) let a filter that lagged the attitude by one sample score well.
    TruthState sensed = step.truth;
    if (index_ > 0) {
        quat::Quat<double> turn =
            quat::multiply(quat::conjugate(trajectory_->at(t - dt).attitude), step.truth.attitude);
        if (turn[0] < 0) turn = -turn;  // the short way round
        sensed.bodyRate = quat::toRotationVector<double>(turn) / dt;
    }
    step.counts = sensor_.sample(sensed, dt);
    step.imu = Gy85Model::toSi(t, step.counts);
    step.imuMagCalibrated = step.imu;
    if (step.imu.magValid) step.imuMagCalibrated.mag = sensor_.removeIron(step.imu.mag);
    step.gyroBiasRadS = sensor_.currentGyroBias();
    step.gps.reset();
    if (gps_ && index_ >= nextGpsIndex_) {
        step.gps = gps_->fix(step.truth);
        // Fix j is due at the first sample at or after j / gpsRate.
        const long j = static_cast<long>(std::floor(t * config_.gps.rateHz + 1e-9)) + 1;
        nextGpsIndex_ = static_cast<long>(
            std::ceil(static_cast<double>(j) / config_.gps.rateHz * config_.rateHz - 1e-9));
        if (nextGpsIndex_ <= index_) nextGpsIndex_ = index_ + 1;
    }
    ++index_;
    return true;
}

}  // namespace imu::sim
