// `imustation --demo` ended every way a window can end: SIGTERM, SIGINT and SIGHUP close it as
// the close button does (exit status 128 + signal, the recording complete), and after those,
// SIGKILL or a crash (SIGSEGV) the demo's imu-sitl child is gone within 2 s, not left streaming.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "../support/child_process.hpp"
#include "log/tlog_reader.hpp"
#include "log/tlog_writer.hpp"

namespace {

using namespace std::chrono;
using imu::testing_support::ChildProcess;
using imu::testing_support::processAlive;

struct Case {
    int signal;
    const char* name;
    bool handled;  // the window closes cleanly (else the process dies at once)
};

class TempHome {
  public:
    TempHome() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "imu_demo_home_XXXXXX").string();
        path_ = ::mkdtemp(pattern.data()) ? pattern : std::string();
    }
    ~TempHome() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

std::vector<std::string> logsIn(const std::string& home) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::recursive_directory_iterator(home, ec))
        if (e.path().extension() == ".tlog") out.push_back(e.path().string());
    return out;
}

pid_t parentOf(pid_t pid) {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/stat", static_cast<int>(pid));
    FILE* f = std::fopen(path, "r");
    if (!f) return 0;
    int ppid = 0;
    const int n = std::fscanf(f, "%*d %*s %*c %d", &ppid);
    std::fclose(f);
    return n == 1 ? ppid : 0;
}

// `root` and every process below it (the QEMU demo's script starts qemu-system-arm).
std::vector<pid_t> processTree(pid_t root) {
    std::vector<pid_t> tree{root};
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const pid_t pid = std::atoi(name.c_str());
        for (pid_t p = parentOf(pid); p > 1; p = parentOf(p))
            if (p == root) {
                tree.push_back(pid);
                break;
            }
    }
    return tree;
}

bool goneWithin(const std::vector<pid_t>& pids, milliseconds timeout) {
    const auto deadline = steady_clock::now() + timeout;
    for (const pid_t pid : pids)
        while (processAlive(pid)) {
            if (steady_clock::now() > deadline) return false;
            std::this_thread::sleep_for(milliseconds(10));
        }
    return true;
}

void endDemoWith(const Case& c, const std::vector<std::string>& demoArgs = {}) {
    SCOPED_TRACE(c.name);
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);  // the SIGSEGV case leaves no core file
    TempHome home;
    ChildProcess gui;
    std::vector<std::string> args{"--demo", "--demo-motion", "static"};
    args.insert(args.end(), demoArgs.begin(), demoArgs.end());
    ASSERT_TRUE(gui.start(
        IMU_GUI_PATH, args,
        {"QT_QPA_PLATFORM=offscreen", "HOME=" + home.path(),
         "XDG_CONFIG_HOME=" + home.path() + "/config", "XDG_DATA_HOME=" + home.path() + "/data"},
        true));
    ASSERT_TRUE(gui.waitForOutput(" on tcp:", seconds(30))) << gui.output();
    const pid_t sitl = std::atoi(gui.lineAfter("(pid ").c_str());
    ASSERT_GT(sitl, 0) << gui.output();
    ASSERT_TRUE(processAlive(sitl));
    // Long enough for the window to connect and the recording to hold data.
    std::this_thread::sleep_for(milliseconds(2000));
    const std::vector<pid_t> children = processTree(sitl);
    const std::uint64_t signalledUs = imu::log::unixMicros();
    ASSERT_TRUE(gui.signal(c.signal));
    EXPECT_TRUE(goneWithin(children, seconds(2)))
        << "the demo's child (pid " << sitl << ", " << children.size() << " processes) still runs";
    ASSERT_TRUE(gui.waitFor(seconds(10))) << "imustation did not end";
    const int status = gui.wait();
    if (c.handled) {
        ASSERT_TRUE(WIFEXITED(status)) << gui.output();
        EXPECT_EQ(WEXITSTATUS(status), 128 + c.signal) << gui.output();
    } else {
        ASSERT_TRUE(WIFSIGNALED(status));
        EXPECT_EQ(WTERMSIG(status), c.signal);
    }
    for (const pid_t pid : children)  // never leave one behind, even when the test fails
        if (processAlive(pid)) ::kill(pid, SIGKILL);

    const auto logs = logsIn(home.path());
    ASSERT_EQ(logs.size(), 1u) << gui.output();
    std::string error;
    const auto file = imu::log::TlogFile::open(logs[0], error);
    ASSERT_TRUE(file) << error;
    std::printf(
        "%s: child gone (%zu processes), log %zu records, %.2f s, last record %+.3f s from the "
        "signal, %s\n",
        c.name, children.size(), file->size(), file->durationS(),
        (double(file->endUs()) - double(signalledUs)) * 1e-6, file->report().summary().c_str());
    EXPECT_GT(file->size(), 50u);
    if (c.handled) {
        // Closed, not cut: every byte is a whole record, up to the signal.
        EXPECT_TRUE(file->report().clean()) << file->report().summary();
        EXPECT_LT(double(signalledUs) - double(file->endUs()), 0.5e6);
    }
}

TEST(DemoLifetime, SigtermClosesTheWindowAndEndsImuSitl) {
    endDemoWith({SIGTERM, "SIGTERM", true});
}
TEST(DemoLifetime, SigintClosesTheWindowAndEndsImuSitl) {
    endDemoWith({SIGINT, "SIGINT", true});
}
TEST(DemoLifetime, SighupClosesTheWindowAndEndsImuSitl) {
    endDemoWith({SIGHUP, "SIGHUP", true});
}
TEST(DemoLifetime, SigkillLeavesNoImuSitl) {
    endDemoWith({SIGKILL, "SIGKILL", false});
}
TEST(DemoLifetime, CrashLeavesNoImuSitl) {
    endDemoWith({SIGSEGV, "SIGSEGV", false});
}

}  // namespace

// The QEMU target's script runs qemu-system-arm below it: both go.
TEST(DemoLifetime, QemuTargetEndsWithTheWindow) {
#ifndef IMU_FIRMWARE_QEMU_ELF
    GTEST_SKIP() << "built without the MCU images";
#else
    if (!std::filesystem::exists(IMU_FIRMWARE_QEMU_ELF) ||
        std::system("command -v qemu-system-arm >/dev/null") != 0)
        GTEST_SKIP() << "no QEMU image or qemu-system-arm";
    endDemoWith({SIGTERM, "qemu SIGTERM", true}, {"--demo-target", "qemu"});
    endDemoWith({SIGKILL, "qemu SIGKILL", false}, {"--demo-target", "qemu"});
#endif
}
