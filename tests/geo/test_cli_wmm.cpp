// imustation-cli wmm / wmm-convert end to end: output format and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#ifdef IMU_CLI_PATH

namespace {

struct CliRun {
    int exitCode;
    std::string out;
};

CliRun runCli(const std::string& args) {
    const std::string command = std::string("'") + IMU_CLI_PATH + "' " + args + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return {-1, ""};
    std::string out;
    char buf[512];
    while (size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

constexpr int kExitUsage = 2;

TEST(CliWmm, HanoiPrintsNameValueUnitLines) {
    const CliRun r = runCli("wmm --lat 21.0285 --lon 105.8542 --alt 10 --date 2026-12-13");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    std::istringstream lines(r.out);
    std::vector<std::string> names;
    std::map<std::string, std::pair<double, std::string>> values;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        std::string name, unit, extra;
        double value = 0;
        ASSERT_TRUE(fields >> name >> value >> unit) << "bad line '" << line << "'";
        EXPECT_FALSE(fields >> extra) << "extra field in '" << line << "'";
        names.push_back(name);
        values[name] = {value, unit};
    }
    const std::vector<std::string> expected = {"declination", "inclination", "horizontal", "north",
                                               "east",        "down",        "total"};
    EXPECT_EQ(names, expected) << r.out;
    EXPECT_EQ(values["declination"].second, "deg");
    EXPECT_EQ(values["inclination"].second, "deg");
    for (const char* n : {"horizontal", "north", "east", "down", "total"})
        EXPECT_EQ(values[n].second, "nT") << n;
    EXPECT_NEAR(values["declination"].first, -1.74, 0.01);
    EXPECT_NEAR(values["inclination"].first, 31.9, 0.05);
    EXPECT_NEAR(values["total"].first, 45700, 50);
    std::printf("%s", r.out.c_str());
}

TEST(CliWmm, BadInputIsAUsageError) {
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"wmm --lat 91 --lon 0 --date 2026-01-01", "out of range -90..90"},
        {"wmm --lat abc --lon 0 --date 2026-01-01", "not a number"},
        {"wmm --lat 10 --lon 0 --date 2026-02-30", "out of range 1..28"},
        {"wmm --lat 10 --lon 0 --date 13/12/2026", "YYYY-MM-DD"},
        {"wmm --lat 10 --lon 0 --date 2031-01-01", "validity 2025.0 to 2030.0"},
        {"wmm --lat 10 --lon 0 --date 2024-12-31", "validity 2025.0 to 2030.0"},
        {"wmm --lat 10 --lon 0", "missing --date"},
        {"wmm --lat 10 --lon 0 --date 2026-01-01 --bogus 1", "unknown option --bogus"},
    };
    for (const auto& c : cases) {
        const CliRun r = runCli(c.args);
        EXPECT_EQ(r.exitCode, kExitUsage) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
    }
}

TEST(CliWmm, MissingModelFolderIsAnInputError) {
    const CliRun r = runCli("wmm --lat 10 --lon 0 --date 2026-01-01 --model-dir /nonexistent");
    EXPECT_EQ(r.exitCode, 3) << r.out;
    EXPECT_NE(r.out.find("not found in '/nonexistent'"), std::string::npos) << r.out;
}

TEST(CliWmmConvert, WritesBothFiles) {
    namespace fs = std::filesystem;
    const fs::path out =
        fs::temp_directory_path() / ("imu_cli_wmm_convert_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const CliRun r = runCli(std::string("wmm-convert --cof '") + IMU_RESOURCE_SOURCE_DIR +
                            "/magnetic/WMM2025.COF' --out '" + out.string() + "' --name test2025");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(fs::exists(out / "test2025.wmm"));
    EXPECT_EQ(fs::file_size(out / "test2025.wmm.cof"), 2728u);
    fs::remove_all(out);

    EXPECT_EQ(runCli("wmm-convert --out /tmp").exitCode, kExitUsage);
    EXPECT_EQ(runCli("wmm-convert --cof /nonexistent.COF --out /tmp").exitCode, 3);
}

}  // namespace

#endif  // IMU_CLI_PATH
