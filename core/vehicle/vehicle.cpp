#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

Vehicle::Vehicle(std::size_t seriesCapacity) : series_(seriesCapacity) {}

void Vehicle::ingest(const HeartbeatInput& m, double now) {
    state_.apply(m, now);
}
void Vehicle::ingest(const SysStatusInput& m, double now) {
    state_.apply(m, now);
}
void Vehicle::ingest(const StatusTextInput& m, double now) {
    state_.apply(m, now);
}
void Vehicle::ingest(const CommandAckInput& m, double now) {
    state_.apply(m, now);
}

void Vehicle::ingest(const AttitudeInput& m, double now) {
    state_.apply(m, now);
    const Euler<double> e = quat::toEuler(quat::normalized(m.q));
    static const char* const names[] = {series::kRoll,  series::kPitch, series::kYaw,
                                        series::kRateX, series::kRateY, series::kRateZ};
    const double values[] = {e.roll, e.pitch, e.yaw, m.bodyRate[0], m.bodyRate[1], m.bodyRate[2]};
    series_.append(names, values, 6, now);
}

void Vehicle::ingest(const ScaledImuInput& m, double now) {
    state_.apply(m, now);
    scaledImuTap_.push({now, m});
    static const char* const names[] = {series::kAccelX, series::kAccelY, series::kAccelZ,
                                        series::kGyroX,  series::kGyroY,  series::kGyroZ,
                                        series::kMagX,   series::kMagY,   series::kMagZ};
    const double values[] = {m.accel[0], m.accel[1], m.accel[2], m.gyro[0], m.gyro[1],
                             m.gyro[2],  m.mag[0],   m.mag[1],   m.mag[2]};
    series_.append(names, values, 9, now);
}

void Vehicle::ingest(const RawImuInput& m, double now) {
    state_.apply(m, now);
    rawImuTap_.push({now, m});
    static const char* const names[] = {series::kMagRawX, series::kMagRawY, series::kMagRawZ};
    const double values[] = {double(m.mag[0]), double(m.mag[1]), double(m.mag[2])};
    series_.append(names, values, 3, now);
}

void Vehicle::ingest(const GpsInput& m, double now) {
    state_.apply(m, now);
}

void Vehicle::ingest(const GyroBiasInput& m, double now) {
    state_.apply(m, now);
    static const char* const names[] = {series::kBiasX, series::kBiasY, series::kBiasZ};
    const double values[] = {m.bias[0], m.bias[1], m.bias[2]};
    series_.append(names, values, 3, now);
}

void Vehicle::ingest(const ParamValueInput& m, double now) {
    state_.apply(m, now);
    std::lock_guard lock(paramMutex_);
    if (params_) params_->onParamValue(m, now);
}

void Vehicle::setLinkHealth(const LinkHealth& h) {
    std::lock_guard lock(healthMutex_);
    health_ = h;
}

LinkHealth Vehicle::linkHealth() const {
    std::lock_guard lock(healthMutex_);
    return health_;
}

void Vehicle::setParameterTransport(ParameterTransport* transport) {
    std::lock_guard lock(paramMutex_);
    params_ = transport ? std::make_unique<ParameterClient>(*transport) : nullptr;
}

void Vehicle::fetchParameters(double now) {
    std::lock_guard lock(paramMutex_);
    if (params_) params_->fetchAll(now);
}

void Vehicle::setParameter(const std::string& name, float value, uint8_t type, double now) {
    std::lock_guard lock(paramMutex_);
    if (params_) params_->setParameter(name, value, type, now);
}

void Vehicle::tickParameters(double now) {
    std::lock_guard lock(paramMutex_);
    if (params_) params_->tick(now);
}

FetchProgress Vehicle::parameterProgress() const {
    std::lock_guard lock(paramMutex_);
    return params_ ? params_->progress() : FetchProgress{};
}

std::vector<SetOutcome> Vehicle::takeSetOutcomes() {
    std::lock_guard lock(paramMutex_);
    return params_ ? params_->takeSetOutcomes() : std::vector<SetOutcome>{};
}

}  // namespace imu::vehicle
