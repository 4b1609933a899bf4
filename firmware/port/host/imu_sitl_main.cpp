// imu-sitl: the IMU firmware on a simulated GY-85 board; COM2 on a pty and a TCP server.
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "port/host/com2_endpoints.hpp"
#include "port/host/sitl_board.hpp"

namespace {

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

constexpr const char* kUsage =
    "usage: imu-sitl [options]\n"
    "  --tcp PORT|auto      COM2 TCP server port (default 5760, 0 = off, auto = any free port)\n"
    "  --tcp-host ADDR      address to listen on (default 127.0.0.1)\n"
    "  --pty-link PATH      symlink to COM2's pseudo-terminal\n"
    "  --no-pty             no pseudo-terminal\n"
    "  --storage FILE       parameter storage file (default: RAM, lost at exit)\n"
    "  --motion NAME        static|ratetable|tumble|drive|oneaxis (default static)\n"
    "  --seed N             simulation seed (default 1)\n"
    "  --speed X            simulated time X times real time; 0 = as fast as the consumer reads\n"
    "                       (with --no-pty, at any speed: nothing runs until a TCP client\n"
    "                       connects)\n"
    "  --duration S         stop after S simulated seconds (default: run until SIGINT/SIGTERM)\n"
    "  --gps-nmea FILE      feed a recorded NMEA stream to COM1 instead of the simulated GPS\n"
    "  --gps-rate HZ        simulated GPS fix rate, 1..5 (default 1)\n"
    "  --com2-baud B        COM2 baud rate (default 921600)\n"
    "  --truth-out FILE     write the simulated distortions and biases as JSON (with --tcp 0\n"
    "                       --no-pty: only that, then stop)\n"
    "  --fail-gyro | --fail-accel | --fail-mag   that chip does not answer\n"
    "  --fail-mag-at S      the magnetometer stops answering at S simulated seconds\n"
    "Exit code 2 on a bad command line, 1 when it cannot run (port in use, unreadable file).\n";

struct Options {
    imu::fw::host::SitlOptions board;
    int tcpPort = 5760;  // -1 = auto
    std::string tcpHost = "127.0.0.1";
    std::string ptyLink;
    bool pty = true;
    double speed = 1.0;
    std::string truthOut;
};

bool parseNumber(const char* text, double& out) {
    char* end = nullptr;
    out = std::strtod(text, &end);
    return end != text && *end == '\0';
}

// A bad command line: the reason and the usage, exit 2.
int fail(const std::string& why) {
    std::fprintf(stderr, "imu-sitl: %s\n%s", why.c_str(), kUsage);
    return 2;
}

// A command line that is fine but cannot run (port in use, unreadable file): the reason, exit 1.
int failRuntime(const std::string& why) {
    std::fprintf(stderr, "imu-sitl: %s\n", why.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace imu::fw::host;
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char*& v) {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        const char* v = nullptr;
        double x = 0;
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--tcp") {
            if (!value(v)) return fail("--tcp needs a port");
            if (std::string(v) == "auto") {
                o.tcpPort = -1;
            } else if (!parseNumber(v, x) || x < 0 || x > 65535 || x != static_cast<int>(x)) {
                return fail(std::string("--tcp: bad port '") + v + "'");
            } else {
                o.tcpPort = static_cast<int>(x);
            }
        } else if (a == "--tcp-host") {
            if (!value(v)) return fail("--tcp-host needs an address");
            o.tcpHost = v;
        } else if (a == "--pty-link") {
            if (!value(v)) return fail("--pty-link needs a path");
            o.ptyLink = v;
        } else if (a == "--no-pty") {
            o.pty = false;
        } else if (a == "--storage") {
            if (!value(v)) return fail("--storage needs a file");
            o.board.storagePath = v;
        } else if (a == "--motion") {
            if (!value(v)) return fail("--motion needs a name");
            const auto kind = imu::sim::parseProfileKind(v);
            if (!kind) return fail(std::string("--motion: unknown profile '") + v + "'");
            o.board.motion = *kind;
        } else if (a == "--seed") {
            if (!value(v) || !parseNumber(v, x) || x < 0) return fail("--seed needs a number >= 0");
            o.board.seed = static_cast<std::uint64_t>(x);
        } else if (a == "--speed") {
            if (!value(v) || !parseNumber(v, x) || x < 0 || x > 1000)
                return fail("--speed needs a number in 0..1000");
            o.speed = x;
        } else if (a == "--duration") {
            if (!value(v) || !parseNumber(v, x) || x < 0)
                return fail("--duration needs seconds >= 0");
            o.board.durationS = x;
        } else if (a == "--gps-nmea") {
            if (!value(v)) return fail("--gps-nmea needs a file");
            o.board.gpsNmeaPath = v;
        } else if (a == "--gps-rate") {
            if (!value(v) || !parseNumber(v, x) || x < 1 || x > 5)
                return fail("--gps-rate needs 1..5 Hz");
            o.board.gpsRateHz = x;
        } else if (a == "--com2-baud") {
            if (!value(v) || !parseNumber(v, x) || x < 1200 || x > 4000000)
                return fail("--com2-baud needs 1200..4000000");
            o.board.com2Baud = static_cast<std::uint32_t>(x);
        } else if (a == "--truth-out") {
            if (!value(v)) return fail("--truth-out needs a file");
            o.truthOut = v;
        } else if (a == "--fail-gyro") {
            o.board.failGyro = true;
        } else if (a == "--fail-accel") {
            o.board.failAccel = true;
        } else if (a == "--fail-mag") {
            o.board.failMag = true;
        } else if (a == "--fail-mag-at") {
            if (!value(v) || !parseNumber(v, x) || x < 0)
                return fail("--fail-mag-at needs seconds");
            o.board.failMagAtS = x;
        } else {
            return fail("unknown option '" + a + "'");
        }
    }

    // No COM2 interface: nothing could talk to the firmware. Only the truth file can be wanted.
    const bool noInterface = !o.pty && o.tcpPort == 0;
    if (noInterface && o.truthOut.empty())
        return fail("--tcp 0 with --no-pty leaves COM2 with no interface (no TCP, no pty)");

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);

    SitlBoard board(o.board);
    if (!board.error().empty()) return failRuntime(board.error());
    if (!o.truthOut.empty()) {
        std::ofstream out(o.truthOut);
        out << board.truthJson();
        if (!out) return failRuntime("cannot write " + o.truthOut);
        if (noInterface) {
            std::printf("no COM2 interface (--tcp 0 --no-pty): wrote the truth to %s, stopping\n",
                        o.truthOut.c_str());
            return 0;
        }
    }

    PtyEndpoint pty;
    TcpServerEndpoint tcp;
    std::string error;
    if (o.pty) {
        if (!pty.open(o.ptyLink, error)) return failRuntime(error);
        std::printf("COM2 pty %s\n", pty.path().c_str());
        if (!o.ptyLink.empty()) std::printf("COM2 pty-link %s\n", o.ptyLink.c_str());
    }
    if (o.tcpPort != 0) {
        if (!tcp.listen(o.tcpHost, o.tcpPort < 0 ? 0 : static_cast<std::uint16_t>(o.tcpPort),
                        error))
            return failRuntime(error);
        std::printf("COM2 tcp %s:%u\n", o.tcpHost.c_str(), tcp.port());
    }
    std::fflush(stdout);

    board.boot();
    using Clock = std::chrono::steady_clock;
    // With COM2 on TCP only, simulated time starts when the first client connects, at every
    // speed: what the firmware sends before reaches nobody (the first epochs of a --gps-nmea file
    // would be lost, more of them the higher the speed).
    std::optional<Clock::time_point> realStart;
    if (o.pty || o.tcpPort == 0) realStart = Clock::now();
    std::vector<std::uint8_t> input;
    constexpr std::uint64_t kChunkUs = 10000;
    while (!gStop && !board.finished()) {
        tcp.acceptPending();
        input.clear();
        tcp.receive(input);
        pty.receive(input);
        if (!input.empty()) board.com2Input(input.data(), input.size());

        if (!realStart && tcp.connected()) realStart = Clock::now();
        std::uint64_t target;
        if (o.speed > 0 && !realStart) {
            target = board.nowUs();
        } else if (o.speed > 0) {
            const double realUs =
                std::chrono::duration<double, std::micro>(Clock::now() - *realStart).count();
            target = static_cast<std::uint64_t>(realUs * o.speed);
            // Never more than 100 ms of simulated time per round, so input stays responsive.
            if (target > board.nowUs() + 100000) target = board.nowUs() + 100000;
        } else {
            // As fast as the consumer reads: wait while the consumer has not taken the last bytes,
            // and for a consumer at all when COM2 is TCP only (nothing would be read).
            const bool consumer = tcp.connected() || pty.fd() >= 0;
            const std::size_t backlog = tcp.connected() ? tcp.pending() : pty.pending();
            target = !consumer || backlog > 16384 ? board.nowUs() : board.nowUs() + kChunkUs;
        }
        const bool advance = target > board.nowUs();
        if (advance) {
            board.runUntil(target);
            const auto out = board.takeCom2Output();
            tcp.send(out);
            pty.send(out);
        } else {
            tcp.flush();
            pty.flush();
        }

        // Sleep until there is input, room to write, or the next millisecond of simulated time.
        pollfd fds[3];
        nfds_t n = 0;
        if (tcp.listenFd() >= 0) fds[n++] = {tcp.listenFd(), POLLIN, 0};
        if (tcp.clientFd() >= 0)
            fds[n++] = {tcp.clientFd(), static_cast<short>(POLLIN | (tcp.pending() ? POLLOUT : 0)),
                        0};
        if (pty.fd() >= 0)
            fds[n++] = {pty.fd(), static_cast<short>(POLLIN | (pty.pending() ? POLLOUT : 0)), 0};
        const bool busy = o.speed == 0 && advance;
        ::poll(fds, n, busy ? 0 : 1);
    }
    pty.close();
    tcp.close();
    return 0;
}
