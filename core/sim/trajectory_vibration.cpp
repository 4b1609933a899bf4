// vibration: a level-ish board on a vibrating support, then tapped (figures in
// trajectory_profiles.hpp). Displacements are fractions of a millimetre; the accelerations are
// their exact second derivatives. The 100 Hz sampler sees 20-45 Hz as it is (below Nyquist), as an
// ADXL345 at 100 Hz output rate (50 Hz bandwidth) would.
#include <GeographicLib/LocalCartesian.hpp>
#include <array>
#include <cmath>

#include "math/units.hpp"
#include "sim/motion_jet.hpp"
#include "sim/trajectory_profiles.hpp"

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
constexpr double kG = units::kStandardGravity;
constexpr double kCycleS = 60.0;

// A tap: a smooth knock of `peakG` lasting `durationS` along `dir` (earth frame), with an angular
// jolt of `joltRad` about roll and pitch.
struct Tap {
    double t0, durationS, peakG;
    std::array<double, 3> dir;
    double jolt;
};
constexpr std::array<Tap, 12> kTaps = {{
    {33.0, 0.020, 5.0, {0, 0, 1}, units::degToRad(0.3)},   // knocks on the table: vertical
    {34.3, 0.012, 8.0, {0, 0, -1}, units::degToRad(0.2)},  // 12 ms, 8 g
    {35.5, 0.030, 3.0, {1, 0, 0}, units::degToRad(0.4)},   // sideways flick
    {36.9, 0.015, 6.0, {0, 0, 1}, units::degToRad(0.3)},
    {38.1, 0.025, 4.0, {0, 1, 0}, units::degToRad(-0.3)},
    {39.4, 0.010, 7.0, {0.5, 0.5, 0.7}, units::degToRad(0.2)},  // 10 ms, 7 g
    {40.2, 0.020, 5.0, {0, 0, 1}, units::degToRad(-0.2)},       // a double tap
    {40.4, 0.020, 4.0, {0, 0, 1}, units::degToRad(0.2)},
    {42.0, 0.030, 3.5, {-1, 0.3, 0}, units::degToRad(0.4)},
    {43.6, 0.015, 6.0, {0, -0.6, 0.8}, units::degToRad(-0.3)},
    {45.0, 0.020, 5.0, {0, 0, -1}, units::degToRad(0.3)},
    {46.7, 0.012, 8.0, {0.7, 0, 0.7}, units::degToRad(-0.2)},
}};

// A linear chirp from f0 to f1 Hz over [t0, t0 + T): its phase jet.
Jet chirpPhase(double t, double t0, double T, double f0, double f1) {
    const double tau = t - t0, w0 = 2 * kJetPi * f0, dw = 2 * kJetPi * (f1 - f0) / T;
    return {w0 * tau + 0.5 * dw * tau * tau, w0 + dw * tau, dw};
}

// Displacement amplitude of a sinusoid of peak acceleration a at f Hz.
double amplitudeFor(double peakAccel, double f) {
    const double w = 2 * kJetPi * f;
    return peakAccel / (w * w);
}

class VibrationTrajectory final : public Trajectory {
  public:
    explicit VibrationTrajectory(const ProfileOptions& o)
        : o_(o), frame_(o.site.latDeg, o.site.lonDeg, o.site.altM) {}

    TruthState at(double t) const override {
        TruthState s;
        s.t = t;
        const double u = t - kCycleS * std::floor(t / kCycleS);
        Jet3 p;
        // Level-ish and almost still: 3 deg roll, -2 deg pitch, yaw drifting +-10 deg.
        Jet roll =
            Jet{o_.rollRad + units::degToRad(3), 0, 0} + units::degToRad(0.5) * sinWave(t, 0, 0.05);
        Jet pitch = Jet{o_.pitchRad - units::degToRad(2), 0, 0} +
                    units::degToRad(0.5) * sinWave(t, 0, 0.07, 1);
        Jet yaw = Jet{o_.yawRad, 0, 0} + units::degToRad(10) * sinWave(t, 0, 1 / 40.0);

        // 4-16 s: vertical sweep 20 -> 40 Hz at a constant 0.31 mm (0.5 -> 2 g), 1 s ramps.
        {
            const Jet env = flatTop(u, 4, 16, 1.0);
            const Jet ph = chirpPhase(u, 4, 12, 20, 40);
            p.z += amplitudeFor(0.5 * kG, 20) * (env * sin(ph));
            roll += units::degToRad(0.1) * (env * sin(Jet{ph.v + 0.5, ph.d, ph.dd}));
        }
        // 18-30 s: horizontal 33 Hz at 1.2 g and vertical 27 Hz at 0.8 g, with 45 Hz at 0.5 g
        // along a diagonal; 0.15 and 0.1 deg of angular vibration at 33 and 27 Hz.
        {
            const Jet env = flatTop(u, 18, 30, 1.0);
            p.x += amplitudeFor(1.2 * kG, 33) * (env * sinWave(u, 18, 33));
            p.z += amplitudeFor(0.8 * kG, 27) * (env * sinWave(u, 18, 27, 0.4));
            const Jet d45 = amplitudeFor(0.5 * kG, 45) * (env * sinWave(u, 18, 45, 1.1));
            p.x += 0.6 * d45;
            p.y += 0.8 * d45;
            pitch += units::degToRad(0.15) * (env * sinWave(u, 18, 33, 0.9));
            roll += units::degToRad(0.1) * (env * sinWave(u, 18, 27, 2.0));
        }
        // 33-47 s: taps.
        for (const Tap& k : kTaps) {
            if (u < k.t0 || u >= k.t0 + k.durationS) continue;
            const Jet x = tapPulse(u, k.t0, k.durationS, k.peakG * kG);
            p += along(Vec3(k.dir[0], k.dir[1], k.dir[2]).normalized(), x);
            // The same pulse shape scaled to the jolt angle: the pulse peaks at D = a / (4
            // (pi/T)^2).
            const double w = kJetPi / k.durationS;
            const double toAngle = k.jolt / (k.peakG * kG / (4 * w * w));
            roll += toAngle * x;
            pitch += (0.7 * toAngle) * x;
        }
        const EulerKinematics ek = eulerKinematics(roll, pitch, yaw);
        s.attitude = ek.attitude;
        s.bodyRate = ek.bodyRate;
        s.bodyAngularAccel = ek.bodyAngularAccel;
        s.velocityNed = p.rate();
        s.linearAccelNed = p.accel();
        const Vec3 ned = p.value();
        frame_.Reverse(ned[1], ned[0], -ned[2], s.latDeg, s.lonDeg, s.altM);
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::Vibration; }

  private:
    ProfileOptions o_;
    GeographicLib::LocalCartesian frame_;
};

}  // namespace

std::unique_ptr<Trajectory> makeVibrationTrajectory(const ProfileOptions& options) {
    return std::make_unique<VibrationTrajectory>(options);
}

}  // namespace imu::sim
