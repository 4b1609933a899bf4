// imustation-cli ekf / compare: bad input gives a message naming the line and exit code 3;
// --body flu input, compare's heading/inclination split, --heading-free and --settle 0.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "math/units.hpp"

#ifndef IMU_CLI_PATH
#error "IMU_CLI_PATH must name the imustation-cli executable"
#endif

namespace {

struct Result {
    int exitCode = -1;
    std::string output;  // stdout + stderr
};

Result run(const std::string& args) {
    const std::string command = std::string(IMU_CLI_PATH) + " " + args + " 2>&1";
    Result r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::filesystem::path tempFile(const std::string& name, const std::string& content) {
    const auto dir = std::filesystem::temp_directory_path() / "imu_test_cli_ekf";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << content;
    return path;
}

const char* kGoodRows =
    "t,gx,gy,gz,ax,ay,az,mx,my,mz\n"
    "0.00,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
    "0.01,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
    "0.02,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n";

TEST(CliEkf, BadRowNamesTheLineAndExits3) {
    const auto in = tempFile("bad.csv",
                             "t,gx,gy,gz,ax,ay,az,mx,my,mz\n"
                             "0.00,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
                             "0.01,0,0,0,0,zz,-9.81,38.7,-1.2,24.1\n");
    const auto out = in.parent_path() / "bad_out.csv";
    std::filesystem::remove(out);
    const Result r = run("ekf --in " + in.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliEkf, NanAndShortRowsAreRejected) {
    const auto in =
        tempFile("nan.csv", "0,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n0.01,0,0,nan,0,0,-9.8\n");
    const Result r = run("ekf --in " + in.string() + " --out -");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
}

TEST(CliEkf, MissingFileAndBadOptions) {
    EXPECT_EQ(run("ekf --in /nonexistent/imu.csv --out -").exitCode, 3);
    EXPECT_EQ(run("ekf --out -").exitCode, 2);
    const auto in = tempFile("good.csv", kGoodRows);
    EXPECT_EQ(run("ekf --in " + in.string() + " --out - --filter kalman").exitCode, 2);
    EXPECT_EQ(run("ekf --in " + in.string() + " --out - --frame xyz").exitCode, 2);
    EXPECT_EQ(run("ekf --in " + in.string() + " --out - --mag-ref 1,2").exitCode, 2);
    EXPECT_EQ(run("ekf --in " + in.string() + " --out - --bogus").exitCode, 2);
}

TEST(CliEkf, GoodFileGivesOneAttitudePerSample) {
    const auto in = tempFile("good2.csv", kGoodRows);
    for (const char* filter : {"ekf", "madgwick", "mahony"}) {
        const auto out = in.parent_path() / (std::string("att_") + filter + ".csv");
        const Result r = run("ekf --in " + in.string() + " --out " + out.string() + " --filter " +
                             filter + " --frame enu");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        std::ifstream f(out);
        std::string line;
        int lines = 0;
        while (std::getline(f, line)) ++lines;
        EXPECT_EQ(lines, 4) << filter;  // header + 3 rows
    }
}

TEST(CliCompare, BadTruthRowAndUsage) {
    const auto truth = tempFile("truth.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,1,0,0,oops\n");
    const auto att = tempFile("att.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,1,0,0,0\n");
    const Result r = run("compare --truth " + truth.string() + " --att " + att.string());
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
    EXPECT_EQ(run("compare --att " + att.string()).exitCode, 2);
    EXPECT_EQ(run("compare --truth " + att.string()).exitCode, 2);
}

// --- --body, heading/inclination split, --heading-free, --settle 0 ---

using Quat = std::array<double, 4>;  // Hamilton [w x y z]

Quat multiply(const Quat& a, const Quat& b) {
    return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat axisAngle(int axis, double angle) {  // axis 1 = x (north), 3 = z (down)
    Quat q{std::cos(angle / 2), 0, 0, 0};
    q[axis] = std::sin(angle / 2);
    return q;
}

// Rotation angle between two unit quaternions, accurate near zero.
double angleBetween(const Quat& a, const Quat& b) {
    const Quat e = multiply(a, {b[0], -b[1], -b[2], -b[3]});
    return 2 * std::atan2(std::sqrt(e[1] * e[1] + e[2] * e[2] + e[3] * e[3]), std::abs(e[0]));
}

// A path in the test directory; the file is left as it is.
std::filesystem::path tempPath(const std::string& name) {
    return tempFile(".dir", "").parent_path() / name;
}

std::vector<std::string> readLines(const std::filesystem::path& path) {
    std::ifstream f(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(f, line))
        if (!line.empty()) lines.push_back(line);
    return lines;
}

std::vector<std::string> splitCommas(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(item);
    return out;
}

// Attitude rows (t, qw, qx, qy, qz, ...) of a CSV with a header.
std::vector<std::vector<double>> readNumbers(const std::filesystem::path& path) {
    std::vector<std::vector<double>> rows;
    const auto lines = readLines(path);
    for (size_t i = 1; i < lines.size(); ++i) {
        std::vector<double> row;
        for (const auto& item : splitCommas(lines[i])) row.push_back(std::stod(item));
        rows.push_back(row);
    }
    return rows;
}

// Truth of a gentle motion in NED/FRD at 10 Hz over [t0, t1]: yaw, pitch and roll all move.
Quat truthAt(double t) {
    const double yaw = 0.5 * t, pitch = 0.3 * std::sin(t), roll = 0.2 * std::cos(0.7 * t);
    return multiply(multiply(axisAngle(3, yaw), axisAngle(2, pitch)), axisAngle(1, roll));
}

// Writes t,qw,qx,qy,qz for t = i / 10, i in [i0, i1], q = turn * truthAt(t).
std::filesystem::path writeAttitudes(const std::string& name, int i0, int i1, const Quat& turn) {
    std::ostringstream s;
    s << "t,qw,qx,qy,qz\n";
    char line[200];
    for (int i = i0; i <= i1; ++i) {
        const double t = i / 10.0;
        const Quat q = multiply(turn, truthAt(t));
        std::snprintf(line, sizeof line, "%.3f,%.17g,%.17g,%.17g,%.17g\n", t, q[0], q[1], q[2],
                      q[3]);
        s << line;
    }
    return tempFile(name, s.str());
}

// The numbers of compare's table row for `label`: roll rms/mean/max, pitch ..., yaw ...,
// total rms/max, heading rms, inclination rms/max (deg).
struct Row {
    double totalRms = NAN, totalMax = NAN, headingRms = NAN, inclinationRms = NAN,
           inclinationMax = NAN, yawRms = NAN;
};

Row tableRow(const std::string& output, const std::string& label) {
    std::istringstream in(output);
    std::string line;
    Row row;
    while (std::getline(in, line)) {
        if (line.rfind(label + " ", 0) != 0) continue;
        std::istringstream numbers(line.substr(label.size()));
        std::vector<double> v;
        double x;
        while (numbers >> x) v.push_back(x);
        if (v.size() != 14) continue;
        row.yawRms = v[6];
        row.totalRms = v[9];
        row.totalMax = v[10];
        row.headingRms = v[11];
        row.inclinationRms = v[12];
        row.inclinationMax = v[13];
    }
    return row;
}

// Negates y and z of gyro, accelerometer and magnetometer: FRD <-> FLU.
std::filesystem::path writeFlu(const std::filesystem::path& frd, const std::string& name) {
    const auto lines = readLines(frd);
    EXPECT_FALSE(lines.empty());
    EXPECT_EQ(lines.front(), "t,gx,gy,gz,ax,ay,az,mx,my,mz");
    std::string out = lines.front() + "\n";
    for (size_t i = 1; i < lines.size(); ++i) {
        auto items = splitCommas(lines[i]);
        EXPECT_EQ(items.size(), 10u) << lines[i];
        for (size_t c : {2, 3, 5, 6, 8, 9}) {
            if (c >= items.size()) continue;
            std::string& v = items[c];
            v = v.rfind('-', 0) == 0 ? v.substr(1) : "-" + v;  // exact negation
        }
        for (size_t c = 0; c < items.size(); ++c) out += (c ? "," : "") + items[c];
        out += "\n";
    }
    return tempFile(name, out);
}

TEST(CliBody, FluInputGivesTheSameAttitudeAsFrd) {
    const auto frd = tempPath("body_frd.csv"), truth = tempPath("body_truth.csv");
    const Result sim = run("simulate --profile tumble --duration 20 --seed 3 --out " +
                           frd.string() + " --truth " + truth.string());
    ASSERT_EQ(sim.exitCode, 0) << sim.output;
    const auto flu = writeFlu(frd, "body_flu.csv");
    // At rest at the start the FLU accelerometer reads about +g on z.
    ASSERT_GT(readNumbers(flu).front()[6], 9.0);

    for (const char* frame : {"ned", "enu"}) {
        for (const char* filter : {"ekf", "madgwick"}) {
            const auto outFrd = tempPath(std::string("body_att_frd_") + frame + filter + ".csv");
            const auto outFlu = tempPath(std::string("body_att_flu_") + frame + filter + ".csv");
            const std::string common = std::string(" --frame ") + frame + " --filter " + filter;
            const Result a = run("ekf --in " + frd.string() + " --out " + outFrd.string() + common);
            const Result b = run("ekf --in " + flu.string() + " --out " + outFlu.string() + common +
                                 " --body flu");
            ASSERT_EQ(a.exitCode, 0) << a.output;
            ASSERT_EQ(b.exitCode, 0) << b.output;
            const auto ra = readNumbers(outFrd), rb = readNumbers(outFlu);
            ASSERT_EQ(ra.size(), rb.size());
            ASSERT_GT(ra.size(), 1000u);
            double worst = 0;
            for (size_t i = 0; i < ra.size(); ++i) {
                ASSERT_EQ(ra[i][0], rb[i][0]);
                worst = std::max(worst, angleBetween({ra[i][1], ra[i][2], ra[i][3], ra[i][4]},
                                                     {rb[i][1], rb[i][2], rb[i][3], rb[i][4]}));
            }
            EXPECT_LT(worst, 1e-9) << frame << " " << filter;
        }
    }
    // Read as FRD, the FLU file is upside down: a different attitude.
    const auto wrong = tempPath("body_att_wrong.csv");
    ASSERT_EQ(run("ekf --in " + flu.string() + " --out " + wrong.string()).exitCode, 0);
    const auto rw = readNumbers(wrong);
    const auto rf = readNumbers(tempPath("body_att_frd_nedekf.csv"));
    EXPECT_GT(angleBetween({rw[0][1], rw[0][2], rw[0][3], rw[0][4]},
                           {rf[0][1], rf[0][2], rf[0][3], rf[0][4]}),
              imu::units::degToRad(90));

    // compare --in --body flu scores the FLU recording exactly as the FRD one.
    const Result ca = run("compare --truth " + truth.string() + " --in " + frd.string());
    const Result cb =
        run("compare --truth " + truth.string() + " --in " + flu.string() + " --body flu");
    ASSERT_EQ(ca.exitCode, 0) << ca.output;
    EXPECT_EQ(ca.output, cb.output);
    EXPECT_LT(tableRow(ca.output, "ekf").totalRms, 5.0) << ca.output;
}

TEST(CliBody, BadBodyIsAUsageError) {
    const auto in = tempFile("body_good.csv", kGoodRows);
    const auto truth = tempFile("body_bad_truth.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,1,0,0,0\n");
    for (const std::string& command :
         {"ekf --in " + in.string() + " --out - --body xyz",
          "compare --truth " + truth.string() + " --in " + in.string() + " --body xyz"}) {
        const Result r = run(command);
        EXPECT_EQ(r.exitCode, 2) << command << "\n" << r.output;
        EXPECT_NE(r.output.find("--body 'xyz' is not frd or flu"), std::string::npos) << r.output;
    }
    // --body describes sensor samples; an attitude file has none.
    const Result r = run("compare --truth " + truth.string() + " --att " + truth.string() +
                         " --settle 0 --body flu");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--body applies to --in"), std::string::npos) << r.output;
    EXPECT_NE(run("ekf --help").output.find("--body frd|flu"), std::string::npos);
    EXPECT_NE(run("compare --help").output.find("--heading-free"), std::string::npos);
}

TEST(CliCompare, IdenticalFilesHaveZeroError) {
    const auto truth =
        tempFile("truth2.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,0.9,0.1,0,0\n2,1,0,0,0\n");
    const Result r =
        run("compare --truth " + truth.string() + " --att " + truth.string() + " --settle 0");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const Row row = tableRow(r.output, truth.string());
    EXPECT_EQ(row.yawRms, 0.0) << r.output;
    EXPECT_EQ(row.totalRms, 0.0) << r.output;
    EXPECT_EQ(row.headingRms, 0.0) << r.output;
    EXPECT_EQ(row.inclinationMax, 0.0) << r.output;
}

TEST(CliCompare, ConstantHeadingOffsetIsRemovedByHeadingFree) {
    const auto truth = writeAttitudes("hf_truth.csv", 0, 100, {1, 0, 0, 0});
    const auto est = writeAttitudes("hf_est.csv", 0, 100, axisAngle(3, imu::units::degToRad(40)));
    const std::string base = "compare --truth " + truth.string() + " --att " + est.string();

    const Result absolute = run(base + " --settle 0");
    ASSERT_EQ(absolute.exitCode, 0) << absolute.output;
    const Row a = tableRow(absolute.output, est.string());
    EXPECT_NEAR(a.headingRms, 40.0, 1e-3) << absolute.output;
    EXPECT_NEAR(a.totalRms, 40.0, 1e-3) << absolute.output;
    EXPECT_NEAR(a.yawRms, 40.0, 1e-3) << absolute.output;
    EXPECT_NEAR(a.inclinationRms, 0.0, 1e-3) << absolute.output;
    EXPECT_NEAR(a.inclinationMax, 0.0, 1e-3) << absolute.output;
    EXPECT_EQ(absolute.output.find("heading offset removed"), std::string::npos);

    const Result free = run(base + " --settle 0 --heading-free");
    ASSERT_EQ(free.exitCode, 0) << free.output;
    const Row f = tableRow(free.output, est.string());
    EXPECT_NEAR(f.headingRms, 0.0, 1e-3) << free.output;
    EXPECT_NEAR(f.totalRms, 0.0, 1e-3) << free.output;
    EXPECT_NEAR(f.totalMax, 0.0, 1e-3) << free.output;
    EXPECT_NEAR(f.inclinationRms, 0.0, 1e-3) << free.output;
    EXPECT_NE(free.output.find(est.string() + ": heading offset removed 40.000 deg"),
              std::string::npos)
        << free.output;
}

TEST(CliCompare, ConstantTiltAboutNorthIsInclination) {
    const auto truth = writeAttitudes("tilt_truth.csv", 0, 100, {1, 0, 0, 0});
    const auto est = writeAttitudes("tilt_est.csv", 0, 100, axisAngle(1, imu::units::degToRad(3)));
    for (const char* extra : {"", " --heading-free"}) {
        const Result r = run("compare --truth " + truth.string() + " --att " + est.string() +
                             " --settle 0" + extra);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const Row row = tableRow(r.output, est.string());
        EXPECT_NEAR(row.inclinationRms, 3.0, 1e-3) << r.output;
        EXPECT_NEAR(row.inclinationMax, 3.0, 1e-3) << r.output;
        EXPECT_NEAR(row.headingRms, 0.0, 1e-3) << r.output;
        EXPECT_NEAR(row.totalRms, 3.0, 1e-3) << r.output;
    }
}

TEST(CliCompare, SettleZeroScoresEverySampleInsideTheTruth) {
    // Truth over [1, 3] s, estimates over [0, 4] s at 10 Hz: 21 estimates inside the truth.
    const auto truth = writeAttitudes("settle_truth.csv", 10, 30, {1, 0, 0, 0});
    const auto est = writeAttitudes("settle_est.csv", 0, 40, {1, 0, 0, 0});
    const std::string base = "compare --truth " + truth.string() + " --att " + est.string();
    const Result all = run(base + " --settle 0");
    ASSERT_EQ(all.exitCode, 0) << all.output;
    EXPECT_NE(all.output.find("21 samples compared after 0.0 s settling"), std::string::npos)
        << all.output;
    const Result some = run(base + " --settle 1.5");  // from 1.5 s: 16 inside
    ASSERT_EQ(some.exitCode, 0) << some.output;
    EXPECT_NE(some.output.find("16 samples compared after 1.5 s settling"), std::string::npos)
        << some.output;
    EXPECT_EQ(run(base).exitCode, 3);  // the default 10 s leaves nothing inside the truth
    EXPECT_EQ(run(base + " --settle -1").exitCode, 2);
}

}  // namespace
