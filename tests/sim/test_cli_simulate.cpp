// Smoke tests of `imustation-cli simulate`: files written, readable by our own readers,
// reproducible, bad options rejected with exit code 2.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/imu_csv.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = imu::io;

struct CliRun {
    int exitCode = -1;
    std::string out;
};

CliRun cli(const std::string& args) {
    // One stderr file per test process: ctest -j runs this suite's tests side by side.
    const fs::path err =
        fs::temp_directory_path() / ("imu_sim_cli_stderr_" + std::to_string(::getpid()) + ".txt");
    const std::string cmd = std::string(IMU_CLI_PATH) + " simulate " + args + " 2>" + err.string();
    CliRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream e(err);
    std::stringstream ss;
    ss << e.rdbuf();
    r.out += ss.str();
    e.close();
    std::error_code ignored;
    fs::remove(err, ignored);
    return r;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

class SimulateCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("imu_sim_cli_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST_F(SimulateCli, WritesReadableFilesReproducibly) {
    const std::string common = "--profile tumble --duration 2 --rate 100 --seed 5 --mag raw";
    CliRun r = cli(common + " --out " + path("a.csv") + " --truth " + path("t.csv") +
                   " --truth-json " + path("t.json") + " --counts " + path("c.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const io::ImuCsvData d = io::readImuCsvFile(path("a.csv"));
    ASSERT_TRUE(d.ok()) << d.error();
    EXPECT_EQ(d.samples.size(), 200u);
    const io::AttitudeCsvData t = io::readAttitudeCsvFile(path("t.csv"));
    ASSERT_TRUE(t.ok()) << t.error();
    EXPECT_EQ(t.rows.size(), 200u);
    EXPECT_NE(slurp(path("t.json")).find("\"mag_soft_iron\""), std::string::npos);
    EXPECT_EQ(slurp(path("c.csv")).rfind("t,gyro_x", 0), 0u);

    ASSERT_EQ(cli(common + " --out " + path("b.csv")).exitCode, 0);
    EXPECT_EQ(slurp(path("a.csv")), slurp(path("b.csv")));
}

TEST_F(SimulateCli, StdoutAndDriveGps) {
    CliRun r = cli("--profile drive --duration 3 --rate 50 --gps-rate 5 --gps " + path("g.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.rfind("t,gx,gy,gz,ax,ay,az,mx,my,mz\n", 0), 0u);
    std::istringstream in(r.out.substr(0, r.out.rfind("simulate:")));
    EXPECT_EQ(io::readImuCsv(in).samples.size(), 150u);
    const std::string gps = slurp(path("g.csv"));
    EXPECT_EQ(std::count(gps.begin(), gps.end(), '\n'), 16);  // header + 15 fixes
}

TEST_F(SimulateCli, HardProfilesAndARampedDisturbance) {
    for (const char* name : {"translation", "fastrotation", "magdisturbance", "vibration"}) {
        CliRun r = cli(std::string("--profile ") + name + " --duration 1 --out " + path("h.csv"));
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.out;
        EXPECT_NE(r.out.find(std::string("simulate: ") + name), std::string::npos) << r.out;
        EXPECT_EQ(io::readImuCsvFile(path("h.csv")).samples.size(), 100u) << name;
    }
    // magdisturbance brings its own episodes; --disturbance adds one with a ramp.
    ASSERT_EQ(cli("--profile magdisturbance --duration 10 --disturbance 1,3,0,20,0,0.5 --out " +
                  path("m.csv") + " --truth-json " + path("m.json"))
                  .exitCode,
              0);
    const std::string json = slurp(path("m.json"));
    EXPECT_NE(json.find("\"ramp_s\": 0.5"), std::string::npos) << json;
    // nlohmann writes a double with its decimal point: 1.0, 60.0.
    EXPECT_NE(json.find("\"ramp_s\": 1.0,\n      \"period_s\": 60.0"), std::string::npos) << json;
    EXPECT_EQ(cli("--profile static --disturbance 1,3,0,20,0,-1 --out " + path("x.csv")).exitCode,
              2);
}

TEST_F(SimulateCli, BadOptionsExitWithUsageError) {
    for (const char* bad : {"--profile bogus", "", "--profile static --rate x",
                            "--profile static --frame xyz", "--profile static --mag half",
                            "--profile static --outages 5", "--profile static --nonsense 1"}) {
        const CliRun r = cli(std::string(bad) + " --out " + path("x.csv"));
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out;
        EXPECT_NE(r.out.find("simulate"), std::string::npos) << bad;
    }
    EXPECT_EQ(cli("--profile static --duration 1 --out /nonexistent/dir/x.csv").exitCode, 1);
}

}  // namespace
