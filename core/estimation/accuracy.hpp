#pragma once
// Accuracy of an estimated attitude stream against truth: the truth is interpolated (slerp) at
// each estimate's time; errors of roll, pitch and yaw (wrapped to +-180 deg), and the split used
// by the orientation-estimation benchmarks: the error quaternion e = q_est * inv(q_true) (earth
// frame) as its total angle 2 acos|e_w|, its heading part (rotation about the earth vertical)
// 2 atan(|e_z / e_w|) and its inclination part (the rest) 2 acos(sqrt(e_w^2 + e_z^2)).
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
    ErrorStats total;                // angle of e, every compared sample
    ErrorStats heading;              // heading part of e (signed: + turns the estimate east)
    ErrorStats inclination;          // inclination part of e (>= 0)
    double headingOffset = 0;        // rad, mean heading removed (HeadingReference::Free)
    std::size_t compared = 0;        // samples inside the truth's time span after settling
    std::size_t nearGimbalLock = 0;  // left out of roll/yaw (|truth pitch| > 80 deg)
};

enum class HeadingReference {
    Absolute,  // the truth's heading is meaningful (simulator, a reference aligned to north)
    Free,      // the truth's heading is arbitrary (optical reference): the mean heading offset
               // over the scored run is removed from the truth before every error is computed
};

// The truth interpolated at an estimate's time, beside the estimate.
struct AttitudePair {
    quat::Quat<double> truth;
    quat::Quat<double> estimate;
};

// One pair per estimate inside the truth's time span, from (first estimate time + settleS) on.
std::vector<AttitudePair> pairWithTruth(const std::vector<AttitudeRecord>& truth,
                                        const std::vector<AttitudeRecord>& estimate,
                                        double settleS);

// settleS: estimates earlier than (first estimate time + settleS) are not scored.
AccuracyReport compareAttitudes(const std::vector<AttitudeRecord>& truth,
                                const std::vector<AttitudeRecord>& estimate, double settleS,
                                HeadingReference heading = HeadingReference::Absolute);

struct AccuracyRow {
    std::string label;
    AccuracyReport report;
};

// Table in degrees: label, RMS/mean/max of roll, pitch, yaw, RMS of the total angle.
std::string formatAccuracyTable(const std::vector<AccuracyRow>& rows);

}  // namespace imu::estimation
