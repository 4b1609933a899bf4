#include "sim/trajectory.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "sim/motion_jet.hpp"
#include "sim/trajectory_profiles.hpp"

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
constexpr double kPi = 3.14159265358979323846;

TruthState atSite(double t, const SitePosition& site) {
    TruthState s;
    s.t = t;
    s.latDeg = site.latDeg;
    s.lonDeg = site.lonDeg;
    s.altM = site.altM;
    return s;
}

class StaticTrajectory final : public Trajectory {
  public:
    explicit StaticTrajectory(const ProfileOptions& o)
        : o_(o), q_(quat::fromEuler(o.rollRad, o.pitchRad, o.yawRad)) {}
    TruthState at(double t) const override {
        TruthState s = atSite(t, o_.site);
        s.attitude = q_;
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::Static; }

  private:
    ProfileOptions o_;
    quat::Quat<double> q_;
};

// Level rate table, yaw(t) = yaw0 + A (1 - cos(w t)): 0 -> 2A -> 0 with a peak rate A w.
class RateTableTrajectory final : public Trajectory {
  public:
    explicit RateTableTrajectory(const ProfileOptions& o)
        : o_(o), amplitude_(o.rateTableSpanRad / 2), omega_(o.rateTablePeakRateRadS / amplitude_) {}
    TruthState at(double t) const override {
        TruthState s = atSite(t, o_.site);
        const double yaw = o_.yawRad + amplitude_ * (1 - std::cos(omega_ * t));
        s.attitude = quat::fromEuler(0.0, 0.0, yaw);
        s.bodyRate = Vec3(0, 0, amplitude_ * omega_ * std::sin(omega_ * t));
        s.bodyAngularAccel = Vec3(0, 0, amplitude_ * omega_ * omega_ * std::cos(omega_ * t));
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::RateTable; }

  private:
    ProfileOptions o_;
    double amplitude_, omega_;
};

// Constant rate about one body axis from the base orientation: q(t) = q0 * exp(axis rate t).
class OneAxisTrajectory final : public Trajectory {
  public:
    explicit OneAxisTrajectory(const ProfileOptions& o)
        : o_(o), q0_(quat::fromEuler(o.rollRad, o.pitchRad, o.yawRad)) {
        axis_ = Vec3::Zero();
        axis_[(o.oneAxisIndex >= 0 && o.oneAxisIndex <= 2) ? o.oneAxisIndex : 2] = 1.0;
    }
    TruthState at(double t) const override {
        TruthState s = atSite(t, o_.site);
        // Reduce the angle to one turn so the rotation vector stays exact for long runs.
        const double angle = std::remainder(o_.oneAxisRateRadS * t, 2 * kPi);
        s.attitude =
            quat::normalized(quat::multiply(q0_, quat::fromRotationVector<double>(axis_ * angle)));
        s.bodyRate = axis_ * o_.oneAxisRateRadS;
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::OneAxis; }

  private:
    ProfileOptions o_;
    quat::Quat<double> q0_;
    Vec3 axis_;
};

// A calibration dance: roll turns continuously, pitch swings to +-85 deg, yaw wanders and turns.
// The periods are mutually incommensurate so the body directions of gravity and of the field
// sweep the whole sphere. Body rate from the Euler rates (inverse of eq. 7, never singular).
class TumbleTrajectory final : public Trajectory {
  public:
    explicit TumbleTrajectory(const ProfileOptions& o) : o_(o), k_(o.tumbleSpeedScale) {}
    TruthState at(double t) const override {
        TruthState s = atSite(t, o_.site);
        s.attitude = attitude(t);
        s.bodyRate = rate(t);
        const double h = 1e-5;
        s.bodyAngularAccel = (rate(t + h) - rate(t - h)) / (2 * h);
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::Tumble; }

  private:
    static constexpr double kRollRate = 2 * kPi / 5.0;  // rad/s
    static constexpr double kPitchAmp = units::degToRad(85.0);
    static constexpr double kPitchOmega = 2 * kPi / 13.0;
    static constexpr double kYawAmp = units::degToRad(60.0);
    static constexpr double kYawOmega = 2 * kPi / 17.0;
    static constexpr double kYawTurnRate = 2 * kPi / 40.0;

    std::array<double, 6> angles(double t) const {  // roll, pitch, yaw and their rates
        const double u = k_ * t;
        return {o_.rollRad + kRollRate * u,
                kPitchAmp * std::sin(kPitchOmega * u),
                o_.yawRad + kYawAmp * std::sin(kYawOmega * u) + kYawTurnRate * u,
                k_ * kRollRate,
                k_ * kPitchAmp * kPitchOmega * std::cos(kPitchOmega * u),
                k_ * (kYawAmp * kYawOmega * std::cos(kYawOmega * u) + kYawTurnRate)};
    }
    quat::Quat<double> attitude(double t) const {
        const auto a = angles(t);
        return quat::normalized(quat::fromEuler(a[0], a[1], a[2]));
    }
    Vec3 rate(double t) const {
        const auto a = angles(t);
        const double sr = std::sin(a[0]), cr = std::cos(a[0]);
        const double sp = std::sin(a[1]), cp = std::cos(a[1]);
        return Vec3(a[3] - a[5] * sp, a[4] * cr + a[5] * cp * sr, -a[4] * sr + a[5] * cp * cr);
    }
    ProfileOptions o_;
    double k_;
};

// A square loop with rounded corners: every side is the same straight + 90 deg turn, so the loop
// closes exactly (four copies of one side's displacement rotated by 90 deg sum to zero).
class DriveTrajectory final : public Trajectory {
  public:
    explicit DriveTrajectory(const ProfileOptions& o)
        : o_(o),
          side_(o.driveStraightS + o.driveTurnS),
          turnSign_(o.driveTurnRight ? 1.0 : -1.0),
          frame_(o.site.latDeg, o.site.lonDeg, o.site.altM) {
        const int n = static_cast<int>(std::ceil(side_ / kTableStep));
        table_.assign(n + 1, Vec3::Zero());
        for (int i = 0; i < n; ++i) {
            const double a = i * kTableStep, b = std::min(side_, (i + 1) * kTableStep);
            table_[i + 1] = table_[i] + integrateSide(a, b);
        }
        sideDisplacement_ = table_[n];
        // Start from rest along the initial course: a flat-top acceleration over driveStartRampS
        // whose plateau reaches cruise speed.
        startJerkS_ = std::min(std::max(o.driveStartJerkS, 1e-3), 0.5 * o.driveStartRampS);
        startAccel_ = o.driveCruiseSpeedMps / (o.driveStartRampS - startJerkS_);
        rampDistance_ =
            startAccel_ *
            flatTopDoubleIntegral(o.driveStartRampS, 0, o.driveStartRampS, startJerkS_).v;
    }

    TruthState at(double time) const override {
        TruthState s = atSite(time, o_.site);
        const double t = time - o_.driveStartDelayS;  // standing still before that
        double speed = 0, accel = 0, headingRel = 0, yawRate = 0, yawAccel = 0;
        Jet pitch;
        Vec3 posNed = Vec3::Zero();
        const double psi0 = o_.driveInitialCourseRad;
        const double ramp = o_.driveStartRampS;
        if (t < ramp) {
            // Pulling away: acceleration startAccel_ times a flat top; pitch follows it.
            const double tt = std::max(t, 0.0);
            const Jet x = startAccel_ * flatTopDoubleIntegral(tt, 0, ramp, startJerkS_);
            speed = x.d;
            accel = x.dd;
            pitch = (o_.driveStartPitchPerAccel * startAccel_) * flatTop(tt, 0, ramp, startJerkS_);
            posNed = Vec3(x.v * std::cos(psi0), x.v * std::sin(psi0), 0);
        } else {
            const double u = t - ramp;
            const long sideIndex = static_cast<long>(std::floor(u / side_));
            const double tau = u - sideIndex * side_;
            sideState(tau, speed, accel, headingRel, yawRate, yawAccel);
            // Completed sides: sum of the side displacement rotated by 0, 90, 180, 270 deg, ...
            Vec3 pos(rampDistance_, 0, 0);
            for (long j = 0; j < sideIndex % 4; ++j) pos += rotate(sideDisplacement_, j);
            pos += rotate(localDisplacement(tau), sideIndex % 4);
            posNed = rotate(pos, 0, psi0);
            headingRel += turnSign_ * (kPi / 2) * static_cast<double>(sideIndex % 4);
        }
        const double psi = psi0 + headingRel;
        const double c = std::cos(psi), sn = std::sin(psi);
        // Yaw and pitch never change together (pitch only while pulling away, straight ahead).
        const EulerKinematics k = eulerKinematics(Jet{}, pitch, Jet{psi, yawRate, yawAccel});
        s.attitude = k.attitude;
        s.bodyRate = k.bodyRate;
        s.bodyAngularAccel = k.bodyAngularAccel;
        s.velocityNed = Vec3(speed * c, speed * sn, 0);
        s.linearAccelNed =
            Vec3(accel * c - speed * yawRate * sn, accel * sn + speed * yawRate * c, 0);
        double lat = 0, lon = 0, h = 0;
        frame_.Reverse(posNed[1], posNed[0], -posNed[2], lat, lon, h);
        s.latDeg = lat;
        s.lonDeg = lon;
        s.altM = h;
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::Drive; }

  private:
    static constexpr double kTableStep = 0.01;  // s

    // Within one side (tau from 0 to side_): speed, its derivative, heading from the side's start,
    // yaw rate and yaw acceleration.
    void sideState(double tau, double& v, double& dv, double& psi, double& r, double& dr) const {
        const double ts = o_.driveStraightS, tt = o_.driveTurnS;
        const double vc = o_.driveCruiseSpeedMps, vt = o_.driveTurnSpeedMps;
        if (tau < ts) {
            v = vc;
            dv = 0;
            psi = 0;
            r = 0;
            dr = 0;
            return;
        }
        const double x = tau - ts, w = 2 * kPi / tt;
        v = vc - (vc - vt) * 0.5 * (1 - std::cos(w * x));
        dv = -(vc - vt) * 0.5 * w * std::sin(w * x);
        const double k = turnSign_ * (kPi / 2) / tt;
        psi = k * (x - std::sin(w * x) / w);
        r = k * (1 - std::cos(w * x));
        dr = k * w * std::sin(w * x);
    }
    Vec3 velocityLocal(double tau) const {
        double v, dv, psi, r, dr;
        sideState(tau, v, dv, psi, r, dr);
        return Vec3(v * std::cos(psi), v * std::sin(psi), 0);
    }
    // Composite Simpson on [a, b] with 4 panels (b - a <= 10 ms: error far below 1e-9 m).
    Vec3 integrateSide(double a, double b) const {
        const int n = 4;
        const double h = (b - a) / n;
        Vec3 sum = velocityLocal(a) + velocityLocal(b);
        for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * velocityLocal(a + i * h);
        return sum * (h / 3);
    }
    Vec3 localDisplacement(double tau) const {
        const int i =
            std::min(static_cast<int>(tau / kTableStep), static_cast<int>(table_.size()) - 1);
        return table_[i] + integrateSide(i * kTableStep, tau);
    }
    Vec3 rotate(const Vec3& v, long quarterTurns, double extra = 0) const {
        const double a = turnSign_ * (kPi / 2) * static_cast<double>(quarterTurns) + extra;
        const double c = std::cos(a), s = std::sin(a);
        return Vec3(v[0] * c - v[1] * s, v[0] * s + v[1] * c, v[2]);
    }

    ProfileOptions o_;
    double side_, turnSign_;
    GeographicLib::LocalCartesian frame_;
    std::vector<Vec3> table_;
    Vec3 sideDisplacement_ = Vec3::Zero();
    double rampDistance_ = 0;
    double startJerkS_ = 0.4, startAccel_ = 3.0;
};

}  // namespace

std::optional<ProfileKind> parseProfileKind(std::string_view name) {
    if (name == "static") return ProfileKind::Static;
    if (name == "ratetable") return ProfileKind::RateTable;
    if (name == "tumble") return ProfileKind::Tumble;
    if (name == "drive") return ProfileKind::Drive;
    if (name == "oneaxis") return ProfileKind::OneAxis;
    if (name == "translation") return ProfileKind::Translation;
    if (name == "fastrotation") return ProfileKind::FastRotation;
    if (name == "magdisturbance") return ProfileKind::MagDisturbance;
    if (name == "vibration") return ProfileKind::Vibration;
    return std::nullopt;
}

const char* profileName(ProfileKind kind) {
    switch (kind) {
        case ProfileKind::Static:
            return "static";
        case ProfileKind::RateTable:
            return "ratetable";
        case ProfileKind::Tumble:
            return "tumble";
        case ProfileKind::Drive:
            return "drive";
        case ProfileKind::OneAxis:
            return "oneaxis";
        case ProfileKind::Translation:
            return "translation";
        case ProfileKind::FastRotation:
            return "fastrotation";
        case ProfileKind::MagDisturbance:
            return "magdisturbance";
        case ProfileKind::Vibration:
            return "vibration";
    }
    return "unknown";
}

const std::vector<ProfileKind>& allProfileKinds() {
    static const std::vector<ProfileKind> kinds = {
        ProfileKind::Static,       ProfileKind::RateTable,      ProfileKind::Tumble,
        ProfileKind::Drive,        ProfileKind::OneAxis,        ProfileKind::Translation,
        ProfileKind::FastRotation, ProfileKind::MagDisturbance, ProfileKind::Vibration};
    return kinds;
}

std::unique_ptr<Trajectory> makeTrajectory(ProfileKind kind, const ProfileOptions& options) {
    switch (kind) {
        case ProfileKind::Static:
            return std::make_unique<StaticTrajectory>(options);
        case ProfileKind::RateTable:
            return std::make_unique<RateTableTrajectory>(options);
        case ProfileKind::Tumble:
            return std::make_unique<TumbleTrajectory>(options);
        case ProfileKind::Drive:
            return std::make_unique<DriveTrajectory>(options);
        case ProfileKind::OneAxis:
            return std::make_unique<OneAxisTrajectory>(options);
        case ProfileKind::Translation:
            return makeTranslationTrajectory(options);
        case ProfileKind::FastRotation:
            return makeFastRotationTrajectory(options);
        case ProfileKind::MagDisturbance:
            return makeMagDisturbanceTrajectory(options);
        case ProfileKind::Vibration:
            return makeVibrationTrajectory(options);
    }
    return std::make_unique<StaticTrajectory>(options);
}

}  // namespace imu::sim
