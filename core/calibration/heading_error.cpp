#include "calibration/heading_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace imu::calibration {

double levelHeading(const Eigen::Vector3d& calibratedField) {
    return std::atan2(-calibratedField[1], calibratedField[0]);
}

HeadingErrorStats levelTurnHeadingError(const EllipsoidModel& truth, const Correction& correct,
                                        double inclinationRad, int steps) {
    HeadingErrorStats stats;
    steps = std::max(steps, 1);
    const double h = truth.fieldStrength * std::cos(inclinationRad);
    const double z = truth.fieldStrength * std::sin(inclinationRad);
    double sum = 0, sumSq = 0;
    for (int k = 0; k < steps; ++k) {
        const double psi = 2 * std::numbers::pi * k / steps;
        const Eigen::Vector3d body(h * std::cos(psi), -h * std::sin(psi), z);
        const double estimate = levelHeading(correct(truth.distort(body)));
        const double error = std::remainder(estimate - psi, 2 * std::numbers::pi);
        sum += error;
        sumSq += error * error;
        stats.maxAbsRad = std::max(stats.maxAbsRad, std::abs(error));
    }
    stats.meanRad = sum / steps;
    stats.rmsRad = std::sqrt(sumSq / steps);
    return stats;
}

}  // namespace imu::calibration
