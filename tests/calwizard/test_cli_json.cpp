// imustation-cli magcal --in cal.json: the wizard's export is accepted and fitted again.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "calibration/cal_json.hpp"
#include "sim/simulator.hpp"

#ifndef IMU_CLI_PATH
#define IMU_CLI_PATH ""
#endif

namespace imu::calibration {
namespace {

struct CliRun {
    int exitCode = -1;
    std::string out;
};

CliRun run(const std::string& args) {
    CliRun r;
    const std::string cmd = std::string(IMU_CLI_PATH) + " magcal " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST(MagcalCliJson, AcceptsTheWizardsExport) {
    if (std::string(IMU_CLI_PATH).empty()) GTEST_SKIP() << "imustation-cli not built";
    sim::SimConfig config;
    config.durationS = 30;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    MagCalInput in;
    sim::SimStep step;
    while (simulator.next(step)) {
        in.mag.push_back(step.imu.mag);
        in.magValid.push_back(step.imu.magValid);
        in.accel.push_back(step.imu.accel);
    }
    const Eigen::Vector3d e = config.earthFieldNedUt;
    in.expected = ExpectedField{e.norm(), std::atan2(e[2], e.head<2>().norm())};
    const MagCalReport report = calibrateMagnetometer(in);
    const auto dir = std::filesystem::temp_directory_path();
    const std::string path = (dir / ("calwizard_cli_" + std::to_string(::getpid()) + ".json"));
    ASSERT_TRUE(
        writeCalibrationJsonFile(makeCalibrationFile(report, in, ScaleBiasSource::Paper), path));
    const CliRun ok = run("--in " + path);
    std::printf("%s", ok.out.c_str());
    EXPECT_EQ(ok.exitCode, report.good() ? 0 : 1);
    EXPECT_NE(ok.out.find("verdict             good"), std::string::npos);
    EXPECT_NE(ok.out.find("WMM"), std::string::npos);  // the file's field is used

    {
        std::ofstream bad(path, std::ios::trunc);
        bad << "{\"format\":\"imustation-magcal\",\"version\":1,";
    }
    const CliRun broken = run("--in " + path);
    std::printf("%s", broken.out.c_str());
    EXPECT_EQ(broken.exitCode, 3);
    EXPECT_NE(broken.out.find(path), std::string::npos);
    EXPECT_NE(broken.out.find("not valid JSON"), std::string::npos);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace imu::calibration
