#pragma once
// Sub-command registry of imustation-cli. Each cmd_*.cpp registers one command:
//   static const imu::cli::Registration reg{"name", "one-line summary", usageText, &run};
#include <string>
#include <vector>

namespace imu::cli {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
    const char* name;
    const char* summary;
    const char* usage;
    CommandFn run;
};

std::vector<Command>& registry();

struct Registration {
    Registration(const char* name, const char* summary, const char* usage, CommandFn run) {
        registry().push_back(Command{name, summary, usage, run});
    }
};

// Exit codes shared by all commands.
constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;      // bad command line
constexpr int kExitInput = 3;      // unreadable or malformed input
constexpr int kExitFailure = 1;    // the operation ran but failed (e.g. a calibration verdict)

}  // namespace imu::cli
