#pragma once
// An extra magnetic field near the board (a piece of iron, a magnet, a motor), earth frame NED.
// It acts during [startS, endS); with rampS > 0 it fades in over [startS, startS + rampS) and out
// over [endS - rampS, endS) with a raised cosine (an object brought close and taken away). With
// periodS > 0 the episode repeats every periodS from startS on (a profile's cycle), so a run of any
// length needs only one episode per visit in the cycle.
#include <algorithm>
#include <cmath>

#include "math/quaternion.hpp"

namespace imu::sim {

struct MagDisturbance {
    double startS = 0;
    double endS = 0;
    quat::Vec3<double> fieldNedUt = quat::Vec3<double>::Zero();
    double rampS = 0;    // 0: a step on and off
    double periodS = 0;  // 0: once; > 0: again at startS + k periodS (periodS >= endS - startS)
};

// The fraction of fieldNedUt present at time t: 0 outside [startS, endS), 1 between the ramps.
inline double magDisturbanceWeight(const MagDisturbance& d, double t) {
    if (d.periodS > 0 && t >= d.startS) t -= std::floor((t - d.startS) / d.periodS) * d.periodS;
    if (!(t >= d.startS && t < d.endS)) return 0.0;
    const double ramp = std::min(d.rampS, 0.5 * (d.endS - d.startS));
    if (!(ramp > 0)) return 1.0;
    const double x = std::min(t - d.startS, d.endS - t);
    if (x >= ramp) return 1.0;
    return 0.5 * (1 - std::cos(3.14159265358979323846 * x / ramp));
}

}  // namespace imu::sim
