// magdisturbance: gentle rotations while an iron object is brought close and taken away again
// (figures in trajectory_profiles.hpp). The disturbances are earth-frame fields with 1 s ramps
// (MagDisturbance::rampS); each is given as the disturbed field's strength factor and its change
// of dip and azimuth against the undisturbed field, so it means the same at any site.
#include <array>
#include <cmath>

#include "math/units.hpp"
#include "sim/motion_jet.hpp"
#include "sim/trajectory_profiles.hpp"

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
constexpr double kCycleS = 60.0;

struct Episode {
    double startS, endS;
    double strengthFactor;  // |disturbed| / |earth|
    double dipChangeRad;    // + = steeper (more downward)
    double azimuthChangeRad;
};

// Five visits of the iron object per cycle, 1 s ramps. Direction change between the undisturbed
// and the disturbed field at a dip of 32 deg (Hanoi): 12, 24, 35, 17, 10 deg.
constexpr double kRampS = 1.0;
constexpr std::array<Episode, 5> kEpisodes = {{
    {5.0, 12.0, 1.40, units::degToRad(10), units::degToRad(8)},
    {15.0, 21.0, 0.70, units::degToRad(-20), units::degToRad(15)},
    {25.0, 31.0, 1.60, units::degToRad(25), units::degToRad(-35)},
    // The hard case: the strength stays within 3 % (and within 5 % on the ramps) and the dip
    // within 3 deg, under the EKF's 10 % / 5 deg gates; only the innovation shows it.
    {35.0, 43.0, 1.03, units::degToRad(3), units::degToRad(20)},
    {47.0, 53.0, 0.80, units::degToRad(-5), units::degToRad(-10)},
}};

// The field of strength F, dip I and azimuth D (from north towards east), NED.
Vec3 fieldFromAngles(double F, double dip, double azimuth) {
    return Vec3(F * std::cos(dip) * std::cos(azimuth), F * std::cos(dip) * std::sin(azimuth),
                F * std::sin(dip));
}

class MagDisturbanceTrajectory final : public Trajectory {
  public:
    explicit MagDisturbanceTrajectory(const ProfileOptions& o) : o_(o) {}

    TruthState at(double t) const override {
        TruthState s;
        s.t = t;
        // Gentle, incommensurate swings: up to 5.7, 7.2 and 11 deg/s.
        const Jet roll = Jet{o_.rollRad, 0, 0} + units::degToRad(10) * sinWave(t, 0, 1 / 11.0);
        const Jet pitch = Jet{o_.pitchRad, 0, 0} + units::degToRad(8) * sinWave(t, 0, 1 / 7.0, 1.0);
        const Jet yaw = Jet{o_.yawRad, 0, 0} + units::degToRad(40) * sinWave(t, 0, 1 / 23.0);
        const EulerKinematics k = eulerKinematics(roll, pitch, yaw);
        s.attitude = k.attitude;
        s.bodyRate = k.bodyRate;
        s.bodyAngularAccel = k.bodyAngularAccel;
        s.latDeg = o_.site.latDeg;
        s.lonDeg = o_.site.lonDeg;
        s.altM = o_.site.altM;
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::MagDisturbance; }

    std::vector<MagDisturbance> magDisturbances(const Vec3& earth) const override {
        std::vector<MagDisturbance> out;
        const double F = earth.norm();
        if (!(F > 0)) return out;
        const double dip = std::asin(earth[2] / F);
        const double azimuth = std::atan2(earth[1], earth[0]);
        for (const Episode& e : kEpisodes) {
            const Vec3 disturbed = fieldFromAngles(F * e.strengthFactor, dip + e.dipChangeRad,
                                                   azimuth + e.azimuthChangeRad);
            out.push_back({e.startS, e.endS, disturbed - earth, kRampS, kCycleS});
        }
        return out;
    }

  private:
    ProfileOptions o_;
};

}  // namespace

std::unique_ptr<Trajectory> makeMagDisturbanceTrajectory(const ProfileOptions& options) {
    return std::make_unique<MagDisturbanceTrajectory>(options);
}

}  // namespace imu::sim
