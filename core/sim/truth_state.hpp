#pragma once
// The true motion of the simulated board at one instant. Earth frame NED, body frame FRD.
#include "math/quaternion.hpp"

namespace imu::sim {

struct TruthState {
    double t = 0;                                                      // s
    quat::Quat<double> attitude = quat::identity<double>();            // body-to-earth (NED <- FRD)
    quat::Vec3<double> bodyRate = quat::Vec3<double>::Zero();          // rad/s, body FRD
    quat::Vec3<double> bodyAngularAccel = quat::Vec3<double>::Zero();  // rad/s^2, body FRD
    quat::Vec3<double> linearAccelNed = quat::Vec3<double>::Zero();    // m/s^2, kinematic, NED
    quat::Vec3<double> velocityNed = quat::Vec3<double>::Zero();       // m/s, NED
    double latDeg = 0;                                                 // geodetic
    double lonDeg = 0;
    double altM = 0;  // above the WGS84 ellipsoid
};

}  // namespace imu::sim
