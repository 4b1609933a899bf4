// imustation-cli magcal end to end: CSV in, exit code and printed figures out.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/run_cli.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"
#include "synthetic_mag.hpp"

namespace imu::calibration {
namespace {

namespace fs = std::filesystem;

using testing_support::CliRun;

CliRun run(const std::string& args) {
    return testing_support::runCli("magcal", args);
}

class MagcalCli : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!testing_support::cliBuilt()) GTEST_SKIP() << "imustation-cli not built";
        dir_ = fs::temp_directory_path() / ("magcal_cli_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

const double kDip = imu::units::degToRad(31.9);

TEST_F(MagcalCli, GoodTumbleFullLayoutIsGoodAndPrintsThePaperParameters) {
    const auto t = testing::tumble(3000, 45.7, kDip, testing::fullSoftIron(), 0.2);
    std::ofstream f(path("good.csv"));
    f << "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
    for (std::size_t i = 0; i < t.mag.size(); ++i)
        f << i * 0.02 << ",0,0,0," << t.accel[i][0] << "," << t.accel[i][1] << "," << t.accel[i][2]
          << "," << t.mag[i][0] << "," << t.mag[i][1] << "," << t.mag[i][2] << "\n";
    f.close();
    const CliRun r = run("--in " + path("good.csv") +
                         " --lat 21.0285 --lon 105.8542 --alt 10 --date 2026-12-01");
    std::printf("%s", r.out.c_str());
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("verdict             good"), std::string::npos);
    EXPECT_NE(r.out.find("  S     "), std::string::npos);
    EXPECT_NE(r.out.find("WMM"), std::string::npos);
    const CliRun j = run("--in " + path("good.csv") + " --json --method ellipsoid");
    EXPECT_EQ(j.exitCode, 0);
    EXPECT_NE(j.out.find("\"verdict\":\"good\""), std::string::npos);
    EXPECT_NE(j.out.find("\"soft_iron\":[["), std::string::npos);
}

TEST_F(MagcalCli, CountsWithOverflowAndHalfCoverageFail) {
    const auto raw =
        testing::distort(testing::spiralDirections(2000, 0.5), 45.7, testing::fullSoftIron(), 0.2);
    std::ofstream f(path("half.csv"));
    f << "t,mx,my,mz\n";
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const Eigen::Vector3d c = raw[i] * gy85::hmc5883l::kLsbPerMicroTesla;  // GN1 counts
        if (i % 50 == 0)
            f << i * 0.01 << ",-4096,-4096,-4096\n";
        else
            f << i * 0.01 << "," << std::lround(c[0]) << "," << std::lround(c[1]) << ","
              << std::lround(c[2]) << "\n";
    }
    f.close();
    const CliRun r = run("--in " + path("half.csv") + " --counts --gain 1");
    std::printf("%s", r.out.c_str());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("40 overflow"), std::string::npos);
    EXPECT_NE(r.out.find("saturation"), std::string::npos);
    EXPECT_NE(r.out.find("insufficient coverage"), std::string::npos);
}

TEST_F(MagcalCli, BadArgumentsAndInput) {
    EXPECT_EQ(run("").exitCode, 2);
    EXPECT_EQ(run("--in x.csv --method magic").exitCode, 2);
    EXPECT_EQ(run("--in x.csv --counts --gain 9").exitCode, 2);
    EXPECT_EQ(run("--in x.csv --lat 10").exitCode, 2);
    EXPECT_EQ(run("--in " + path("missing.csv")).exitCode, 3);
    std::ofstream(path("junk.csv")) << "t,mx,my,mz\n1,abc,2,3\n";
    const CliRun junk = run("--in " + path("junk.csv"));
    EXPECT_EQ(junk.exitCode, 3);
    EXPECT_NE(junk.out.find("line 2"), std::string::npos);
}

}  // namespace
}  // namespace imu::calibration
