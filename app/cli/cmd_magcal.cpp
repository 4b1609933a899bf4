// imustation-cli magcal: magnetometer calibration from a recorded dance (the paper's min/max
// S/B, the ellipsoid fit, coverage, residuals and a verdict with its reason).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "args.hpp"
#include "calibration/cal_json.hpp"
#include "calibration/hmc5883l_scale.hpp"
#include "calibration/mag_calibration.hpp"
#include "calibration/scale_bias_choice.hpp"
#include "command.hpp"
#include "io/imu_csv.hpp"
#include "magcal_text.hpp"
#include "sensors/gy85.hpp"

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
    "  --json         the calibration file on stdout (docs/calibration-file.md; the wizard's\n"
    "                 export format, with the recommended S/B as \"chosen\")\n"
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

// The place the WMM field was computed for (only called when --lat/--lon were accepted).
cal::CalibrationLocation locationFromArgs(imu::cli::Args& args) {
    return {args.number("lat", 0), args.number("lon", 0), args.number("alt", 0)};
}

// The run as a calibration file (docs/calibration-file.md): the same writer as the GUI wizard's
// export and `calibrate --out`, so the output can be read back with --in or imported.
void printJson(const cal::MagCalReport& r, const cal::MagCalInput& input,
               cal::ScaleBiasSource chosen, const cal::CalibrationFile& about,
               std::size_t badRows) {
    cal::CalibrationFile file = cal::makeCalibrationFile(r, input, chosen);
    file.date = about.date;
    file.location = about.location;
    file.magGain = about.magGain;
    file.result.badRows = badRows;
    std::fputs(cal::writeCalibrationJson(file).c_str(), stdout);
}

// Prints the report and the recommended S/B (the wizard's and calibrate's choice), or the JSON.
int report(const cal::MagCalInput& input, cal::MagCalMethod method, bool json,
           const cal::CalibrationFile& about, std::size_t badRows) {
    const auto r = cal::calibrateMagnetometer(input, method);
    const cal::ScaleBiasChoice choice = cal::chooseByQuality(r, cal::MagQualitySettings{});
    if (json) {
        printJson(r, input, choice.preselected, about, badRows);
    } else {
        imu::cli::printMagCalReport(r, input.expected, badRows);
        imu::cli::printScaleBiasChoice(choice);
    }
    return r.good() ? imu::cli::kExitOk : imu::cli::kExitFailure;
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
        cal::CalibrationFile about = *file;
        if (expected) about.location = locationFromArgs(args);
        if (args.has("date")) about.date = *args.value("date");
        return report(input, method, args.has("json"), about, 0);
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
    cal::CalibrationFile about;
    if (expected) about.location = locationFromArgs(args);
    about.date = args.valueOr("date", "");
    about.magGain = counts ? static_cast<int>(gain) : 1;
    return report(input, method, args.has("json"), about, data.diagnostics.errorCount);
}

const imu::cli::Registration reg{
    "magcal", "magnetometer calibration: paper min/max, ellipsoid, verdict", kUsage, &runMagcal};

}  // namespace
