// imustation-cli soak SPEC: the ground station's core without a window (link, vehicle state and
// series, .tlog recorder, host EKF) on a live stream for a long time, printing resident memory,
// queue sizes and drop counters every --interval (scripts/soak runs it against imu-sitl
// --speed 0; issue 15).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "command.hpp"
#include "vehicle/soak.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli soak SPEC [--duration S] [--interval S] [--record FILE]\n"
    "Runs the ground station's core without a window on the link SPEC: the link and codec,\n"
    "the vehicle state and plot series, the .tlog recorder and the host EKF (stepped 30 times\n"
    "a second, as the Host EKF dock does). Every --interval it prints resident memory, queue\n"
    "sizes (series, status texts, host EKF backlog, recorder buffer) and what was dropped;\n"
    "then a summary.\n"
    "  SPEC           tcp:HOST:PORT | serial:/dev/ttyUSB0:921600 | ... (as imustation --connect)\n"
    "  --duration S   seconds to run (default 60; 0 = until Ctrl-C)\n"
    "  --interval S   seconds between lines (default 60)\n"
    "  --record FILE  record the stream to FILE (default: no recording)\n"
    "  --warm-up S    memory growth is counted from the first line after S seconds (default\n"
    "                 the interval)\n"
    "Exit code 1 when anything was dropped or no frame arrived.\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("soak", code, message);
}

int runSoak(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"duration", "interval", "record", "warm-up"}, {});
    const double seconds = args.number("duration", 60);
    const double interval = args.number("interval", 60);
    const double warmUp = args.number("warm-up", interval);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1)
        return fail(kExitUsage, "expected one link SPEC (see --help)");
    if (seconds < 0) return fail(kExitUsage, "--duration must be >= 0");
    if (!(interval > 0)) return fail(kExitUsage, "--interval must be > 0");
    if (warmUp < 0) return fail(kExitUsage, "--warm-up must be >= 0");

    imu::vehicle::SoakOptions options;
    options.spec = args.positional()[0];
    options.recordPath = args.valueOr("record", "");
    imu::vehicle::Soak soak(options);
    std::string error;
    if (!soak.start(error)) return fail(kExitFailure, error);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    if (seconds > 0)
        std::printf("soak %s for %.0f s, a line every %.0f s\n", options.spec.c_str(), seconds,
                    interval);
    else
        std::printf("soak %s until stopped, a line every %.0f s\n", options.spec.c_str(), interval);
    std::fflush(stdout);

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto tick = std::chrono::microseconds(33333);  // the GUI's 30 Hz refresh
    auto nextLine = start + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(interval));
    std::vector<imu::vehicle::SoakSample> samples;
    samples.push_back(soak.sample());
    while (!gStop &&
           (seconds == 0 || Clock::now() - start < std::chrono::duration<double>(seconds))) {
        std::this_thread::sleep_for(tick);
        soak.tick();
        if (Clock::now() < nextLine) continue;
        nextLine +=
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval));
        samples.push_back(soak.sample());
        std::printf("%s\n", imu::vehicle::formatSoakSample(samples.back()).c_str());
        std::fflush(stdout);
    }
    soak.tick();
    samples.push_back(soak.sample());
    soak.stop();
    std::printf("%s\n", imu::vehicle::formatSoakSample(samples.back()).c_str());
    const auto summary = imu::vehicle::summariseSoak(samples, warmUp);
    std::printf("%s\n", imu::vehicle::formatSoakSummary(summary).c_str());
    return summary.frames > 0 && summary.dropped == 0 ? kExitOk : kExitFailure;
}

const imu::cli::Registration reg{
    "soak", "Run the ground station's core on a link for a long time, printing memory and queues",
    kUsage, &runSoak};

}  // namespace
