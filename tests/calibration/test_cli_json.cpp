// imustation-cli magcal --in cal.json: the wizard's export is accepted and fitted again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/run_cli.hpp"
#include "../support/sim_magcal_input.hpp"
#include "calibration/cal_json.hpp"
#include "sim/simulator.hpp"

namespace imu::calibration {
namespace {

using testing_support::CliRun;

CliRun run(const std::string& args) {
    return testing_support::runCli("magcal", args);
}

TEST(MagcalCliJson, AcceptsTheWizardsExport) {
    if (!testing_support::cliBuilt()) GTEST_SKIP() << "imustation-cli not built";
    sim::SimConfig config;
    config.durationS = 30;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    const MagCalInput in = testing_support::simulatedMagCalInput(simulator, config);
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
