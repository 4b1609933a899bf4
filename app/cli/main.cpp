// imustation-cli: headless tools of the imustation ground station.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "command.hpp"
#include "version.hpp"

namespace imu::cli {
std::vector<Command>& registry() {
    static std::vector<Command> commands;
    return commands;
}
}  // namespace imu::cli

namespace {
void printHelp(std::FILE* out) {
    std::fprintf(out, "imustation-cli %s\nusage: imustation-cli COMMAND [OPTIONS]\n\ncommands:\n",
                 imu::versionString());
    auto commands = imu::cli::registry();
    std::sort(commands.begin(), commands.end(),
              [](const auto& a, const auto& b) { return std::strcmp(a.name, b.name) < 0; });
    for (const auto& c : commands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
    std::fprintf(out, "\n'imustation-cli COMMAND --help' shows a command's options.\n");
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        printHelp(stderr);
        return imu::cli::kExitUsage;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printHelp(stdout);
        return imu::cli::kExitOk;
    }
    if (name == "--version") {
        std::printf("imustation-cli %s\n", imu::versionString());
        return imu::cli::kExitOk;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    for (const auto& c : imu::cli::registry()) {
        if (name != c.name) continue;
        if (std::find(args.begin(), args.end(), "--help") != args.end()) {
            std::printf("%s", c.usage);
            return imu::cli::kExitOk;
        }
        return c.run(args);
    }
    std::fprintf(stderr, "imustation-cli: unknown command '%s'\n\n", name.c_str());
    printHelp(stderr);
    return imu::cli::kExitUsage;
}
