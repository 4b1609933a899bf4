// imustation-cli ports: the serial ports with description, USB VID:PID and serial number;
// --watch keeps listing what is plugged in or out.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "args.hpp"
#include "command.hpp"
#include "link/port_watcher.hpp"
#include "link/serial_ports.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli ports [--watch [--seconds S]] [--path PATH]...\n"
    "Lists the serial ports: name, transport, USB VID:PID, serial number, description.\n"
    "  --watch      keep running and print ports as they are added or removed (Ctrl-C stops)\n"
    "  --seconds S  with --watch: stop after S seconds\n"
    "  --path PATH  also report this tty path (e.g. a pseudo-terminal symlink)\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

std::string orDash(const std::string& s) {
    return s.empty() ? "-" : s;
}

void printPort(const char* prefix, const imu::link::PortInfo& p) {
    std::printf("%s%-22s %-9s %-9s %-16s %s\n", prefix, p.name.c_str(), orDash(p.transport).c_str(),
                orDash(p.usbId()).c_str(), orDash(p.serialNumber).c_str(),
                orDash(p.description).c_str());
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("ports", code, message);
}

int runPorts(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    // --path may repeat: collect it by hand, then parse the rest.
    std::vector<std::string> rest, paths;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        if (argv[i] == "--path") {
            if (i + 1 >= argv.size()) return fail(kExitUsage, "--path needs a value");
            paths.push_back(argv[++i]);
        } else {
            rest.push_back(argv[i]);
        }
    }
    Args args(rest, {"seconds"}, {"watch"});
    const double seconds = args.number("seconds", -1);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");

    std::printf("  %-22s %-9s %-9s %-16s %s\n", "name", "transport", "usb_id", "serial_number",
                "description");
    if (!args.has("watch")) {
        auto ports = imu::link::listSerialPorts();
        for (const auto& path : paths)
            if (auto p = imu::link::describePort(path)) ports.push_back(*p);
        for (const auto& p : ports) printPort("  ", p);
        std::printf("%zu port(s)\n", ports.size());
        return kExitOk;
    }

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    imu::link::PortWatcher watcher([](const std::vector<imu::link::PortInfo>& added,
                                      const std::vector<imu::link::PortInfo>& removed) {
        for (const auto& p : removed) printPort("- ", p);
        for (const auto& p : added) printPort("+ ", p);
        std::fflush(stdout);
    });
    for (const auto& path : paths) watcher.watchPath(path);
    watcher.start();
    const auto start = std::chrono::steady_clock::now();
    while (!gStop && (seconds < 0 || std::chrono::steady_clock::now() - start <
                                         std::chrono::duration<double>(seconds)))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    watcher.stop();
    return kExitOk;
}

const imu::cli::Registration reg{
    "ports", "List serial ports (USB ids, serial numbers); --watch hotplug", kUsage, &runPorts};

}  // namespace
