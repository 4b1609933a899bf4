#pragma once
// A magnetometer calibration as a JSON file: the S/B chosen for the firmware, both methods'
// results and quality figures, coverage, the verdict, location, date, WMM field and every raw
// sample, so a file can be re-fitted later (imustation-cli magcal --in cal.json) or written to a
// device. The schema (every member, unit and frame) is docs/calibration-file.md. Written by
// `imustation-cli magcal --json`, `imustation-cli calibrate --out` and the GUI wizard's export;
// read by magcal --in, the wizard's import and calibrate. The reader says where and what is wrong
// ("$.chosen.S: expected an array of 3 numbers"); bad input is an error result, never a crash.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "calibration/mag_calibration.hpp"
#include "geo/result.hpp"

namespace imu::calibration {

// Which per-axis S/B the firmware gets (it holds eq. 1: M_hc = S * M_do + B).
enum class ScaleBiasSource { Paper, PaperSymmetric, Diagonal };
const char* toString(ScaleBiasSource source);  // "paper", "paper-symmetric", "diagonal"
std::optional<ScaleBiasSource> parseScaleBiasSource(std::string_view name);

ScaleBias chooseScaleBias(const MagCalReport& report, ScaleBiasSource source);

struct QualitySummary {
    double fieldMicroTesla = 0;
    double residualRmsMicroTesla = 0;
    double residualRmsRelative = 0;
    std::optional<double> fieldDeviation;  // (F - F_wmm) / F_wmm
    double predictedHeadingErrorRmsRad = 0;
    double predictedHeadingErrorMaxRad = 0;
    double inclinationUsedRad = 0;
    std::optional<DipCheck> dip;
};

struct IssueSummary {
    std::string verdict, reason, hint;
};

struct MissingFaceSummary {
    std::string face;  // "nose", "tail", ...
    double missingFraction = 0;
    std::string hint;
};

// The figures of a MagCalReport that go into the file.
struct CalibrationSummary {
    std::string method;
    std::string verdict;
    bool good = false;
    std::vector<IssueSummary> issues;
    std::size_t totalSamples = 0, usedSamples = 0, spikeSamples = 0, overflowSamples = 0;
    std::size_t nonFiniteSamples = 0;
    std::size_t badRows = 0;  // input rows that could not be read (CSV), set by the caller
    double coverageFraction = 0;
    int coverageCells = 0;
    double sampleThickness = 0;
    std::vector<MissingFaceSummary> missingFaces;
    Eigen::Vector3d minMicroTesla = Eigen::Vector3d::Zero(),
                    maxMicroTesla = Eigen::Vector3d::Zero();
    bool paperValid = false;
    ScaleBias paper, paperSymmetric, diagonal;
    QualitySummary paperQuality;
    std::string ellipsoidStatus;
    std::string ellipsoidMessage;  // why, when the status is not "ok"
    int ellipsoidIterations = 0;
    std::size_t ellipsoidInliers = 0, ellipsoidOutliers = 0;
    Eigen::Vector3d ellipsoidOffsetMicroTesla = Eigen::Vector3d::Zero();
    Eigen::Matrix3d ellipsoidSoftIron = Eigen::Matrix3d::Identity();
    double ellipsoidFieldMicroTesla = 0;
    QualitySummary ellipsoidQuality;
    std::string diagonalStatus;
    double diagonalHeadingCostRmsRad = 0, diagonalHeadingCostMaxRad = 0;
};
CalibrationSummary summarize(const MagCalReport& report);

struct CalibrationLocation {
    double latDeg = 0, lonDeg = 0, altM = 0;
};

struct CalibrationFile {
    int version = 1;
    std::string date;  // YYYY-MM-DD, empty when unknown
    std::optional<CalibrationLocation> location;
    std::optional<ExpectedField> wmm;
    int magGain = 1;  // HMC5883L GN of the recording
    ScaleBiasSource chosenSource = ScaleBiasSource::Paper;
    ScaleBias chosen;
    CalibrationSummary result;
    MagCalInput samples;  // raw (uT, m/s^2); samples.expected = wmm
};

CalibrationFile makeCalibrationFile(const MagCalReport& report, const MagCalInput& samples,
                                    ScaleBiasSource chosen);

std::string writeCalibrationJson(const CalibrationFile& file);
geo::Result<CalibrationFile> readCalibrationJson(std::string_view text);
// Errors name the file.
geo::Result<CalibrationFile> readCalibrationJsonFile(const std::string& path);
bool writeCalibrationJsonFile(const CalibrationFile& file, const std::string& path,
                              std::string* error = nullptr);

}  // namespace imu::calibration
