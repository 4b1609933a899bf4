#pragma once
// Accuracy of an estimated attitude stream against truth: the truth is interpolated (slerp) at
// each estimate's time; errors of roll, pitch and yaw (wrapped to +-180 deg) and of the total
// rotation angle, after a settling time.
#include <cstddef>
#include <string>
#include <vector>

#include "estimation/filter_runner.hpp"

namespace imu::estimation {

struct ErrorStats {
    double rms = 0;   // rad
    double mean = 0;  // rad, signed (estimate - truth)
    double max = 0;   // rad, largest magnitude
    std::size_t count = 0;
};

struct AccuracyReport {
    ErrorStats roll, pitch, yaw;     // Euler differences; samples near +-90 deg pitch left out
    ErrorStats total;                // angle of q_truth^-1 q_est, every compared sample
    std::size_t compared = 0;        // samples inside the truth's time span after settling
    std::size_t nearGimbalLock = 0;  // left out of roll/yaw (|truth pitch| > 80 deg)
};

// settleS: estimates earlier than (first estimate time + settleS) are not scored.
AccuracyReport compareAttitudes(const std::vector<AttitudeRecord>& truth,
                                const std::vector<AttitudeRecord>& estimate, double settleS);

struct AccuracyRow {
    std::string label;
    AccuracyReport report;
};

// Table in degrees: label, RMS/mean/max of roll, pitch, yaw, RMS of the total angle.
std::string formatAccuracyTable(const std::vector<AccuracyRow>& rows);

}  // namespace imu::estimation
