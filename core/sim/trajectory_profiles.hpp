#pragma once
// The profiles made to hurt the filter (issue 12): what real hand-held recordings do and the clean
// profiles never did. Each repeats with a fixed cycle and is analytic: attitude, body rate, body
// angular acceleration, position, velocity and linear acceleration are exact derivatives of each
// other (built from sim/motion_jet.hpp).
//
// Figures they are modelled on: 21 hand-held T-stick recordings (RepoIMU, 100 Hz, 90 s each,
// Xsens-class IMU), measured by hand. Slow trials: |gyro| up to 0.8-1.6 rad/s, | |a| - g | below
// 0.5 g. Fast rotation trials: |gyro| up to 7.6-8.2 rad/s (99th percentile 6-7.3), angular
// acceleration (3-sample smoothed) 99th percentile 55-80 rad/s^2 and peaks 130-225 rad/s^2, with
// | |a| - g | up to 2-6 g from the lever arm. Shaking trials: | |a| - g | 99th percentile 1.9-3.6
// g, peaks 2.8-6.1 g, 17-21 s of the 90 s above 0.3 g in bursts of up to 0.3-0.7 s, dominant
// shaking frequencies 1.5-3.5 Hz. The shaking and lever-arm figures are lower bounds of the
// linear acceleration (| |a| - g | <= |a_lin|).
//
// translation (60 s cycle): nearly constant attitude (a wobble of 1-2 deg, up to 2.5 deg more at
//   the shaking frequency while shaking; within 6 deg of the start) while the board is shaken in
//   smoothly windowed bursts of 5-8 s (1.8-3.1 Hz, 1.5-3.4 g; fixed, Lissajous and turning
//   directions) and pushed rest-to-rest with flat-top accelerations (0.7 g for 1 s, 0.5 g for
//   1.2 s: a few running steps, 5 m and back). 18 s of the 60 at >= 0.5 g, peak 3.4 g.
// fastrotation (30 s cycle): swings, chops and twists of a hand-held stick from a rest attitude and
//   back: rates up to 7 rad/s about changing axes (z, y, x, a diagonal, swing + twist at once, a
//   2 Hz wrist shake), each stopping sharply (peak angular acceleration 220-275 rad/s^2), with
//   rests of 1-2 s between (22 s of the 30 at rest). The sensor sits fastRotationLeverArmM
//   (0.1 m) along +x from the pivot: up to 2.8 g of linear acceleration on the stops.
// magdisturbance (60 s cycle): gentle rotations (roll +-10, pitch +-8, yaw +-40 deg, below
//   15 deg/s) while an iron object is brought close five times for 6-8 s, ramped in and out over
//   1 s: strength +40, -30, +60, -20 % with direction changes of 12, 24, 35 and 10 deg, and one
//   (35-43 s) whose strength stays within 3 % while the direction turns by 17 deg (dip by 3 deg).
// vibration (60 s cycle): a level-ish board (3 deg roll, -2 deg pitch) on a vibrating support: a
//   vertical 20 -> 40 Hz sweep of constant 0.31 mm amplitude (0.5 -> 2 g, 4-16 s), then 33 Hz
//   horizontal at 1.2 g, 27 Hz vertical at 0.8 g and 45 Hz diagonal at 0.5 g with 0.1-0.15 deg of
//   angular vibration (18-30 s), then twelve sharp taps (10-30 ms, 3-8 g, vertical, horizontal
//   and oblique, each with a 0.2-0.4 deg angular jolt; 33-47 s).
#include <memory>

#include "sim/trajectory.hpp"

namespace imu::sim {

std::unique_ptr<Trajectory> makeTranslationTrajectory(const ProfileOptions& options);
std::unique_ptr<Trajectory> makeFastRotationTrajectory(const ProfileOptions& options);
std::unique_ptr<Trajectory> makeMagDisturbanceTrajectory(const ProfileOptions& options);
std::unique_ptr<Trajectory> makeVibrationTrajectory(const ProfileOptions& options);

}  // namespace imu::sim
