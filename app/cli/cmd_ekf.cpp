// imustation-cli ekf: runs the attitude filter (EKF, Madgwick or Mahony) over an IMU CSV file.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "args.hpp"
#include "body_axes.hpp"
#include "command.hpp"
#include "estimation/filter_runner.hpp"
#include "io/imu_csv.hpp"
#include "math/units.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli ekf --in FILE --out FILE [--frame ned|enu] [--body frd|flu]\n"
    "         [--filter ekf|madgwick|mahony] [--mag-ref N,E,D]\n"
    "Attitude from gyro, accelerometer and calibrated magnetometer samples.\n"
    "  --in FILE      t,gx,gy,gz,ax,ay,az,mx,my,mz (s, rad/s, m/s^2, uT; axes: --body), header\n"
    "                 optional, any rate, irregular dt; '-' = stdin\n"
    "  --body B       sensor axes of --in: frd (default) or flu (ROS REP-103: x forward, y left,\n"
    "                 z up; level at rest reads az = +g), turned to FRD on reading (y, z negated)\n"
    "  --out FILE     t,qw,qx,qy,qz,roll,pitch,yaw (rad, body-to-earth); '-' = stdout\n"
    "  --frame F      frame of the output: ned (default) or enu (ENU earth, FLU body); it does\n"
    "                 not depend on --body\n"
    "  --filter F     ekf (default, the paper's 10-state EKF), madgwick, mahony\n"
    "  --mag-ref N,E,D  earth magnetic field (uT, NED), e.g. from 'imustation-cli wmm'; without\n"
    "                 it north is magnetic north, dip and strength come from the first samples\n"
    "Bad rows, and rows whose time goes back, stop the run with the line (exit 3); nothing is\n"
    "written then.\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("ekf", code, message);
}

int runEkf(const std::vector<std::string>& argv) {
    using namespace imu;
    using namespace imu::cli;
    Args args(argv, {"in", "out", "frame", "body", "filter", "mag-ref"}, {});
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (!args.has("in")) return fail(kExitUsage, "missing --in (see --help)");
    if (!args.has("out")) return fail(kExitUsage, "missing --out (see --help)");
    const std::string frameName = args.valueOr("frame", "ned");
    if (frameName != "ned" && frameName != "enu")
        return fail(kExitUsage, "--frame '" + frameName + "' is not ned or enu");
    const EarthFrame frame = frameName == "enu" ? EarthFrame::Enu : EarthFrame::Ned;
    const std::string bodyName = args.valueOr("body", "frd");
    const auto body = parseBodyAxes(bodyName);
    if (!body) return fail(kExitUsage, "--body '" + bodyName + "' is not frd or flu");
    estimation::RunOptions options;
    const std::string filterText = args.valueOr("filter", "ekf");
    const auto kind = estimation::parseFilterKind(filterText);
    if (!kind)
        return fail(kExitUsage, "--filter '" + filterText + "' is not ekf, madgwick, mahony");
    options.kind = *kind;
    if (args.has("mag-ref")) {
        quat::Vec3<double> ref;
        if (!parseNumberList(*args.value("mag-ref"), ref.data(), 3) || !(ref.norm() > 0))
            return fail(kExitUsage, "--mag-ref '" + *args.value("mag-ref") +
                                        "' is not three numbers N,E,D in uT");
        options.magneticReference = ref;
    }

    const std::string inPath = *args.value("in");
    io::ImuCsvData data = io::readImuCsvFile(inPath);
    const std::string where = inPath == "-" ? "stdin" : inPath;
    if (!data.openError.empty()) return fail(kExitInput, where + ": " + data.openError);
    if (!data.diagnostics.ok()) {
        for (const auto& m : data.diagnostics.messages)
            std::fprintf(stderr, "imustation-cli ekf: %s: %s\n", printable(where).c_str(),
                         printable(m).c_str());
        return fail(kExitInput, where + ": " + std::to_string(data.diagnostics.errorCount) +
                                    " bad row(s), nothing written");
    }
    if (data.layout == io::ImuCsvLayout::MagOnly)
        return fail(kExitInput, where +
                                    ": magnetometer-only file; the filter needs "
                                    "t,gx,gy,gz,ax,ay,az,mx,my,mz");
    if (data.samples.empty()) return fail(kExitInput, where + ": no samples");
    // A time that goes backwards is a malformed row like any other (the filter would skip
    // it, but the output's time column would go backwards): refused, named and counted.
    std::size_t backwards = 0, firstBackwards = 0;
    for (std::size_t i = 1; i < data.samples.size(); ++i) {
        if (data.samples[i].t >= data.samples[i - 1].t) continue;
        if (backwards++ == 0) firstBackwards = i;
    }
    if (backwards > 0) {
        char what[160];
        std::snprintf(what, sizeof what,
                      ": data row %zu: time %.9g s is before the previous row's %.9g s; %zu "
                      "row(s) go back in time, nothing written",
                      firstBackwards + 1, data.samples[firstBackwards].t,
                      data.samples[firstBackwards - 1].t, backwards);
        return fail(kExitInput, where + what);
    }
    toFrd(data.samples, *body);

    const estimation::RunResult result = estimation::runFilter(data.samples, options);
    if (result.records.empty())
        return fail(kExitInput, where + ": no sample with a usable accelerometer to start from");

    std::ofstream file;
    std::ostream* out = &std::cout;
    const std::string outPath = *args.value("out");
    if (outPath != "-") {
        file.open(outPath, std::ios::binary);
        if (!file) return fail(kExitInput, "cannot write '" + outPath + "'");
        out = &file;
    }
    io::AttitudeCsvWriter writer(*out, frame);
    for (const auto& r : result.records) writer.write(r.t, r.q);
    out->flush();
    if (!*out) return fail(kExitInput, "write error on '" + outPath + "'");

    const auto& c = result.ekfCounters;
    std::fprintf(stderr, "imustation-cli ekf: %s, %zu samples, %zu attitudes", filterText.c_str(),
                 data.samples.size(), result.records.size());
    if (options.kind == estimation::FilterKind::Ekf) {
        std::fprintf(stderr,
                     "; accel rejected %u, mag rejected %u, implausible %u, bad time %u, "
                     "backwards %u, gaps %u, recoveries %u, field relearnt %u",
                     c.accelRejected, c.magRejected, c.implausible, c.badTime, c.negativeDt,
                     c.longDt, c.recoveries, c.referenceRelearns);
    }
    const quat::Vec3<double> b = result.finalGyroBias * units::kDegPerRad;
    std::fprintf(stderr, "; gyro bias %.3f %.3f %.3f deg/s\n", b[0], b[1], b[2]);
    return kExitOk;
}

const imu::cli::Registration reg{"ekf", "attitude from an IMU CSV (EKF, Madgwick, Mahony)", kUsage,
                                 &runEkf};

}  // namespace
