#pragma once
// Truth trajectories: analytic attitude and body rate at any time (exact to rounding).
//   auto traj = makeTrajectory(ProfileKind::Tumble, ProfileOptions{});
//   TruthState s = traj->at(1.25);
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "math/units.hpp"
#include "sim/mag_disturbance.hpp"
#include "sim/truth_state.hpp"

namespace imu::sim {

// The first five are the clean profiles the filter was tuned on; the last four are made to hurt
// it the way real hand-held recordings do (see trajectory_profiles.hpp for figures).
enum class ProfileKind {
    Static,
    RateTable,
    Tumble,
    Drive,
    OneAxis,
    Translation,
    FastRotation,
    MagDisturbance,
    Vibration
};

// "static", "ratetable", "tumble", "drive", "oneaxis", "translation", "fastrotation",
// "magdisturbance", "vibration".
std::optional<ProfileKind> parseProfileKind(std::string_view name);
const char* profileName(ProfileKind kind);
// All of them, in the order above (for loops in tests, benchmarks and usage texts).
const std::vector<ProfileKind>& allProfileKinds();

// Where the board is for the profiles that do not move (all but drive, which starts here).
// Default: Hanoi, 21.0285 N 105.8542 E, 10 m.
struct SitePosition {
    double latDeg = 21.0285;
    double lonDeg = 105.8542;
    double altM = 10.0;
};

struct ProfileOptions {
    SitePosition site;
    // static: the orientation (rad, aerospace Z-Y-X). Also the starting/base orientation of
    // oneaxis.
    double rollRad = 0, pitchRad = 0, yawRad = 0;

    // ratetable (paper section V): yaw(t) = yaw0 + A (1 - cos(w t)), from 0 to 2A, peak rate A w.
    double rateTableSpanRad = units::degToRad(60.0);       // 2A
    double rateTablePeakRateRadS = units::degToRad(10.0);  // A w

    // tumble: Euler angles roll = wr t, pitch = P sin(wp t), yaw = Y sin(wy t) + wy2 t; see .cpp.
    // speedScale multiplies every rate (1 = a dance of up to ~100 deg/s: roll 72 deg/s, pitch +-85
    // deg every 13 s, yaw wandering; about 96% of 100 equal-area cells of directions in 60 s).
    double tumbleSpeedScale = 1.0;

    // oneaxis: constant rate about one body axis (0 = x, 1 = y, 2 = z) starting from the
    // roll/pitch/yaw above; rotates full turns (a level 360 deg turn with axis 2).
    int oneAxisIndex = 2;
    double oneAxisRateRadS = units::degToRad(30.0);

    // drive: a square loop with rounded corners, level, heading = course. Each side: a straight at
    // cruise speed, then a 90 deg turn (yaw rate a raised cosine) at turn speed. Stands still for
    // driveStartDelayS, then pulls away like a car: the acceleration rises over driveStartJerkS
    // (a smooth step), holds, and falls again, reaching cruise speed driveStartRampS after the
    // start (6 m/s in 2.4 s: 3 m/s^2 for 2 s), while the body pitches nose-up on its suspension
    // by driveStartPitchPerAccel times the acceleration (0.5 deg per m/s^2: 1.5 deg).
    double driveCruiseSpeedMps = 6.0;
    double driveTurnSpeedMps = 4.0;
    double driveStraightS = 15.0;
    double driveTurnS = 6.0;
    double driveStartDelayS = 3.0;  // at rest (engine running) before pulling away
    double driveStartRampS = 2.4;   // 0 -> cruise speed; > 2 driveStartJerkS
    double driveStartJerkS = 0.4;
    double driveStartPitchPerAccel = units::degToRad(0.5);  // rad per m/s^2
    double driveInitialCourseRad = 0;                       // 0 = north
    bool driveTurnRight = true;

    // fastrotation: the sensor sits this far along body +x from the pivot (the hand), so swings
    // give it the centripetal and tangential acceleration a stick-mounted IMU feels. 0 = pivot.
    double fastRotationLeverArmM = 0.1;
};

class Trajectory {
  public:
    virtual ~Trajectory() = default;
    virtual TruthState at(double t) const = 0;
    virtual ProfileKind kind() const = 0;
    // Magnetic disturbances that belong to the profile (magdisturbance; periodic with the
    // profile's cycle) at a site whose undisturbed field is earthFieldNedUt. The Simulator adds
    // them to the sensor's Gy85Config::magDisturbances.
    virtual std::vector<MagDisturbance> magDisturbances(
        const quat::Vec3<double>& /*earthFieldNedUt*/) const {
        return {};
    }
};

std::unique_ptr<Trajectory> makeTrajectory(ProfileKind kind, const ProfileOptions& options = {});

}  // namespace imu::sim
