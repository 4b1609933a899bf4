#pragma once
// Host-side magnetometer calibration run: screening (overflow, spikes), the paper's min/max S/B,
// the ellipsoid and diagonal fits, coverage, quality numbers and a verdict that says why and what
// to do. The verdict is Good only when every check passes.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "calibration/ellipsoid_fit.hpp"
#include "calibration/heading_error.hpp"
#include "calibration/paper_minmax.hpp"
#include "calibration/sphere_coverage.hpp"
#include "calibration/spike_filter.hpp"

namespace imu::calibration {

enum class MagCalMethod { MinMax, Ellipsoid, Both };
const char* toString(MagCalMethod method);

// The field the location should show (WMM), when known.
struct ExpectedField {
    double totalMicroTesla = 0;  // F
    double inclinationRad = 0;   // I, down positive
};

struct MagCalInput {
    std::vector<Eigen::Vector3d> mag;       // raw readings, uT, body FRD
    std::vector<bool> magValid;             // empty: all valid; false: overflow or flagged sample
    std::vector<Eigen::Vector3d> accel;     // specific force m/s^2 per sample, or empty
    std::optional<ExpectedField> expected;  // WMM at the location
};

// Every threshold of the verdict. Units in the names or comments.
struct MagQualitySettings {
    std::size_t minSamples = 150;        // samples left after screening
    CoverageSettings coverage{};         // cells (>= 80), samples per cell, face report
    double minCoverageFraction = 0.65;   // share of equal-area cells with samples
    double minAxisSpread = 0.2;          // std of the unit field direction along each body axis
    double minSampleThickness = 0.25;    // raw samples: thinnest / thickest std (1 = sphere)
    double maxOverflowFraction = 0.002;  // overflow samples / all samples
    double maxResidualRelative = 0.03;   // RMS(|calibrated| - F) / F
    double maxResidualMicroTesla = 1.6;  // the same in uT (ArduPilot accepts 16 mG)
    double maxFieldDeviation = 0.15;     // |F - F_wmm| / F_wmm
    double maxDipSpreadRad = 0.0524;     // 3 deg: robust std of the dip over static samples
    double maxDipErrorRad = 0.0873;      // 5 deg: median dip against the WMM inclination
    double staticAccelTolerance = 0.03;  // |a| within 3 % of g makes a sample static
    std::size_t minDipSamples = 20;      // fewer static samples: no dip check
    double maxPredictedHeadingErrorRad = 0.0349;  // 2 deg RMS over a level turn
    double defaultInclinationRad = 1.047;  // 60 deg when neither the WMM nor the dip is known
    SpikeFilterSettings<double> spikes{};  // spike screen
};

enum class MagVerdict {
    Good,
    TooFewSamples,
    Saturation,
    FitNotConverged,
    InsufficientCoverage,
    ResidualTooHigh,
    FieldFarFromModel,
    DipInconsistent,
    HeadingErrorTooHigh,
};
const char* toString(MagVerdict verdict);

struct MagIssue {
    MagVerdict verdict;
    std::string reason;  // what was measured against what limit
    std::string hint;    // what to do about it
};

struct DipCheck {
    std::size_t samples = 0;  // static samples used
    double medianRad = 0;
    double spreadRad = 0;  // 1.4826 * MAD
};

struct MagQuality {
    double fieldStrengthMicroTesla = 0;  // mean calibrated norm
    double residualRmsMicroTesla = 0;
    double residualRmsRelative = 0;
    std::optional<double> fieldDeviation;  // (F - F_wmm) / F_wmm
    std::optional<DipCheck> dip;
    double inclinationUsedRad = 0;            // for the heading predictions
    HeadingErrorStats predictedHeadingError;  // model error and residual combined
};

struct MagCalReport {
    MagCalMethod method = MagCalMethod::Both;
    std::size_t totalSamples = 0;
    std::size_t overflowSamples = 0;  // flagged invalid (HMC5883L -4096)
    std::size_t nonFiniteSamples = 0;
    std::size_t spikeSamples = 0;  // rejected by the spike screen
    std::size_t usedSamples = 0;

    AxisExtremes<double> extremes;  // robust per-axis min/max
    ScaleBias paper;                // eq. 2 as printed, eq. 3
    ScaleBias paperSymmetric;       // eq. 2 with S_x corrected
    bool paperValid = false;        // false: too few samples or unusable extremes, identity above
    MagQuality paperQuality;        // of `paper`

    EllipsoidFitResult ellipsoid;
    DiagonalFitResult diagonal;      // best S/B in eq. 1 form
    HeadingErrorStats diagonalCost;  // heading error of `diagonal` against the full model
    MagQuality ellipsoidQuality;

    CoverageReport coverage;
    // Shape of the raw sample cloud: std along its thinnest direction over std along its
    // thickest (about 0 when the board turned about one axis only), and that direction.
    double sampleThickness = 0;
    Eigen::Vector3d thinnestDirection = Eigen::Vector3d::UnitZ();
    MagVerdict verdict = MagVerdict::TooFewSamples;
    std::vector<MagIssue> issues;  // every failed check, verdict = issues[0]

    bool good() const { return verdict == MagVerdict::Good; }
    // The quality figures of the result the method delivers.
    const MagQuality& quality() const {
        return method == MagCalMethod::MinMax ? paperQuality : ellipsoidQuality;
    }
};

MagCalReport calibrateMagnetometer(const MagCalInput& input,
                                   MagCalMethod method = MagCalMethod::Both,
                                   const MagQualitySettings& settings = {},
                                   const EllipsoidFitSettings& fitSettings = {});

}  // namespace imu::calibration
