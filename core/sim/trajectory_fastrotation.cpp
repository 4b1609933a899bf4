// fastrotation: swings, chops and twists of a hand-held stick, out from a rest attitude and back,
// with rests between (figures in trajectory_profiles.hpp).
//
// During a gesture q(t) = q0 * exp(a theta1(t)) * exp(b theta2(t)) with fixed unit axes a, b (body
// axes of the rest attitude and of the swung stick) and analytic angle jets. Then, with
// R2 = R(exp(b theta2)):
//   body rate  w = R2^T a theta1' + b theta2'
//   its rate   dw/dt = R2^T a theta1'' - (b theta2') x (R2^T a theta1') + b theta2''
// Every gesture ends with both angles back at 0, so the cycle is periodic.
#include <Eigen/Geometry>
#include <GeographicLib/LocalCartesian.hpp>
#include <array>
#include <cmath>
#include <vector>

#include "sim/motion_jet.hpp"
#include "sim/trajectory_profiles.hpp"

namespace imu::sim {
namespace {

using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;
constexpr double kCycleS = 30.0;

// One stroke of a swing: the rate rises with a raised cosine over rise to peakRate, holds for
// hold, and stops with a raised cosine over stop (sharp: tens of ms). Angle from 0 to
// peakRate (rise/2 + hold + stop/2), held afterwards.
struct Stroke {
    double t0, peakRate, rise, hold, stop;
    double duration() const { return rise + hold + stop; }
    double angle() const { return peakRate * (0.5 * rise + hold + 0.5 * stop); }
    Jet at(double t) const {
        if (t < t0) return {};
        const double tau = t - t0, W = peakRate;
        if (tau < rise) {
            const double k = kJetPi / rise;
            return {0.5 * W * (tau - std::sin(k * tau) / k), 0.5 * W * (1 - std::cos(k * tau)),
                    0.5 * W * k * std::sin(k * tau)};
        }
        if (tau < rise + hold) return {W * (0.5 * rise + tau - rise), W, 0};
        const double x = tau - rise - hold;
        if (x < stop) {
            const double k = kJetPi / stop;
            return {W * (0.5 * rise + hold + 0.5 * (x + std::sin(k * x) / k)),
                    0.5 * W * (1 + std::cos(k * x)), -0.5 * W * k * std::sin(k * x)};
        }
        return {angle(), 0, 0};
    }
};

// A gesture: strokes about axis a (theta1) and axis b (theta2) during [start, end); the strokes
// about each axis sum to zero so both angles are back at 0 by `end`.
struct Gesture {
    double start, end;
    Vec3 a, b;
    std::vector<Stroke> strokes1, strokes2;
    // Optional wrist shake about a: theta1 += amp hann(start, end) sin(2 pi f (t - start)).
    double shakeAmp = 0, shakeHz = 0;
};

// A stroke and its exact return: out with rate +W, hold `pause`, back with -W, same timing.
void outAndBack(std::vector<Stroke>& s, double t0, double W, double rise, double hold, double stop,
                double pause) {
    s.push_back({t0, W, rise, hold, stop});
    s.push_back({t0 + rise + hold + stop + pause, -W, rise, hold, stop});
}

std::vector<Gesture> makeGestures() {
    std::vector<Gesture> g;
    const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    // 2-3.5 s: a horizontal swing about z: 7 rad/s, stop in 45 ms (244 rad/s^2), 81 deg, back.
    {
        Gesture e{2.0, 3.6, z, x, {}, {}};
        outAndBack(e.strokes1, 2.0, 7.0, 0.20, 0.08, 0.045, 0.35);
        g.push_back(e);
    }
    // 5-6.5 s: a chop about y (nose down, then up): 6.5 rad/s, stop in 40 ms (255 rad/s^2).
    {
        Gesture e{5.0, 6.6, y, x, {}, {}};
        outAndBack(e.strokes1, 5.0, -6.5, 0.15, 0.10, 0.040, 0.40);
        g.push_back(e);
    }
    // 8-9.8 s: a wrist twist about the stick (x): 7 rad/s, 94 deg, stop in 50 ms (220 rad/s^2).
    {
        Gesture e{8.0, 9.8, x, z, {}, {}};
        outAndBack(e.strokes1, 8.0, 7.0, 0.12, 0.15, 0.050, 0.50);
        g.push_back(e);
    }
    // 11.5-13.5 s: a swing about z with a twist about the stick at the same time (axes change
    // during the motion): 6 and 3.5 rad/s (6.95 rad/s together), staggered.
    {
        Gesture e{11.5, 13.5, z, x, {}, {}};
        outAndBack(e.strokes1, 11.5, -6.0, 0.18, 0.12, 0.045, 0.40);
        outAndBack(e.strokes2, 11.58, 3.5, 0.15, 0.10, 0.050, 0.45);
        g.push_back(e);
    }
    // 15.5-18 s: back-and-forth about a diagonal axis, three sharp strokes (out, back past the
    // start, back to the start): 7 rad/s, stops in 40 ms (275 rad/s^2).
    {
        const Vec3 d = Vec3(0.0, 0.6, 0.8);
        Gesture e{15.5, 18.0, d, x, {}, {}};
        const Stroke out{15.5, 7.0, 0.14, 0.06, 0.04};  // 60 deg
        // Twice the angle back: the hold grows by the single stroke's angle / rate.
        const Stroke back{out.t0 + out.duration() + 0.15, -7.0, 0.14, 0.06 + out.angle() / 7.0,
                          0.04};
        const Stroke in{back.t0 + back.duration() + 0.15, 7.0, 0.14, 0.06, 0.04};
        e.strokes1 = {out, back, in};
        g.push_back(e);
    }
    // 20-23 s: a wrist shake about an axis between y and z, 2 Hz, +-30 deg (6.7 rad/s), with a
    // slow twist about the stick (1.5 rad/s, 60 deg and back).
    {
        const Vec3 d = Vec3(0.0, 0.8, -0.6);
        Gesture e{20.0, 23.0, d, x, {}, {}};
        e.shakeAmp = 0.53;
        e.shakeHz = 2.0;
        outAndBack(e.strokes2, 20.3, 1.5, 0.3, 0.4, 0.3, 0.5);
        g.push_back(e);
    }
    // 25-27 s: a big swing about z through 150 deg and back with hard stops (7 rad/s held for
    // 250 ms), then rest to the end of the cycle.
    {
        Gesture e{25.0, 27.2, z, y, {}, {}};
        outAndBack(e.strokes1, 25.0, 7.0, 0.20, 0.25, 0.045, 0.5);
        g.push_back(e);
    }
    return g;
}

class FastRotationTrajectory final : public Trajectory {
  public:
    explicit FastRotationTrajectory(const ProfileOptions& o)
        : o_(o),
          q0_(quat::normalized(quat::fromEuler(o.rollRad, o.pitchRad, o.yawRad))),
          lever_(o.fastRotationLeverArmM, 0, 0),
          restLever_(quat::rotateBodyToEarth(q0_, lever_)),
          gestures_(makeGestures()),
          frame_(o.site.latDeg, o.site.lonDeg, o.site.altM) {}

    TruthState at(double t) const override {
        TruthState s;
        s.t = t;
        const double u = t - kCycleS * std::floor(t / kCycleS);
        Quat q = q0_;
        Vec3 w = Vec3::Zero(), dw = Vec3::Zero();
        for (const Gesture& g : gestures_) {
            if (u < g.start || u >= g.end) continue;
            Jet th1, th2;
            for (const Stroke& k : g.strokes1) th1 += k.at(u);
            for (const Stroke& k : g.strokes2) th2 += k.at(u);
            if (g.shakeAmp != 0)
                th1 += g.shakeAmp *
                       (hannBurst(u, g.start, g.end - g.start) * sinWave(u, g.start, g.shakeHz));
            const Quat q2 = quat::fromRotationVector<double>(g.b * th2.v);
            q = quat::multiply(quat::multiply(q0_, quat::fromRotationVector<double>(g.a * th1.v)),
                               q2);
            const Vec3 a2 = quat::rotateEarthToBody(q2, g.a);  // R2^T a
            const Vec3 w1 = a2 * th1.d, w2 = g.b * th2.d;
            w = w1 + w2;
            dw = a2 * th1.dd - w2.cross(w1) + g.b * th2.dd;
            break;
        }
        s.attitude = quat::normalized(q);
        s.bodyRate = w;
        s.bodyAngularAccel = dw;
        // The sensor on the stick, lever_ from the pivot (fixed at the origin).
        const quat::Mat3<double> r = quat::toRotationMatrix(s.attitude);
        s.velocityNed = r * w.cross(lever_);
        s.linearAccelNed = r * (dw.cross(lever_) + w.cross(w.cross(lever_)));
        const Vec3 ned = r * lever_ - restLever_;  // zero at rest in the rest attitude
        frame_.Reverse(ned[1], ned[0], -ned[2], s.latDeg, s.lonDeg, s.altM);
        return s;
    }
    ProfileKind kind() const override { return ProfileKind::FastRotation; }

  private:
    ProfileOptions o_;
    Quat q0_;
    Vec3 lever_, restLever_;
    std::vector<Gesture> gestures_;
    GeographicLib::LocalCartesian frame_;
};

}  // namespace

std::unique_ptr<Trajectory> makeFastRotationTrajectory(const ProfileOptions& options) {
    return std::make_unique<FastRotationTrajectory>(options);
}

}  // namespace imu::sim
