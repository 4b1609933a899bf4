#include "hostekf/host_estimator.hpp"

#include <algorithm>
#include <cmath>
#include "math/units.hpp"

namespace imu::hostekf {

namespace {

// Host estimates older than this behind the newest are no longer matched (the vehicle keeps
// the last VehicleState::kAttitudeHistory firmware attitudes).
constexpr double kPendingS = 1.0;

RawImuSample toSample(const vehicle::RawImuInput& r, std::uint64_t us) {
    return {us, r.gyro, r.accel, r.mag};
}

}  // namespace

LoggedParameters hostParameters(const std::map<std::string, vehicle::ParameterEntry>& parameters) {
    LoggedParameters p;
    unsigned magMask = 0;
    for (const auto& [name, entry] : parameters)
        if (std::isfinite(entry.value) &&
            applyFirmwareParameter(name, double(entry.value), p, magMask))
            ++p.seen;
    p.magCalibrationSeen = magMask == 63;
    return p;
}

HostEstimator::HostEstimator(vehicle::Vehicle& vehicle) : vehicle_(vehicle) {}

void HostEstimator::setEnabled(bool on) {
    if (on == enabled_) return;
    enabled_ = on;
    status_.enabled = on;
    if (!on) return;
    // From the oldest sample the tap still holds (the cursor jumps there; not counted as lost).
    const auto& tap = vehicle_.rawImuTap();
    cursor_ = tap.pushed() > tap.capacity() ? tap.pushed() - tap.capacity() : 0;
    parametersVersion_ = ~0ul;
    ekf_.reset();
    hasLast_ = false;
    resetComparison();
}

void HostEstimator::restart() {
    ekf_.reset();
    hasLast_ = false;
    ++status_.restarts;
    resetComparison();
}

void HostEstimator::setNoise(const HostEkfNoise& n) {
    userNoise_ = n;
    ekf_.setNoise(n);
    status_.noiseOverridden = true;
}

void HostEstimator::useFirmwareNoise() {
    userNoise_.reset();
    ekf_.setNoise(HostEkfNoise::from(firmware_.ekf));
    status_.noiseOverridden = false;
}

void HostEstimator::takeParameters() {
    const unsigned long version = vehicle_.state().parametersVersion();
    if (version == parametersVersion_) return;
    parametersVersion_ = version;
    const LoggedParameters p = hostParameters(vehicle_.state().snapshot().parameters);
    status_.firmwareParameters = p.seen > 0;
    if (sameParameters(p, firmware_) && sameParameters(p, ekf_.parameters())) return;
    firmware_ = p;
    ekf_.setParameters(p);
    if (userNoise_) ekf_.setNoise(*userNoise_);
}

void HostEstimator::update() {
    if (!enabled_) return;
    takeParameters();
    batch_.clear();
    status_.lost += vehicle_.rawImuTap().readSince(cursor_, batch_);
    for (const vehicle::Received<vehicle::RawImuInput>& r : batch_) step(r);
    matchPending();
    summarise();
    status_.ekf = ekf_.counters();
    status_.initialised = ekf_.initialised();
}

void HostEstimator::step(const vehicle::Received<vehicle::RawImuInput>& r) {
    const auto us = static_cast<std::uint64_t>(std::llround(r.value.timeS * 1e6));
    if (hasLast_ && us > lastUs_ && double(us - lastUs_) * 1e-6 > kDiscontinuityS) {
        ekf_.reset();
        ++status_.restarts;
        resetComparison();
    } else if (hasLast_ && us < lastUs_) {
        resetComparison();  // the firmware restarted: HostEkf resets itself
    }
    hasLast_ = true;
    lastUs_ = us;
    ++status_.samples;
    status_.sampleTimeS = double(us) * 1e-6;
    const auto e = ekf_.step(toSample(r.value, us));
    if (!e) return;
    const Euler<double> euler = quat::toEuler(e->q);
    status_.attitude = e->q;
    status_.euler = euler;
    static const char* const names[] = {series::kHostRoll, series::kHostPitch, series::kHostYaw};
    const double values[] = {euler.roll, euler.pitch, euler.yaw};
    vehicle_.series().append(names, values, 3, r.now);
    // The firmware stamps ATTITUDE_QUATERNION of this cycle with time_boot_ms = time_usec/1000,
    // converted by the adapter as ms * 1e-3: the same double.
    const double timeBootS = double(static_cast<std::uint32_t>(us / 1000)) * 1e-3;
    pending_.push_back({timeBootS, e->q, r.now});
}

void HostEstimator::matchPending() {
    if (pending_.empty()) return;
    const double newest = pending_.back().timeBootS;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
        const Pending& p = pending_[i];
        if (const auto fw = vehicle_.state().attitudeAt(p.timeBootS)) {
            const double deg = units::radToDeg(quat::angleBetween(p.q, quat::normalized(fw->q)));
            status_.differenceDeg = deg;
            ++status_.compared;
            window_.push_back({p.timeBootS, deg});
            vehicle_.series().append(series::kHostDifference, p.now, deg / units::kDegPerRad);
            continue;
        }
        if (newest - p.timeBootS > kPendingS) continue;
        pending_[kept++] = p;
    }
    pending_.resize(kept);
}

void HostEstimator::summarise() {
    if (window_.empty()) return;
    const double newest = window_.back().t;
    while (!window_.empty() && newest - window_.front().t > kDifferenceWindowS) window_.pop_front();
    double maxDeg = 0, sumSq = 0;
    for (const Difference& d : window_) {
        maxDeg = std::max(maxDeg, d.deg);
        sumSq += d.deg * d.deg;
    }
    status_.differenceMaxDeg = maxDeg;
    status_.differenceRmsDeg = std::sqrt(sumSq / double(window_.size()));
}

void HostEstimator::resetComparison() {
    window_.clear();
    pending_.clear();
    status_.differenceDeg.reset();
    status_.differenceRmsDeg = 0;
    status_.differenceMaxDeg = 0;
    status_.compared = 0;
}

}  // namespace imu::hostekf
