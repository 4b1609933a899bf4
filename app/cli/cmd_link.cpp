// imustation-cli link SPEC: connect (auto-baud on serial), print the link's health every second,
// then a summary. The link, parser and statistics are the ground station's own (core/vehicle).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include "args.hpp"
#include "command.hpp"
#include "protocol/registry.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli link SPEC [--seconds S] [--forward udp:HOST:PORT]...\n"
    "Connects to a MAVLink device and prints the link statistics once a second: bytes/s,\n"
    "frames/s per message, checksum errors, loss % (sequence gaps), heartbeat age, state.\n"
    "  SPEC         serial:/dev/ttyUSB0:921600 | serial:/dev/ttyUSB0:auto | /dev/ttyUSB0 (auto)\n"
    "               | tcp:HOST:PORT | udp:PORT (listen) | udp:HOST:PORT\n"
    "  --seconds S  stop after S seconds (default 10; 0 = until Ctrl-C)\n"
    "  --forward udp:HOST:PORT  also send every frame from the device to HOST:PORT, and what\n"
    "               comes back to the device (QGroundControl, MAVProxy...); repeatable\n"
    "Exit code 1 when no valid frame arrived.\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("link", code, message);
}

std::string perMessage(const imu::link::LinkStatsSnapshot& s) {
    std::string out;
    for (const auto& [id, rate] : s.framesPerSecondById) {
        const auto name = imu::mavlink::messageName(id);
        char item[64];
        std::snprintf(item, sizeof item, " %s=%.0f",
                      name.empty() ? ("#" + std::to_string(id)).c_str() : std::string(name).c_str(),
                      rate);
        out += item;
    }
    return out;
}

int runLink(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"seconds", "forward"}, {});
    const double seconds = args.number("seconds", 10);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1)
        return fail(kExitUsage, "expected one link SPEC (see --help)");
    if (seconds < 0) return fail(kExitUsage, "--seconds must be >= 0");

    std::string error;
    imu::vehicle::MavlinkSourceOptions options;
    for (const std::string& text : args.values("forward")) {
        const auto target = imu::link::parseForwardTarget(text, error);
        if (!target) return fail(kExitUsage, "--forward: " + error);
        options.forwards.push_back(*target);
    }
    imu::vehicle::Vehicle vehicle(1000);
    auto source = imu::vehicle::MavlinkTelemetrySource::fromSpec(args.positional()[0], vehicle,
                                                                 error, options);
    if (!source) return fail(kExitUsage, error);
    if (!source->start(error)) return fail(kExitFailure, error);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::printf("link %s\n", source->description().c_str());

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto nextPrint = start + std::chrono::seconds(1);
    while (!gStop &&
           (seconds == 0 || Clock::now() - start < std::chrono::duration<double>(seconds))) {
        std::this_thread::sleep_until(
            std::min(nextPrint, Clock::now() + std::chrono::milliseconds(50)));
        if (Clock::now() < nextPrint) continue;
        nextPrint += std::chrono::seconds(1);
        const auto s = source->linkStats();
        const auto rc = source->runnerCounters();
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        char hb[32] = "none";
        if (s.heartbeatAgeSeconds) std::snprintf(hb, sizeof hb, "%.1fs", *s.heartbeatAgeSeconds);
        // The state as the GUI shows it: connecting / connected / no data / communication lost /
        // failed / reconnecting.
        const imu::vehicle::LinkHealth health = vehicle.linkHealth();
        std::printf("%5.1fs %-18s %7.0f B/s %6.0f frames/s crc_err %llu loss %.2f%% hb %s%s%s\n", t,
                    imu::vehicle::toString(health.state), s.bytesInPerSecond, s.framesPerSecond,
                    static_cast<unsigned long long>(s.checksumErrors), s.lossPercent, hb,
                    rc.baud ? (" baud " + std::to_string(rc.baud)).c_str() : "",
                    perMessage(s).c_str());
        if (!health.error.empty()) std::printf("       %s\n", health.error.c_str());
        std::fflush(stdout);
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const auto s = source->linkStats();
    const auto rc = source->runnerCounters();
    const auto progress = vehicle.parameterProgress();
    source->stop();
    for (const auto& f : source->forwardCounters())
        std::printf("forward %s\n", imu::link::describe(f).c_str());

    const double lost = s.framesLost + s.frames > 0
                            ? 100.0 * double(s.framesLost) / double(s.framesLost + s.frames)
                            : 0.0;
    std::printf(
        "summary: %.1f s, %llu bytes (%.0f B/s), %llu frames (%.0f/s), %llu checksum errors, "
        "%llu frames lost (%.2f%%), %llu connect(s), parameters %s %zu/%zu\n",
        elapsed, static_cast<unsigned long long>(s.bytesIn), s.bytesIn / elapsed,
        static_cast<unsigned long long>(s.frames), s.frames / elapsed,
        static_cast<unsigned long long>(s.checksumErrors),
        static_cast<unsigned long long>(s.framesLost), lost,
        static_cast<unsigned long long>(rc.connects), imu::vehicle::toString(progress.state),
        progress.received, progress.expected);
    return s.frames > 0 ? kExitOk : kExitFailure;
}

const imu::cli::Registration reg{"link", "Connect to a MAVLink device and print link statistics",
                                 kUsage, &runLink};

}  // namespace
