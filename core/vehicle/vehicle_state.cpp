#include "vehicle/vehicle_state.hpp"

namespace imu::vehicle {

void VehicleState::apply(const HeartbeatInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.heartbeat = {m, now};
}

void VehicleState::apply(const SysStatusInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.sensors = {m, now};
}

void VehicleState::apply(const AttitudeInput& m, double now) {
    AttitudeData a;
    a.timeBootS = m.timeBootS;
    a.q = quat::normalized(m.q);
    a.euler = quat::toEuler(a.q);
    a.bodyRate = m.bodyRate;
    std::lock_guard lock(mutex_);
    s_.attitude = {a, now};
    ++s_.attitudeUpdates;
    history_.push_back(a);
    if (history_.size() > kAttitudeHistory) history_.pop_front();
}

std::optional<AttitudeData> VehicleState::attitudeAt(double timeBootS) const {
    std::lock_guard lock(mutex_);
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
        if (it->timeBootS == timeBootS) return *it;
    return std::nullopt;
}

void VehicleState::apply(const ScaledImuInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.scaledImu = {m, now};
}

void VehicleState::apply(const RawImuInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.rawImu = {m, now};
}

void VehicleState::apply(const GpsInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.gps = {m, now};
    if (m.hasFix()) {
        s_.lastFix = m;
        s_.lastFixAt = now;
    }
}

void VehicleState::apply(const GyroBiasInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.gyroBias = {m, now};
}

void VehicleState::apply(const StatusTextInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.statusTexts.push_back({m.severity, m.text, now});
    while (s_.statusTexts.size() > maxStatusTexts_) s_.statusTexts.pop_front();
}

void VehicleState::apply(const ParamValueInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.parameters[m.name] = {m.value, m.type, m.index, now};
    s_.parameterCount = m.count;
    ++s_.parametersVersion;
}

void VehicleState::apply(const CommandAckInput& m, double now) {
    std::lock_guard lock(mutex_);
    s_.commandAck = {m, now};
}

void VehicleState::clear() {
    std::lock_guard lock(mutex_);
    s_ = VehicleSnapshot{};
    history_.clear();
}

VehicleSnapshot VehicleState::snapshot() const {
    std::lock_guard lock(mutex_);
    return s_;
}

Stamped<AttitudeData> VehicleState::attitude() const {
    std::lock_guard lock(mutex_);
    return s_.attitude;
}

unsigned long VehicleState::parametersVersion() const {
    std::lock_guard lock(mutex_);
    return s_.parametersVersion;
}

}  // namespace imu::vehicle
