// imustation-cli record SPEC: records everything received from (and sent to) a MAVLink device
// into a .tlog, headless, then prints a summary. The link and the recorder are core's.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "command.hpp"
#include "link/link_factory.hpp"
#include "link/link_runner.hpp"
#include "link/link_spec.hpp"
#include "link/mavlink_forwarder.hpp"
#include "log/tlog_recorder.hpp"
#include "log/tlog_writer.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_param.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli record SPEC [--out FILE.tlog | --folder DIR] [--duration S]\n"
    "                              [--no-params] [--until-closed] [--forward udp:HOST:PORT]...\n"
    "Records the MAVLink stream of a device into a standard .tlog ([uint64 big-endian us since\n"
    "the Unix epoch][frame] per record; received and sent frames in arrival order).\n"
    "  SPEC         serial:/dev/ttyUSB0:921600 | tcp:HOST:PORT | udp:PORT | udp:HOST:PORT\n"
    "  --out FILE   the log file (created or truncated)\n"
    "  --folder DIR a new YYYY-MM-DD_HH-MM-SS.tlog in DIR (default: current folder)\n"
    "  --duration S stop after S seconds (default 10; 0 = until Ctrl-C)\n"
    "  --no-params  do not request the parameter list at start (the host EKF replay uses it)\n"
    "  --until-closed  stop when the device closes the link (e.g. imu-sitl --duration ended)\n"
    "  --forward udp:HOST:PORT  also send every frame from the device to HOST:PORT, and what\n"
    "               comes back to the device (recorded as sent); repeatable\n"
    "The file is flushed to disk every 250 ms. Exit code 1 when the link cannot open (at once,\n"
    "no file is created), nothing was received or the file could not be written.\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("record", code, message);
}

int runRecord(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"out", "folder", "duration", "forward"}, {"no-params", "until-closed"});
    const double seconds = args.number("duration", 10);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1) return fail(kExitUsage, "expected one link SPEC");
    if (seconds < 0) return fail(kExitUsage, "--duration must be >= 0");
    if (args.has("out") && args.has("folder"))
        return fail(kExitUsage, "--out and --folder exclude each other");
    const auto spec = imu::link::parseLinkSpec(args.positional()[0]);
    if (!spec) return fail(kExitUsage, spec.error);
    std::vector<imu::link::ForwardTarget> forwards;
    for (const std::string& text : args.values("forward")) {
        std::string error;
        const auto target = imu::link::parseForwardTarget(text, error);
        if (!target) return fail(kExitUsage, "--forward: " + error);
        forwards.push_back(*target);
    }

    // Connect first: a link that cannot open is reported at once and leaves no file behind.
    // Bytes that arrive before the file is open wait in `early` (the runner thread's callback).
    imu::log::TlogWriter writer;
    std::optional<imu::log::TlogRecorder> recorder;
    std::mutex recorderMutex;
    std::vector<std::uint8_t> early;
    imu::link::LinkRunner runner(imu::link::makeLink(*spec.spec));
    imu::link::MavlinkForwarder forwarder(forwards);
    if (!forwards.empty()) {
        std::string error;
        const bool started = forwarder.start(
            [&](std::span<const std::uint8_t> bytes) {
                if (!runner.send(bytes)) return;
                std::lock_guard lock(recorderMutex);
                if (recorder) recorder->sent(bytes);
            },
            error);
        if (!started) return fail(kExitFailure, error);
    }
    runner.setBytesCallback([&](std::span<const std::uint8_t> bytes) {
        forwarder.fromVehicle(bytes);
        std::lock_guard lock(recorderMutex);
        if (recorder)
            recorder->received(bytes);
        else
            early.insert(early.end(), bytes.begin(), bytes.end());
    });
    runner.setStateCallback([&](imu::link::LinkState state, const std::string&) {
        if (state != imu::link::LinkState::Open) return;
        std::lock_guard lock(recorderMutex);
        if (recorder)
            recorder->newConnection();
        else
            early.clear();
    });
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    runner.start();
    const auto connectStart = std::chrono::steady_clock::now();
    while (!gStop && runner.state() != imu::link::LinkState::Open) {
        if (seconds > 0 && std::chrono::steady_clock::now() - connectStart >
                               std::chrono::duration<double>(seconds)) {
            runner.stop();
            return fail(kExitFailure, runner.describe() + " did not open within --duration (" +
                                          args.valueOr("duration", "10") + " s; nothing recorded)");
        }
        if (!runner.lastError().empty()) {
            const std::string why = runner.lastError();
            runner.stop();
            return fail(kExitFailure, "cannot connect to " + runner.describe() + ": " + why +
                                          " (nothing recorded)");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (gStop) {
        runner.stop();
        return fail(kExitFailure, "stopped before the link opened (nothing recorded)");
    }
    const bool opened = args.has("out") ? writer.open(*args.value("out"))
                                        : writer.openInFolder(args.valueOr("folder", "."));
    if (!opened) {
        runner.stop();
        return fail(kExitFailure, writer.lastError());
    }
    {
        std::lock_guard lock(recorderMutex);
        recorder.emplace(writer);
        if (!early.empty()) recorder->received(early);
        early.clear();
    }
    std::printf("recording %s to %s\n", runner.describe().c_str(), writer.path().c_str());
    std::fflush(stdout);

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    bool paramsRequested = args.has("no-params");
    const bool untilClosed = args.has("until-closed");
    bool wasOpen = false;
    while (!gStop &&
           (seconds == 0 || Clock::now() - start < std::chrono::duration<double>(seconds))) {
        const bool open = runner.state() == imu::link::LinkState::Open;
        if (untilClosed && wasOpen && !open) break;
        wasOpen = wasOpen || open;
        if (!paramsRequested && runner.state() == imu::link::LinkState::Open) {
            imu::mavlink::Encoder encoder(255, 190);  // a ground station's ids
            imu::mavlink::msg::ParamRequestList request;
            request.targetSystem = 0;  // all
            request.targetComponent = 0;
            std::uint8_t frame[imu::mavlink::kMaxFrameLength];
            const std::size_t n = encoder.encode(request, frame);
            if (runner.send({frame, n})) {
                std::lock_guard lock(recorderMutex);
                recorder->sent({frame, n});
            }
            paramsRequested = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    runner.stop();
    forwarder.stop();
    writer.close();
    const auto counts = recorder->counts();
    const auto stats = writer.stats();
    std::error_code ec;
    const auto size = std::filesystem::file_size(writer.path(), ec);
    std::printf(
        "summary: %.1f s, received %llu bytes / %llu frames, sent %llu frames, %llu records "
        "written (%llu bytes on disk), %llu dropped, %llu write errors\n",
        elapsed, static_cast<unsigned long long>(counts.bytesReceived),
        static_cast<unsigned long long>(counts.framesReceived),
        static_cast<unsigned long long>(counts.framesSent),
        static_cast<unsigned long long>(stats.records - stats.recordsDropped),
        static_cast<unsigned long long>(ec ? 0 : size),
        static_cast<unsigned long long>(stats.recordsDropped),
        static_cast<unsigned long long>(stats.writeErrors));
    for (const auto& f : forwarder.counters())
        std::printf("forward %s\n", imu::link::describe(f).c_str());
    const auto link = runner.counters();
    std::printf("connections: %llu (%llu lost)\n", static_cast<unsigned long long>(link.connects),
                static_cast<unsigned long long>(link.losses));
    if (counts.unknownSkipped > 0)
        std::printf(
            "not recorded: %llu frames of unknown message ids after damaged bytes or at "
            "a (re)connect (unverifiable, likely not sent)\n",
            static_cast<unsigned long long>(counts.unknownSkipped));
    if (!stats.lastError.empty()) std::printf("error: %s\n", stats.lastError.c_str());
    if (runner.state() != imu::link::LinkState::Open && !runner.lastError().empty())
        std::printf("link: %s\n", runner.lastError().c_str());
    return counts.framesReceived > 0 && stats.writeErrors == 0 ? kExitOk : kExitFailure;
}

const imu::cli::Registration reg{"record", "Record a MAVLink stream to a .tlog", kUsage,
                                 &runRecord};

}  // namespace
