#pragma once
// Heading error a calibration leaves over a level 360 deg turn, computed against a model of the
// sensor's true distortion (e.g. the full ellipsoid fit standing in for the truth).
#include <Eigen/Core>
#include <functional>

#include "calibration/ellipsoid_fit.hpp"

namespace imu::calibration {

struct HeadingErrorStats {
    double rmsRad = 0;
    double maxAbsRad = 0;
    double meanRad = 0;  // the constant part (a pure offset)
};

using Correction = std::function<Eigen::Vector3d(const Eigen::Vector3d& raw)>;

// Magnetic heading of a level body (FRD) from its field reading: psi = atan2(-y, x).
double levelHeading(const Eigen::Vector3d& calibratedField);

// For headings 0, 360/steps, ... the level body sees (H cos psi, -H sin psi, Z) of a field of
// strength truth.fieldStrength and dip inclinationRad; the sensor reads truth.distort() of it,
// `correct` calibrates that, and the heading of the result is compared with psi.
HeadingErrorStats levelTurnHeadingError(const EllipsoidModel& truth, const Correction& correct,
                                        double inclinationRad, int steps = 360);

}  // namespace imu::calibration
