// translation: the board is shaken and pushed around while its attitude barely changes
// (figures in trajectory_profiles.hpp).
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

#include "math/units.hpp"
#include "sim/motion_jet.hpp"
#include "sim/trajectory_profiles.hpp"

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
constexpr double kG = units::kStandardGravity;
constexpr double kCycleS = 60.0;

// Displacement amplitude of a sinusoid of peak acceleration a at f Hz.
double amplitudeFor(double peakAccel, double f) {
    const double w = 2 * kJetPi * f;
    return peakAccel / (w * w);
}

// A shaking burst: a sin^4 window times a sinusoid along a fixed direction.
Jet3 shake(double t, double t0, double T, const Vec3& dir, double f, double peakG) {
    const Jet s = smoothBurst(t, t0, T) * sinWave(t, t0, f);
    return along(dir.normalized(), amplitudeFor(peakG * kG, f) * s);
}

// A flat-top push of peak acceleration a over [t0, t0 + T) then the mirror braking over the next
// T: rest to rest, top speed a (T - ramp), displacement a (T - ramp) T.
Jet3 push(double t, double t0, double T, double ramp, const Vec3& dir, double peakG) {
    const Jet x = flatTopDoubleIntegral(t, t0, t0 + T, ramp) -
                  flatTopDoubleIntegral(t, t0 + T, t0 + 2 * T, ramp);
    return along(dir.normalized(), peakG * kG * x);
}

class TranslationTrajectory final : public Trajectory {
  public:
    explicit TranslationTrajectory(const ProfileOptions& o)
        : o_(o), frame_(o.site.latDeg, o.site.lonDeg, o.site.altM) {}

    TruthState at(double t) const override {
        TruthState s;
        s.t = t;
        const double u = t - kCycleS * std::floor(t / kCycleS);  // time in the cycle
        const Jet3 p = position(u);

        // Attitude: the base orientation with a slow wobble, plus a tilt wobble at the shaking
        // frequency while shaking (a hand does not hold the board perfectly still).
        Jet roll = Jet{o_.rollRad, 0, 0} + units::degToRad(1.0) * sinWave(t, 0, 0.37, 0.3);
        Jet pitch = Jet{o_.pitchRad, 0, 0} + units::degToRad(1.0) * sinWave(t, 0, 0.29, 1.1);
        Jet yaw = Jet{o_.yawRad, 0, 0} + units::degToRad(2.0) * sinWave(t, 0, 0.11, 2.0);
        roll += units::degToRad(2.0) * (smoothBurst(u, 3, 6) * sinWave(u, 3, 2.5, 0.7));
        pitch += units::degToRad(2.5) * (smoothBurst(u, 11, 5) * sinWave(u, 11, 3.0, 0.4));
        roll += units::degToRad(1.5) * (smoothBurst(u, 18, 8) * sinWave(u, 18, 3.1, 1.3));
        pitch += units::degToRad(2.0) * (smoothBurst(u, 36, 6) * sinWave(u, 36, 1.8, 0.2));
        yaw += units::degToRad(2.0) * (smoothBurst(u, 45, 7) * sinWave(u, 45, 2.2, 0.9));
        const EulerKinematics k = eulerKinematics(roll, pitch, yaw);
        s.attitude = k.attitude;
        s.bodyRate = k.bodyRate;
        s.bodyAngularAccel = k.bodyAngularAccel;

        s.velocityNed = p.rate();
        s.linearAccelNed = p.accel();
        const Vec3 ned = p.value();
        frame_.Reverse(ned[1], ned[0], -ned[2], s.latDeg, s.lonDeg, s.altM);
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::Translation; }

  private:
    // NED position in the cycle (metres from the start; back at 0 at the cycle's end).
    static Jet3 position(double u) {
        Jet3 p;
        // 0-3 s at rest.
        // 3-9 s: shaking north-south, 2.5 Hz, 2 g (+-8 cm).
        p += shake(u, 3, 6, Vec3(1, 0.1, 0), 2.5, 2.0);
        // 11-16 s: shaking up and down, 3 Hz, 1.5 g (+-4 cm).
        p += shake(u, 11, 5, Vec3(0, 0, 1), 3.0, 1.5);
        // 18-26 s: a Lissajous figure in a tilted plane: 2.2 Hz at 2.8 g and 3.1 Hz at 1.8 g, so
        // the direction of the acceleration turns all the time (up to 3.3 g).
        p += shake(u, 18, 8, Vec3(0.8, 0.6, 0.0), 2.2, 2.8);
        p += shake(u, 18, 8, Vec3(-0.5, 0.6, 0.62), 3.1, 1.8);
        // 27-29 s: a push north, 0.7 g for 1 s (0.25 s ramps), then the same braking: a few running
        // steps with the board, 5.2 m at up to 5.2 m/s; 31-33 s: back.
        p += push(u, 27, 1.0, 0.25, Vec3(1, 0, 0), 0.7);
        p += push(u, 31, 1.0, 0.25, Vec3(-1, 0, 0), 0.7);
        // 36-42 s: shaking along a diagonal, 1.8 Hz, 3.4 g (+-26 cm).
        p += shake(u, 36, 6, Vec3(1, 1, -1), 1.8, 3.4);
        // 45-52 s: back and forth at 2.2 Hz, 2.5 g, along a direction that turns through 180 deg
        // in the horizontal plane and tilts 30 deg.
        {
            const Jet w = smoothBurst(u, 45, 7) * sinWave(u, 45, 2.2);
            const double a = amplitudeFor(2.5 * kG, 2.2);
            const Jet phi = Jet{kJetPi * (u - 45) / 7, kJetPi / 7, 0};
            const double ct = std::cos(units::degToRad(30)), st = std::sin(units::degToRad(30));
            p += Jet3{(a * ct) * (w * cos(phi)), (a * ct) * (w * sin(phi)), (a * st) * w};
        }
        // 53-55.4 s: a longer, softer push east and slightly up (0.5 g for 1.2 s, 0.3 s ramps:
        // 5.3 m); 56.8-59.2 s: back. (Every push is followed by its mirror: position bounded.)
        p += push(u, 53.0, 1.2, 0.3, Vec3(0, 1, -0.1), 0.5);
        p += push(u, 56.8, 1.2, 0.3, Vec3(0, -1, 0.1), 0.5);
        return p;
    }

    ProfileOptions o_;
    GeographicLib::LocalCartesian frame_;
};

}  // namespace

std::unique_ptr<Trajectory> makeTranslationTrajectory(const ProfileOptions& options) {
    return std::make_unique<TranslationTrajectory>(options);
}

}  // namespace imu::sim
