// imustation-cli magcal: magnetometer calibration from a recorded dance (the paper's min/max
// S/B, the ellipsoid fit, coverage, residuals and a verdict with its reason).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "args.hpp"
#include "calibration/cal_json.hpp"
#include "calibration/hmc5883l_scale.hpp"
#include "calibration/mag_calibration.hpp"
#include "command.hpp"
#include "io/imu_csv.hpp"
#include "magcal_text.hpp"
#include "math/units.hpp"

namespace {

namespace cal = imu::calibration;
using Eigen::Vector3d;

const char* kUsage =
    "usage: imustation-cli magcal --in FILE [--method minmax|ellipsoid|both]\n"
    "                             [--lat DEG --lon DEG [--alt M] --date YYYY-MM-DD]\n"
    "                             [--counts --gain GN] [--json] [--model-dir DIR]\n"
    "Calibrates the magnetometer from samples taken while turning the board through every\n"
    "orientation. Input: CSV t,mx,my,mz or t,gx,gy,gz,ax,ay,az,mx,my,mz (uT; '-' is stdin),\n"
    "or a calibration JSON exported by the wizard (its raw samples are fitted again; its\n"
    "location's WMM field is used unless --lat/--lon/--date are given).\n"
    "  --method M     minmax: the paper's per-axis S and B (eq. 1-3); ellipsoid: hard iron and\n"
    "                 full soft iron; both (default): both, the verdict judges the ellipsoid\n"
    "  --lat/--lon/--alt/--date  location and date: the field strength and dip are checked\n"
    "                 against the World Magnetic Model\n"
    "  --counts       mx,my,mz are raw HMC5883L counts (-4096 = overflow, rejected and counted)\n"
    "  --gain GN      HMC5883L gain 0..7 for --counts (1370 1090 820 660 440 390 330 230 LSB/G)\n"
    "  --json         one JSON object on stdout\n"
    "Exit code 0 when the verdict is good, 1 when it is not, 2 usage, 3 unreadable input.\n";

// A calibration JSON (the wizard's export) starts with '{'; a CSV never does.
bool looksLikeJson(const std::string& path) {
    if (path == "-") return false;
    std::ifstream in(path);
    char c = 0;
    while (in.get(c))
        if (c != ' ' && c != '\t' && c != '\r' && c != '\n') return c == '{';
    return false;
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("magcal", code, message);
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        out += c;
    }
    return out + "\"";
}
std::string jsonNumber(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}
std::string jsonVec(const Vector3d& v) {
    return "[" + jsonNumber(v[0]) + "," + jsonNumber(v[1]) + "," + jsonNumber(v[2]) + "]";
}
std::string jsonMat(const Eigen::Matrix3d& m) {
    return "[" + jsonVec(m.row(0).transpose()) + "," + jsonVec(m.row(1).transpose()) + "," +
           jsonVec(m.row(2).transpose()) + "]";
}

std::string jsonQuality(const cal::MagQuality& q) {
    std::string s =
        "{\"field_ut\":" + jsonNumber(q.fieldStrengthMicroTesla) +
        ",\"residual_rms_ut\":" + jsonNumber(q.residualRmsMicroTesla) +
        ",\"residual_rms_percent\":" + jsonNumber(100 * q.residualRmsRelative) +
        ",\"predicted_heading_error_rms_deg\":" +
        jsonNumber(imu::units::radToDeg(q.predictedHeadingError.rmsRad)) +
        ",\"predicted_heading_error_max_deg\":" +
        jsonNumber(imu::units::radToDeg(q.predictedHeadingError.maxAbsRad)) +
        ",\"inclination_used_deg\":" + jsonNumber(imu::units::radToDeg(q.inclinationUsedRad));
    if (q.fieldDeviation)
        s += ",\"field_deviation_percent\":" + jsonNumber(100 * *q.fieldDeviation);
    if (q.dip)
        s += ",\"dip\":{\"median_deg\":" + jsonNumber(imu::units::radToDeg(q.dip->medianRad)) +
             ",\"spread_deg\":" + jsonNumber(imu::units::radToDeg(q.dip->spreadRad)) +
             ",\"samples\":" + std::to_string(q.dip->samples) + "}";
    return s + "}";
}

void printJson(const cal::MagCalReport& r, const std::optional<cal::ExpectedField>& expected,
               std::size_t badRows) {
    std::string s = "{\"method\":" + jsonString(cal::toString(r.method));
    s += ",\"verdict\":" + jsonString(cal::toString(r.verdict)) +
         ",\"good\":" + (r.good() ? "true" : "false");
    s += ",\"issues\":[";
    for (std::size_t i = 0; i < r.issues.size(); ++i)
        s += std::string(i ? "," : "") +
             "{\"verdict\":" + jsonString(cal::toString(r.issues[i].verdict)) +
             ",\"reason\":" + jsonString(r.issues[i].reason) +
             ",\"hint\":" + jsonString(r.issues[i].hint) + "}";
    s += "],\"samples\":{\"total\":" + std::to_string(r.totalSamples) +
         ",\"used\":" + std::to_string(r.usedSamples) +
         ",\"spikes\":" + std::to_string(r.spikeSamples) +
         ",\"overflow\":" + std::to_string(r.overflowSamples) +
         ",\"non_finite\":" + std::to_string(r.nonFiniteSamples) +
         ",\"bad_rows\":" + std::to_string(badRows) + "}";
    if (expected)
        s += ",\"wmm\":{\"field_ut\":" + jsonNumber(expected->totalMicroTesla) +
             ",\"inclination_deg\":" + jsonNumber(imu::units::radToDeg(expected->inclinationRad)) +
             "}";
    if (r.method != cal::MagCalMethod::Ellipsoid) {
        s += ",\"paper\":{\"max_ut\":" + jsonVec(r.extremes.max) +
             ",\"min_ut\":" + jsonVec(r.extremes.min) +
             ",\"valid\":" + (r.paper.valid ? "true" : "false") +
             ",\"S\":" + jsonVec(r.paper.scale) + ",\"B_ut\":" + jsonVec(r.paper.offset) +
             ",\"S_symmetric\":" + jsonVec(r.paperSymmetric.scale) +
             ",\"B_symmetric_ut\":" + jsonVec(r.paperSymmetric.offset) +
             ",\"quality\":" + jsonQuality(r.paperQuality) + "}";
    }
    if (r.method != cal::MagCalMethod::MinMax) {
        const auto& d = r.ellipsoid.diagnostics;
        s += ",\"ellipsoid\":{\"status\":" + jsonString(cal::toString(d.status)) +
             ",\"message\":" + jsonString(d.message) +
             ",\"offset_ut\":" + jsonVec(r.ellipsoid.model.offset) +
             ",\"soft_iron\":" + jsonMat(r.ellipsoid.model.softIron) +
             ",\"field_ut\":" + jsonNumber(r.ellipsoid.model.fieldStrength) +
             ",\"iterations\":" + std::to_string(d.iterations) +
             ",\"inliers\":" + std::to_string(d.inliers) +
             ",\"outliers\":" + std::to_string(d.outliers) +
             ",\"quality\":" + jsonQuality(r.ellipsoidQuality) + "}";
        s += ",\"diagonal\":{\"status\":" +
             jsonString(cal::toString(r.diagonal.diagnostics.status)) +
             ",\"S\":" + jsonVec(r.diagonal.model.scale) +
             ",\"B_ut\":" + jsonVec(r.diagonal.model.offset) + ",\"heading_cost_rms_deg\":" +
             jsonNumber(imu::units::radToDeg(r.diagonalCost.rmsRad)) +
             ",\"heading_cost_max_deg\":" +
             jsonNumber(imu::units::radToDeg(r.diagonalCost.maxAbsRad)) + "}";
    }
    s += ",\"coverage\":{\"percent\":" + jsonNumber(100 * r.coverage.coveredFraction) +
         ",\"cells\":" + std::to_string(r.coverage.cellCount) +
         ",\"sample_thickness\":" + jsonNumber(r.sampleThickness) + ",\"missing\":[";
    for (std::size_t i = 0; i < r.coverage.missing.size(); ++i)
        s += std::string(i ? "," : "") +
             "{\"face\":" + jsonString(cal::toString(r.coverage.missing[i].face)) +
             ",\"missing_percent\":" + jsonNumber(100 * r.coverage.missing[i].missingFraction) +
             ",\"hint\":" + jsonString(r.coverage.missing[i].hint) + "}";
    s += "]}}";
    std::printf("%s\n", s.c_str());
}

int runMagcal(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"in", "method", "lat", "lon", "alt", "date", "gain", "model-dir"},
              {"json", "counts"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (!args.has("in")) return fail(kExitUsage, "missing --in FILE (see --help)");
    const std::string methodName = args.valueOr("method", "both");
    cal::MagCalMethod method = cal::MagCalMethod::Both;
    if (methodName == "minmax")
        method = cal::MagCalMethod::MinMax;
    else if (methodName == "ellipsoid")
        method = cal::MagCalMethod::Ellipsoid;
    else if (methodName != "both")
        return fail(kExitUsage, "--method '" + methodName + "': use minmax, ellipsoid or both");
    const bool counts = args.has("counts");
    const long gain = args.integer("gain", 1);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.has("gain") && !counts) return fail(kExitUsage, "--gain needs --counts");
    if (counts && imu::gy85::hmc5883l::lsbPerGauss(static_cast<int>(gain)) == 0)
        return fail(kExitUsage,
                    "--gain " + std::to_string(gain) + " is not an HMC5883L gain (0..7)");

    std::optional<cal::ExpectedField> expected;
    std::string error;
    if (const int code = expectedFieldFromArgs(args, std::nullopt, expected, error);
        code != kExitOk)
        return fail(code, error);

    if (looksLikeJson(*args.value("in"))) {
        if (counts) return fail(kExitUsage, "--counts does not apply to a calibration JSON (uT)");
        const auto file = cal::readCalibrationJsonFile(*args.value("in"));
        if (!file) return fail(kExitInput, file.error());
        if (file->samples.mag.empty())
            return fail(kExitInput, "no samples in " + *args.value("in"));
        cal::MagCalInput input = file->samples;
        if (expected) input.expected = expected;
        const auto report = cal::calibrateMagnetometer(input, method);
        if (args.has("json")) {
            printJson(report, input.expected, 0);
        } else {
            printMagCalReport(report, input.expected, 0);
        }
        return report.good() ? kExitOk : kExitFailure;
    }

    const auto data = imu::io::readImuCsvFile(*args.value("in"));
    if (!data.openError.empty()) return fail(kExitInput, data.openError);
    for (const auto& message : data.diagnostics.messages)
        std::fprintf(stderr, "imustation-cli magcal: %s: %s (row skipped)\n",
                     imu::cli::printable(*args.value("in")).c_str(),
                     imu::cli::printable(message).c_str());
    if (data.samples.empty()) return fail(kExitInput, "no samples in " + *args.value("in"));

    cal::MagCalInput input;
    input.expected = expected;
    const bool full = data.layout == imu::io::ImuCsvLayout::Full;
    for (const auto& s : data.samples) {
        Vector3d m = s.mag;
        bool valid = s.magValid;
        if (counts)
            valid = valid && cal::hmc5883lCountsToMicroTesla(s.mag, static_cast<int>(gain), m);
        input.mag.push_back(m);
        input.magValid.push_back(valid);
        if (full) input.accel.push_back(s.accelValid ? s.accel : Vector3d::Constant(NAN));
    }
    const auto report = cal::calibrateMagnetometer(input, method);
    if (args.has("json")) {
        printJson(report, expected, data.diagnostics.errorCount);
    } else {
        printMagCalReport(report, expected, data.diagnostics.errorCount);
    }
    return report.good() ? kExitOk : kExitFailure;
}

const imu::cli::Registration reg{
    "magcal", "magnetometer calibration: paper min/max, ellipsoid, verdict", kUsage, &runMagcal};

}  // namespace
