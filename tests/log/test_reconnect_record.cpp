// `imustation-cli record` against an imu-sitl that is killed (SIGKILL, mid-frame) and started
// again on the same port, many times: every record of the log decodes, every frame is one that
// imu-sitl (or the recorder, as the ground station) sent, and the recorder connects to each new
// imu-sitl, within 1 s of it listening. Once over TCP, once through a pseudo-terminal.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/sitl_child.hpp"
#include "log/tlog_reader.hpp"
#include "log/tlog_writer.hpp"
#include "log_test_util.hpp"
#include "protocol/frame.hpp"
#include "protocol/registry.hpp"

namespace {

using namespace std::chrono;
using imu::testing_support::ChildProcess;

using imu::test::freeTcpPort;

// An established TCP connection to 127.0.0.1:port (the server's end) in /proc/net/tcp.
bool tcpEstablished(int port) {
    std::ifstream in("/proc/net/tcp");
    char local[32];
    std::snprintf(local, sizeof local, "0100007F:%04X", port);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        std::string slot, loc, rem, state;
        f >> slot >> loc >> rem >> state;
        if (loc == local && state == "01") return true;
    }
    return false;
}

// `pid` has `path` open (e.g. the recorder has the new pseudo-terminal open).
bool hasOpen(pid_t pid, const std::string& path) {
    std::error_code ec;
    const std::string dir = "/proc/" + std::to_string(pid) + "/fd";
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        std::error_code lec;
        if (std::filesystem::read_symlink(e.path(), lec).string() == path) return true;
    }
    return false;
}

struct Instance {
    double connectS = -1;  // from imu-sitl listening to the recorder connected
};

bool waitUntil(const std::function<bool()>& done, milliseconds timeout) {
    const auto deadline = steady_clock::now() + timeout;
    while (!done()) {
        if (steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(milliseconds(2));
    }
    return true;
}

struct Transport {
    bool pty = false;
    int port = 0;
    std::string ptyLink;
};

// Runs `restarts` imu-sitl instances one after the other, each killed 20..80 ms after the
// recorder connected; the recorder runs throughout. Returns what happened to each.
std::vector<Instance> recordAcrossRestarts(const Transport& t, int restarts,
                                           const std::string& tlog, ChildProcess& recorder) {
    std::vector<Instance> runs;
    std::mt19937 rng(15);
    std::uniform_int_distribution<int> lifeMs(20, 80);
    const std::string spec =
        t.pty ? "serial:" + t.ptyLink + ":921600" : "tcp:127.0.0.1:" + std::to_string(t.port);
    for (int i = 0; i < restarts; ++i) {
        ChildProcess sitl;
        std::vector<std::string> args{"--seed", std::to_string(i + 1)};
        if (t.pty)
            args.insert(args.end(), {"--tcp", "0", "--pty-link", t.ptyLink});
        else
            args.insert(args.end(), {"--tcp", std::to_string(t.port), "--no-pty"});
        EXPECT_TRUE(sitl.start(IMU_SITL_PATH, args));
        const std::string ready = t.pty ? "COM2 pty-link" : "COM2 tcp";
        if (!sitl.waitForOutput(ready, seconds(10))) {
            ADD_FAILURE() << "imu-sitl " << i << " did not start: " << sitl.output();
            break;
        }
        Instance run;
        const auto listening = steady_clock::now();
        if (i == 0) {
            EXPECT_TRUE(recorder.start(
                IMU_CLI_PATH, {"record", spec, "--out", tlog, "--duration", "0", "--no-params"}));
        }
        const std::string ptyPath = t.pty ? sitl.lineAfter("COM2 pty ") : std::string();
        const bool connected = waitUntil(
            [&] { return t.pty ? hasOpen(recorder.pid(), ptyPath) : tcpEstablished(t.port); },
            seconds(5));
        if (connected) run.connectS = duration<double>(steady_clock::now() - listening).count();
        std::this_thread::sleep_for(milliseconds(lifeMs(rng)));
        sitl.signal(SIGKILL);
        sitl.wait();
        runs.push_back(run);
        // The recorder has let go of the old line before the next one exists (a new pty may
        // get the same number).
        if (t.pty) waitUntil([&] { return !hasOpen(recorder.pid(), ptyPath); }, seconds(5));
    }
    return runs;
}

void checkLog(const std::string& tlog, const std::vector<Instance>& runs,
              const std::string& recorderOutput, const char* what) {
    std::string error;
    const auto file = imu::log::TlogFile::open(tlog, error);
    ASSERT_TRUE(file) << error;
    const auto& report = file->report();
    std::size_t foreign = 0, undecodable = 0;
    for (std::size_t i = 0; i < file->size(); ++i) {
        imu::mavlink::Frame f;
        if (!file->frame(i, f)) {
            ++undecodable;
            continue;
        }
        const bool fromSitl = f.sysid == 1 && f.compid == 1;
        const bool fromRecorder = f.sysid == 255 && f.compid == 190;
        if (!fromSitl && !fromRecorder) ++foreign;
    }
    double worstConnectS = 0;
    for (const Instance& run : runs)
        worstConnectS = std::max(worstConnectS, run.connectS < 0 ? 1e9 : run.connectS);
    const auto at = recorderOutput.find("connections: ");
    const long connections = at == std::string::npos ? -1 : std::atol(&recorderOutput[at + 13]);
    std::printf(
        "%s: %zu restarts, %ld connections, %zu records, %zu undecodable, %zu from unknown ids, "
        "reconnect worst %.3f s after imu-sitl listened; log %s\n",
        what, runs.size(), connections, file->size(), undecodable, foreign, worstConnectS,
        report.summary().c_str());
    EXPECT_TRUE(report.clean()) << report.summary();
    EXPECT_EQ(undecodable, 0u);
    EXPECT_EQ(foreign, 0u);
    EXPECT_EQ(connections, static_cast<long>(runs.size()));
    EXPECT_LT(worstConnectS, 1.0);
    EXPECT_GT(file->size(), runs.size());
}

void recordRestarts(bool pty, int restarts) {
    imu::test::TempDir dir;
    Transport t;
    t.pty = pty;
    t.port = pty ? 0 : freeTcpPort();
    t.ptyLink = dir.file("com2");
    ASSERT_TRUE(pty || t.port > 0);
    const std::string tlog = dir.file("restarts.tlog");
    ChildProcess recorder;
    const auto runs = recordAcrossRestarts(t, restarts, tlog, recorder);
    ASSERT_TRUE(recorder.signal(SIGINT));
    ASSERT_TRUE(recorder.waitFor(seconds(10)));
    recorder.drainOutput();
    std::printf("%s", recorder.output().c_str());
    ASSERT_EQ(static_cast<int>(runs.size()), restarts);
    checkLog(tlog, runs, recorder.output(), pty ? "pty" : "tcp");
}

TEST(RecordReconnect, HundredRestartsOverTcpRecordOnlyFramesSent) {
    recordRestarts(false, 100);
}

TEST(RecordReconnect, HundredRestartsThroughAPtyRecordOnlyFramesSent) {
    recordRestarts(true, 100);
}

}  // namespace
