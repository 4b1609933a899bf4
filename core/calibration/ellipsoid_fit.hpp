#pragma once
// Host-side magnetometer fits (Eigen, std::vector allowed here).
//   Full model:     calibrated = W (raw - b), W symmetric positive definite (soft iron), b hard
//   iron. Diagonal model: calibrated = S * raw + B per axis, the paper's eq. 1 form the firmware
//   holds
//                   (S = diag(W), B = -S * b).
// Both are normalised so det(W) = 1: the calibrated norm is then the field strength the sensor
// measures (geometric mean of the ellipsoid's semi-axes), comparable with the WMM.
// Algorithm: algebraic least-squares quadric fit (smallest eigenvector of the scatter matrix, on
// centred and scaled data) to start, then Levenberg-Marquardt on the geometric residuals
// r_i = |W (m_i - b)| - F, alternating with outlier rejection (|r - median| > k * 1.4826 * MAD).
#include <Eigen/Core>
#include <Eigen/LU>
#include <cstddef>
#include <string>
#include <vector>

#include "calibration/scale_bias.hpp"

namespace imu::calibration {

struct EllipsoidFitSettings {
    int maxIterations = 100;         // Levenberg-Marquardt iterations per outlier round
    int maxOutlierRounds = 6;        // refits after rejecting outliers
    double outlierMadFactor = 4.0;   // reject |r - median(r)| > k * 1.4826 * MAD
    double madFloorRelative = 2e-3;  // MAD never taken below this fraction of the field
    double stepTolerance = 1e-10;    // converged when the parameter step is this small (relative)
    std::size_t minSamples = 20;     // fewer inliers: TooFewSamples
    double minConditioning = 1e-4;   // scaled J^T J: smallest / largest singular value
};

enum class FitStatus {
    Ok,
    TooFewSamples,  // fewer than minSamples usable samples
    Degenerate,     // the samples do not determine an ellipsoid (e.g. all in one plane)
    NotConverged,   // Levenberg-Marquardt hit maxIterations
};
const char* toString(FitStatus status);

struct EllipsoidModel {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();        // b, hard iron, uT
    Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  // W, symmetric, det 1
    double fieldStrength = 0;                                // F, uT

    Eigen::Vector3d apply(const Eigen::Vector3d& raw) const { return softIron * (raw - offset); }
    // The raw reading that calibrates to `field` (inverse model, for simulations).
    Eigen::Vector3d distort(const Eigen::Vector3d& field) const {
        return softIron.inverse() * field + offset;
    }
};

// The per-axis S/B in the W (raw - b) form: W = diag(S), b = -B / S.
EllipsoidModel asEllipsoid(const ScaleBias& sb, double fieldStrength);

struct FitDiagnostics {
    FitStatus status = FitStatus::TooFewSamples;
    std::string message;  // why, when status != Ok
    int iterations = 0;   // Levenberg-Marquardt iterations, all rounds
    int outlierRounds = 0;
    std::size_t inliers = 0;
    std::size_t outliers = 0;
    std::vector<bool> inlier;          // per input sample
    double residualRmsMicroTesla = 0;  // RMS of |calibrated| - F over the inliers
    double residualRmsRelative = 0;    // the same divided by F
    double conditioning = 0;  // scaled J^T J at the solution, smallest / largest singular value
    bool ok() const { return status == FitStatus::Ok; }
};

struct EllipsoidFitResult {
    EllipsoidModel model;
    FitDiagnostics diagnostics;
};

struct DiagonalFitResult {
    ScaleBias model;           // S (det 1) and B in uT, eq. 1
    double fieldStrength = 0;  // F, uT: the calibrated norm
    FitDiagnostics diagnostics;
};

// Algebraic start only (exposed for tests): false when the quadric is not an ellipsoid.
bool algebraicEllipsoidFit(const std::vector<Eigen::Vector3d>& raw, EllipsoidModel& model);

EllipsoidFitResult fitEllipsoid(const std::vector<Eigen::Vector3d>& raw,
                                const EllipsoidFitSettings& settings = {});

// Best per-axis model. `start` (e.g. the full fit) seeds it; without one it starts from the
// samples' per-axis min/max.
DiagonalFitResult fitDiagonal(const std::vector<Eigen::Vector3d>& raw,
                              const EllipsoidFitSettings& settings = {},
                              const EllipsoidModel* start = nullptr);

}  // namespace imu::calibration
