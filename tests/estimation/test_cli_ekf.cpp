// imustation-cli ekf / compare: bad input gives a message naming the line and exit code 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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

TEST(CliCompare, IdenticalFilesHaveZeroError) {
    const auto truth =
        tempFile("truth2.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,0.9,0.1,0,0\n2,1,0,0,0\n");
    const Result r =
        run("compare --truth " + truth.string() + " --att " + truth.string() + " --settle 0");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("0.0000"), std::string::npos) << r.output;
}

}  // namespace
