// imustation-cli compare: accuracy of attitude estimates against a truth file.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "args.hpp"
#include "body_axes.hpp"
#include "command.hpp"
#include "estimation/accuracy.hpp"
#include "io/imu_csv.hpp"
#include "math/frames.hpp"
#include "math/units.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli compare --truth FILE (--att FILE | --in FILE) [--frame ned|enu]\n"
    "         [--body frd|flu] [--settle S] [--heading-free] [--mag-ref N,E,D]\n"
    "Errors (deg) of estimates against truth: roll, pitch, yaw (RMS, mean, max), and the split of\n"
    "the orientation-estimation benchmarks, from e = q_est * inv(q_true) in the earth frame:\n"
    "total 2 acos|e_w|, heading 2 atan(|e_z/e_w|), inclination 2 acos(sqrt(e_w^2 + e_z^2)).\n"
    "  --truth FILE   t,qw,qx,qy,qz (from 'imustation-cli simulate --truth')\n"
    "  --att FILE     t,qw,qx,qy,qz,roll,pitch,yaw (from 'imustation-cli ekf')\n"
    "  --in FILE      t,gx,...,mz: runs the EKF, Madgwick and Mahony and compares all three\n"
    "  --frame F      earth frame of the quaternion files: ned (default) or enu (ENU/FLU)\n"
    "  --body B       sensor axes of --in: frd (default) or flu (ROS REP-103: x forward, y left,\n"
    "                 z up), turned to FRD on reading (y, z negated); --frame is unaffected\n"
    "  --settle S     seconds from the first estimate left out (default 10; 0 scores all)\n"
    "  --heading-free the truth's heading is arbitrary (optical motion capture): the mean\n"
    "                 heading offset is removed from the truth first and printed\n"
    "  --mag-ref N,E,D  earth field (uT, NED) for --in runs; without it the filters' north is\n"
    "                 magnetic north and yaw errors include the declination\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("compare", code, message);
}

// Reads an attitude or truth file into NED records; "" on success, else the error.
std::string readRecords(const std::string& path, imu::EarthFrame frame,
                        std::vector<imu::estimation::AttitudeRecord>& out) {
    const imu::io::AttitudeCsvData data = imu::io::readAttitudeCsvFile(path);
    if (!data.openError.empty()) return path + ": " + data.openError;
    if (!data.diagnostics.ok()) return path + ": " + data.diagnostics.firstError();
    if (data.rows.empty()) return path + ": no rows";
    for (const auto& r : data.rows)  // the NED <-> ENU/FLU conversion is its own inverse
        out.push_back({r.t, imu::frames::toFrame(r.q, frame)});
    return "";
}

int runCompare(const std::vector<std::string>& argv) {
    using namespace imu;
    using namespace imu::cli;
    Args args(argv, {"truth", "att", "in", "frame", "body", "settle", "mag-ref"}, {"heading-free"});
    const double settle = args.number("settle", 10.0);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (!args.has("truth")) return fail(kExitUsage, "missing --truth (see --help)");
    if (args.has("att") == args.has("in")) return fail(kExitUsage, "give one of --att or --in");
    const std::string frameName = args.valueOr("frame", "ned");
    if (frameName != "ned" && frameName != "enu")
        return fail(kExitUsage, "--frame '" + frameName + "' is not ned or enu");
    const EarthFrame frame = frameName == "enu" ? EarthFrame::Enu : EarthFrame::Ned;
    if (!(settle >= 0)) return fail(kExitUsage, "--settle must be >= 0");
    const std::string bodyName = args.valueOr("body", "frd");
    const auto body = parseBodyAxes(bodyName);
    if (!body) return fail(kExitUsage, "--body '" + bodyName + "' is not frd or flu");
    if (args.has("body") && !args.has("in"))
        return fail(kExitUsage, "--body applies to --in (sensor samples), not to --att");
    const auto headingRef = args.has("heading-free") ? estimation::HeadingReference::Free
                                                     : estimation::HeadingReference::Absolute;

    std::vector<estimation::AttitudeRecord> truth;
    if (const std::string e = readRecords(*args.value("truth"), frame, truth); !e.empty())
        return fail(kExitInput, e);

    std::vector<estimation::AccuracyRow> rows;
    if (args.has("att")) {
        std::vector<estimation::AttitudeRecord> est;
        if (const std::string e = readRecords(*args.value("att"), frame, est); !e.empty())
            return fail(kExitInput, e);
        rows.push_back(
            {*args.value("att"), estimation::compareAttitudes(truth, est, settle, headingRef)});
    } else {
        const std::string inPath = *args.value("in");
        io::ImuCsvData data = io::readImuCsvFile(inPath);
        if (!data.ok()) return fail(kExitInput, inPath + ": " + data.error());
        if (data.samples.empty()) return fail(kExitInput, inPath + ": no samples");
        toFrd(data.samples, *body);
        estimation::RunOptions options;
        if (args.has("mag-ref")) {
            quat::Vec3<double> ref;
            if (!parseNumberList(*args.value("mag-ref"), ref.data(), 3) || !(ref.norm() > 0))
                return fail(kExitUsage, "--mag-ref is not three numbers N,E,D in uT");
            options.magneticReference = ref;
        }
        for (auto kind : {estimation::FilterKind::Ekf, estimation::FilterKind::Madgwick,
                          estimation::FilterKind::Mahony}) {
            options.kind = kind;
            const auto run = estimation::runFilter(data.samples, options);
            rows.push_back({estimation::filterName(kind),
                            estimation::compareAttitudes(truth, run.records, settle, headingRef)});
        }
    }
    if (rows.front().report.compared == 0)
        return fail(kExitInput, "no estimate falls inside the truth's time span after settling");
    std::printf("%s", estimation::formatAccuracyTable(rows).c_str());
    std::printf("%zu samples compared after %.1f s settling", rows.front().report.compared, settle);
    if (rows.front().report.nearGimbalLock > 0)
        std::printf("; %zu near +-90 deg pitch left out of roll/yaw",
                    rows.front().report.nearGimbalLock);
    std::printf("\n");
    if (headingRef == estimation::HeadingReference::Free) {
        for (const auto& r : rows)
            std::printf("%s: heading offset removed %.3f deg\n", r.label.c_str(),
                        units::radToDeg(r.report.headingOffset));
    }
    return kExitOk;
}

const imu::cli::Registration reg{"compare", "accuracy of attitude estimates against truth", kUsage,
                                 &runCompare};

}  // namespace
