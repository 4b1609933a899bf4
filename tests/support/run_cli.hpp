#pragma once
// Runs imustation-cli (IMU_CLI_PATH, set by the test's CMakeLists) with a command and arguments;
// stdout and stderr together, and the exit code (-1 when it did not exit normally).
#include <sys/wait.h>

#include <cstdio>
#include <string>

#ifndef IMU_CLI_PATH
#define IMU_CLI_PATH ""
#endif

namespace imu::testing_support {

struct CliRun {
    int exitCode = -1;
    std::string out;
};

inline bool cliBuilt() {
    return !std::string(IMU_CLI_PATH).empty();
}

// Any command line through the shell (imu-sitl, ...), stdout and stderr together.
inline CliRun runCommand(const std::string& commandLine) {
    CliRun r;
    FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CliRun runCli(const std::string& command, const std::string& args) {
    return runCommand(std::string(IMU_CLI_PATH) + " " + command + " " + args);
}

}  // namespace imu::testing_support
