// The CLI rough edges of issue 14, one test each: what the command line says and its exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "log/synthetic_tlog.hpp"
#include "sitl/sitl_client.hpp"
#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using imu::testing_support::runCli;

fs::path tempDir() {
    const auto dir =
        fs::temp_directory_path() / ("imu_test_cli_edges_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

fs::path writeFile(const std::string& name, const std::string& content) {
    const auto path = tempDir() / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
}

using Run = imu::testing_support::CliRun;
using imu::testing_support::runCommand;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(CliRoughEdges, ReplayOutDashWritesTheAttitudesToStdout) {
    const auto dir = tempDir();
    const auto log = dir / "replay.tlog";
    imu::log::SyntheticTlogOptions o;
    o.seconds = 2;
    ASSERT_TRUE(imu::log::writeSyntheticTlog(log.string(), o));
    const fs::path cwd = fs::current_path();
    fs::current_path(dir);
    fs::remove(dir / "-");
    // stdout only: the report on stderr is dropped inside the subshell.
    const auto r = runCommand("(" + std::string(IMU_CLI_PATH) + " replay " + log.string() +
                              " --out - 2>/dev/null)");
    fs::current_path(cwd);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(fs::exists(dir / "-")) << "a file named '-' was written";
    // stdout holds the CSV only (the report is on stderr): header then one row per attitude.
    EXPECT_EQ(r.out.rfind("t,qw,qx,qy,qz,roll,pitch,yaw", 0), 0u) << r.out.substr(0, 200);
    EXPECT_FALSE(contains(r.out, "host EKF:")) << "the report went to stdout";
    EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 100);
}

TEST(CliRoughEdges, ExportOfALogWithNoRecordsExits3) {
    const auto empty = writeFile("empty.tlog", "");
    const auto r = runCli("export", empty.string());
    EXPECT_EQ(r.exitCode, 3) << r.out;
    EXPECT_TRUE(contains(r.out, "no records")) << r.out;
}

TEST(CliRoughEdges, TcpSpecWithoutPortSaysThePortIsMissing) {
    const auto r = runCli("link", "tcp:127.0.0.1 --seconds 1");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "missing TCP port after '127.0.0.1'")) << r.out;
    EXPECT_FALSE(contains(r.out, "missing TCP host")) << r.out;
    // A port with no host still names the host.
    EXPECT_TRUE(contains(runCli("link", "tcp:5760 --seconds 1").out, "missing TCP host"));
}

TEST(CliRoughEdges, RecordOnARefusedLinkFailsAtOnceWithoutAFile) {
    const auto out = tempDir() / "refused.tlog";
    fs::remove(out);
    const auto start = std::chrono::steady_clock::now();
    const auto r = runCli("record", "tcp:127.0.0.1:1 --duration 30 --out " + out.string());
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "refused")) << r.out;
    EXPECT_LT(took, 15.0) << "the refusal waited for --duration";
    EXPECT_FALSE(fs::exists(out)) << "a file was left behind";
}

TEST(CliRoughEdges, DevNullIsNotASerialPort) {
    const auto r = runCli("link", "serial:/dev/null:115200 --seconds 1");
    EXPECT_NE(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "/dev/null: not a serial port")) << r.out;
    EXPECT_FALSE(contains(r.out, "No such file or directory")) << r.out;
}

TEST(CliRoughEdges, ControlBytesOfABinaryCsvAreEscaped) {
    std::string binary = "t,mx,my,mz\n0,1,2,3\n";
    binary += std::string("\x1b[31m\x07\x01zz,1,2,3\n");
    const auto in = writeFile("binary.csv", binary);
    for (const char* command : {"ekf", "magcal"}) {
        const std::string args =
            std::string("--in ") + in.string() + (std::string(command) == "ekf" ? " --out -" : "");
        const auto r = runCli(command, args);
        // ekf refuses a file with a bad row (3); magcal skips it and judges the rest (1).
        EXPECT_EQ(r.exitCode, std::string(command) == "ekf" ? 3 : 1) << command << ": " << r.out;
        EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << command << " printed ESC";
        EXPECT_EQ(r.out.find('\x07'), std::string::npos) << command << " printed BEL";
        EXPECT_TRUE(contains(r.out, "\\x1B[31m\\x07\\x01zz")) << command << ": " << r.out;
    }
}

TEST(CliRoughEdges, ImuSitlPrintsItsUsageOnlyForUsageErrors) {
    const std::string sitl = IMU_SITL_PATH;
    // A runtime error (unreadable NMEA file): the reason, no usage, exit 1.
    auto r = runCommand(sitl + " --tcp 0 --gps-nmea /nonexistent/track.nmea --duration 1");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "cannot read NMEA file")) << r.out;
    EXPECT_FALSE(contains(r.out, "usage:")) << r.out;
    // A port in use: a second imu-sitl on the first one's port.
    imu::test::SitlProcess first({"--tcp", "auto", "--no-pty"});
    ASSERT_GT(first.tcpPort(), 0);
    r = runCommand(sitl + " --tcp " + std::to_string(first.tcpPort()) + " --no-pty --duration 1");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "imu-sitl: ")) << r.out;
    EXPECT_FALSE(contains(r.out, "usage:")) << r.out;
    // A bad command line: the reason and the usage, exit 2.
    EXPECT_EQ(runCommand(sitl + " --bogus").exitCode, 2);
    EXPECT_TRUE(contains(runCommand(sitl + " --bogus").out, "usage:"));
}

TEST(CliRoughEdges, ImuSitlRefusesToRunWithNoInterface) {
    const auto r = runCommand(std::string(IMU_SITL_PATH) + " --tcp 0 --no-pty --duration 1");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "no interface")) << r.out;
    // With --truth-out that file is all it can be asked for: written, then it stops.
    const auto truth = tempDir() / "truth.json";
    fs::remove(truth);
    const auto t =
        runCommand(std::string(IMU_SITL_PATH) + " --tcp 0 --no-pty --truth-out " + truth.string());
    EXPECT_EQ(t.exitCode, 0) << t.out;
    EXPECT_TRUE(contains(t.out, "wrote the truth to")) << t.out;
    EXPECT_GT(fs::file_size(truth), 100u);
}

TEST(CliRoughEdges, EkfRefusesRowsWhoseTimeGoesBackwards) {
    const auto in = writeFile("backwards.csv",
                              "t,gx,gy,gz,ax,ay,az,mx,my,mz\n"
                              "0.00,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
                              "0.02,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
                              "0.01,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n"
                              "0.03,0,0,0,0,0,-9.81,38.7,-1.2,24.1\n");
    const auto out = tempDir() / "backwards_out.csv";
    fs::remove(out);
    const auto r = runCli("ekf", "--in " + in.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 3) << r.out;
    EXPECT_TRUE(contains(r.out,
                         "data row 3: time 0.01 s is before the previous row's 0.02 s; 1 "
                         "row(s) go back in time"))
        << r.out;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliRoughEdges, MagcalWithThreeSamplesIsInvalid) {
    const auto in = writeFile("three.csv", "t,mx,my,mz\n0,30,0,0\n1,0,30,0\n2,-30,-30,40\n");
    auto r = runCli("magcal", "--in " + in.string() + " --method minmax");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "too few samples")) << r.out;
    EXPECT_TRUE(contains(r.out, "not computable: too few samples")) << r.out;
    EXPECT_FALSE(contains(r.out, "S                 ")) << r.out;
    r = runCli("magcal", "--in " + in.string() + " --json");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "\"paper\":{")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"valid\":false")) << r.out;
    EXPECT_FALSE(contains(r.out, "\"valid\":true")) << r.out;
}

TEST(CliRoughEdges, WmmWarnsWhereTheHorizontalFieldIsWeak) {
    auto r = runCli("wmm", "--lat 90 --lon 0 --date 2026-06-01");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "horizontal 1793.5 nT")) << r.out;
    EXPECT_TRUE(contains(r.out,
                         "warning: horizontal field H = 1793 nT is below 2000 nT: a "
                         "magnetic compass is unreliable here"))
        << r.out;
    r = runCli("wmm", "--lat 90 --lon 0 --date 2026-06-01 --json");
    EXPECT_TRUE(contains(r.out, "\"compass\":\"unreliable\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"warning\":\"horizontal field H = 1793 nT")) << r.out;
    // NOAA's caution zone, 2000..6000 nT.
    r = runCli("wmm", "--lat 84 --lon 0 --date 2026-06-01 --json");
    EXPECT_TRUE(contains(r.out, "\"horizontal_nt\":4698.1,")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"compass\":\"caution\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "below 6000 nT: a magnetic compass is to be used with caution"))
        << r.out;
    // Where it is strong: no warning.
    r = runCli("wmm", "--lat 52 --lon 4 --date 2026-06-01 --json");
    EXPECT_TRUE(contains(r.out, "\"compass\":\"ok\",\"warning\":null")) << r.out;
    EXPECT_FALSE(contains(r.out, "warning:")) << r.out;
}

}  // namespace
