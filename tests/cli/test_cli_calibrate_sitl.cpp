// imustation-cli calibrate against the firmware (imu-sitl --motion tumble --speed 4 over TCP):
// the headless guided calibration reaches 100 % from the live session (the WMM field at the
// device's GPS fix), prints progress and hints, writes the wizard's JSON, writes S/B back verified
// and stored (a restart on the same storage holds exactly the chosen values, within 2 % of the
// simulator's distortions); a board that does not turn times out with the reason, its JSON still
// written and nothing sent.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "calibration/cal_json.hpp"
#include "sitl/sitl_client.hpp"
#include "support/run_cli.hpp"
#include "support/sim_truth.hpp"

namespace {

namespace fs = std::filesystem;
using imu::testing_support::runCli;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

fs::path tempPath(const std::string& name) {
    const auto dir = fs::temp_directory_path() / ("imu_test_cli_cal_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

std::string specOf(const imu::test::SitlProcess& sitl) {
    return "tcp:127.0.0.1:" + std::to_string(sitl.tcpPort());
}

// "NAME   value" lines of `param get` as the value of NAME.
double paramValue(const std::string& out, const std::string& name) {
    const auto at = out.find(name + " ");
    return at == std::string::npos ? NAN : std::strtod(out.c_str() + at + name.size(), nullptr);
}

TEST(CliCalibrateSitl, TumblingBoardIsCalibratedWrittenAndStored) {
    const auto storage = tempPath("storage.bin");
    const auto truthPath = tempPath("truth.json");
    const auto json = tempPath("cal.json");
    fs::remove(storage);
    fs::remove(json);
    imu::calibration::ScaleBias chosen;
    {
        imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty", "--motion", "tumble", "--speed",
                                     "4", "--storage", storage.string(), "--truth-out",
                                     truthPath.string()});
        ASSERT_GT(sitl.tcpPort(), 0);
        const auto r = runCli(
            "calibrate", specOf(sitl) + " --out " + json.string() + " --write --duration 90 --gps");
        std::printf("%s", r.out.c_str());
        ASSERT_EQ(r.exitCode, 0) << r.out;
        // Progress with the coverage, the samples and what to do next, once a second.
        EXPECT_TRUE(contains(r.out, "progress ")) << r.out;
        EXPECT_TRUE(contains(r.out, "coverage ")) << r.out;
        EXPECT_TRUE(contains(r.out, " spikes, ")) << r.out;
        EXPECT_TRUE(contains(r.out, "next: ")) << r.out;
        EXPECT_TRUE(contains(r.out, "progress 100 %")) << r.out;
        EXPECT_TRUE(contains(r.out, "collection complete")) << r.out;
        // --gps: the WMM at the simulated receiver's fix, which the simulated field matches.
        EXPECT_TRUE(contains(r.out, "expected field (WMM): F = ")) << r.out;  // today's WMM
        // The result with its quality figures, and the wizard's choice.
        EXPECT_TRUE(contains(r.out, "verdict             good")) << r.out;
        EXPECT_TRUE(contains(r.out, "residual ")) << r.out;
        EXPECT_TRUE(contains(r.out, "heading           predicted ")) << r.out;
        EXPECT_TRUE(contains(r.out, "Preselected: the ellipsoid's diagonal")) << r.out;
        EXPECT_TRUE(contains(r.out, "chosen (diagonal)")) << r.out;
        EXPECT_TRUE(contains(r.out, "write-back: ")) << r.out;

        // The JSON is the wizard's: it reads back, with the samples and the choice.
        const auto file = imu::calibration::readCalibrationJsonFile(json.string());
        ASSERT_TRUE(file) << file.error();
        EXPECT_EQ(file->chosenSource, imu::calibration::ScaleBiasSource::Diagonal);
        EXPECT_TRUE(file->result.good);
        EXPECT_GE(file->samples.mag.size(), 600u);
        ASSERT_TRUE(file->location);
        ASSERT_TRUE(file->wmm);
        EXPECT_NEAR(file->wmm->totalMicroTesla, 45.7, 0.5);
        chosen = file->chosen;
        // magcal fits the file's samples again.
        EXPECT_EQ(runCli("magcal", "--in " + json.string()).exitCode, 0);
    }

    // Restart on the same storage: the device holds exactly what was chosen...
    imu::test::SitlProcess again({"--tcp", "auto", "--no-pty", "--storage", storage.string()});
    ASSERT_GT(again.tcpPort(), 0);
    const auto r = runCli("param", "get " + specOf(again) + " 'MAG_S?' 'MAG_B?'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const char* names[6] = {"MAG_SX", "MAG_SY", "MAG_SZ", "MAG_BX", "MAG_BY", "MAG_BZ"};
    for (int i = 0; i < 6; ++i) {
        const double want = i < 3 ? chosen.scale[i] : chosen.offset[i - 3];
        EXPECT_FLOAT_EQ(float(paramValue(r.out, names[i])), float(want)) << names[i] << r.out;
    }
    // ... and that is within 2 % of the simulator's distortions.
    const auto truth = imu::testing_support::readTrueScaleBias(truthPath.string());
    ASSERT_TRUE(truth);
    for (int i = 0; i < 3; ++i) {
        EXPECT_LT(std::abs(chosen.scale[i] - truth->scale[i]) / truth->scale[i], 0.02) << i;
        EXPECT_LT(std::abs(chosen.offset[i] - truth->offset[i]) / truth->fieldUt, 0.02) << i;
    }
}

TEST(CliCalibrateSitl, StillBoardTimesOutWithTheReasonAndWritesNothing) {
    imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty", "--motion", "static"});
    ASSERT_GT(sitl.tcpPort(), 0);
    const auto json = tempPath("still.json");
    fs::remove(json);
    const auto r =
        runCli("calibrate", specOf(sitl) + " --out " + json.string() + " --write --duration 3");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "not complete: insufficient coverage")) << r.out;
    EXPECT_TRUE(contains(r.out, "collection timed out")) << r.out;
    EXPECT_TRUE(contains(r.out, "nothing written (--force writes anyway)")) << r.out;
    EXPECT_TRUE(imu::calibration::readCalibrationJsonFile(json.string()));
    EXPECT_EQ(runCli("param", "get " + specOf(sitl) + " MAG_SX").out, "MAG_SX           1\n");

    EXPECT_EQ(runCli("calibrate", specOf(sitl)).exitCode, 2);  // no --out
    EXPECT_EQ(runCli("calibrate", "tcp:127.0.0.1:1 --out " + json.string()).exitCode, 4);
}

}  // namespace
