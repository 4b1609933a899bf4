// imustation-cli replay FILE.tlog --out att.csv: the host EKF over the log's raw sensor stream
// (core/hostekf host_ekf_replay), its attitude as CSV, and its difference to the firmware's.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "hostekf/host_ekf_replay.hpp"
#include "io/imu_csv.hpp"
#include "log/tlog_reader.hpp"
#include "math/frames.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli replay FILE.tlog --out ATT.csv|- [--frame ned|enu] [--settle S]\n"
    "                              [--default-params]\n"
    "Runs the ground station's EKF on the RAW_IMU stream of a log as the firmware does (GY-85\n"
    "scales, MAG_S*/MAG_B* and EKF_* from the logged PARAM_VALUE messages) and writes\n"
    "t,qw,qx,qy,qz,roll,pitch,yaw (t: seconds from the first record, rad, body-to-earth).\n"
    "Prints the angle to the firmware's ATTITUDE_QUATERNION (RMS/max, deg), overall and after\n"
    "--settle S seconds (default 5).\n"
    "  --out FILE        the attitude CSV; '-' = stdout (the report then goes to stderr)\n"
    "  --frame F         earth frame of the output, ned (default) or enu\n"
    "  --default-params  ignore the logged parameters (firmware defaults)\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("replay", code, message);
}

int runReplay(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"out", "frame", "settle"}, {"default-params"});
    imu::hostekf::HostEkfOptions options;
    options.settleS = args.number("settle", 5);
    options.useLoggedParameters = !args.has("default-params");
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1) return fail(kExitUsage, "expected one FILE.tlog");
    if (!args.has("out")) return fail(kExitUsage, "--out ATT.csv is required");
    const std::string frameName = args.valueOr("frame", "ned");
    if (frameName != "ned" && frameName != "enu")
        return fail(kExitUsage, "--frame must be ned or enu, not '" + frameName + "'");
    const auto frame = frameName == "ned" ? imu::EarthFrame::Ned : imu::EarthFrame::Enu;

    // With the attitudes on stdout, the report goes to stderr.
    std::FILE* info = *args.value("out") == "-" ? stderr : stdout;
    std::string error;
    const auto file = imu::log::TlogFile::open(args.positional()[0], error);
    if (!file) return fail(kExitInput, error);
    std::fprintf(info, "%s: %zu records, %.3f s, %s\n", file->path().c_str(), file->size(),
                 file->durationS(), file->report().summary().c_str());
    const auto result = imu::hostekf::runHostEkf(*file, options);
    if (result.rawSamples == 0) return fail(kExitInput, "the log has no RAW_IMU messages");

    const std::string outPath = *args.value("out");
    std::ofstream outFile;
    std::ostream* out = &std::cout;
    if (outPath != "-") {
        outFile.open(outPath);
        if (!outFile) return fail(kExitFailure, "cannot write '" + outPath + "'");
        out = &outFile;
    }
    imu::io::AttitudeCsvWriter writer(*out, frame);
    for (const auto& a : result.attitudes)
        writer.write(double(a.logUs - file->startUs()) * 1e-6, a.q);
    out->flush();
    if (!*out) return fail(kExitFailure, "writing '" + outPath + "' failed");

    const auto& p = result.parameters;
    std::fprintf(info, "parameters: %d from the log%s\n", p.seen,
                 p.magCalibrationSeen ? " (magnetometer calibration included)"
                                      : " (no complete MAG_S*/MAG_B*: defaults used)");
    std::fprintf(
        info, "host EKF: %llu RAW_IMU samples, %zu attitudes, %llu mag overflows, %llu restarts\n",
        static_cast<unsigned long long>(result.rawSamples), result.attitudes.size(),
        static_cast<unsigned long long>(result.magOverflows),
        static_cast<unsigned long long>(result.restarts));
    if (result.all.compared == 0) {
        std::fprintf(info, "firmware attitude: none to compare with (%llu ATTITUDE_QUATERNION)\n",
                     static_cast<unsigned long long>(result.firmwareAttitudes));
    } else {
        std::fprintf(info, "host - firmware: all %llu samples RMS %.3f deg, max %.3f deg\n",
                     static_cast<unsigned long long>(result.all.compared), result.all.rmsDeg,
                     result.all.maxDeg);
        std::fprintf(info,
                     "host - firmware: after %.1f s %llu samples RMS %.3f deg, max %.3f deg\n",
                     options.settleS, static_cast<unsigned long long>(result.settled.compared),
                     result.settled.rmsDeg, result.settled.maxDeg);
    }
    return kExitOk;
}

const imu::cli::Registration reg{"replay", "Run the host EKF over a .tlog's raw sensor stream",
                                 kUsage, &runReplay};

}  // namespace
