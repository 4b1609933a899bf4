#include <gtest/gtest.h>

#include <filesystem>
#include <mutex>
#include <thread>

#include "link/port_watcher.hpp"
#include "link_test_util.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

struct Recorder {
    std::mutex mutex;
    std::vector<std::string> added, removed;
    void operator()(const std::vector<PortInfo>& a, const std::vector<PortInfo>& r) {
        std::lock_guard lock(mutex);
        for (const auto& p : a) added.push_back(p.name);
        for (const auto& p : r) removed.push_back(p.name);
    }
    bool waitFor(std::vector<std::string>& list, const std::string& name,
                 std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            {
                std::lock_guard lock(mutex);
                if (std::find(list.begin(), list.end(), name) != list.end()) return true;
            }
            std::this_thread::sleep_for(10ms);
        }
        return false;
    }
};

}  // namespace

TEST(PortWatcher, SeesPtySymlinkAppearAndVanish) {
    test::PtyPair pty;
    const std::string path =
        (std::filesystem::temp_directory_path() / ("imu-watch-" + std::to_string(::getpid())))
            .string();
    std::filesystem::remove(path);
    Recorder recorder;
    PortWatcher watcher([&](const auto& a, const auto& r) { recorder(a, r); }, 250ms);
    watcher.watchPath(path);
    watcher.start();
    std::this_thread::sleep_for(300ms);

    std::filesystem::create_symlink(pty.slavePath, path);
    auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(recorder.waitFor(recorder.added, path, 2s));
    const double appeared =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto ports = watcher.ports();
    const auto it =
        std::find_if(ports.begin(), ports.end(), [&](const PortInfo& p) { return p.name == path; });
    ASSERT_NE(it, ports.end());
    EXPECT_EQ(it->transport, "pty");
    EXPECT_NE(it->description.find(pty.slavePath), std::string::npos) << it->description;

    std::filesystem::remove(path);
    t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(recorder.waitFor(recorder.removed, path, 2s));
    const double vanished =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("hotplug: appeared after %.3f s, vanished after %.3f s (poll 250 ms)\n", appeared,
                vanished);
    watcher.stop();
}

TEST(PortWatcher, ReportsListedPortChanges) {
    std::vector<PortInfo> fake;
    std::mutex fakeMutex;
    Recorder recorder;
    PortWatcher watcher([&](const auto& a, const auto& r) { recorder(a, r); }, 250ms,
                        [&] {
                            std::lock_guard lock(fakeMutex);
                            return fake;
                        });
    PortInfo usb;
    usb.name = "/dev/ttyUSB0";
    usb.transport = "usb";
    usb.usbVid = 0x10c4;
    usb.usbPid = 0xea60;
    usb.serialNumber = "0001";
    EXPECT_FALSE(watcher.pollOnce());
    {
        std::lock_guard lock(fakeMutex);
        fake = {usb};
    }
    EXPECT_TRUE(watcher.pollOnce());
    EXPECT_FALSE(watcher.pollOnce());
    {
        std::lock_guard lock(fakeMutex);
        fake.clear();
    }
    EXPECT_TRUE(watcher.pollOnce());
    EXPECT_EQ(recorder.added, std::vector<std::string>{"/dev/ttyUSB0"});
    EXPECT_EQ(recorder.removed, std::vector<std::string>{"/dev/ttyUSB0"});
    EXPECT_EQ(usb.usbId(), "10c4:ea60");
}

TEST(SerialPorts, FindsTheSameDeviceUnderANewName) {
    PortInfo wanted;
    wanted.name = "/dev/ttyUSB0";
    wanted.usbVid = 0x0483;
    wanted.usbPid = 0x5740;
    wanted.serialNumber = "IMU-42";
    PortInfo other = wanted;
    other.name = "/dev/ttyUSB1";
    other.serialNumber = "IMU-7";
    PortInfo moved = wanted;
    moved.name = "/dev/ttyUSB2";
    auto found = findSameDevice(wanted, {other, moved});
    ASSERT_TRUE(found);
    EXPECT_EQ(found->name, "/dev/ttyUSB2");
    EXPECT_FALSE(findSameDevice(wanted, {other}));

    // Without a serial number only an unambiguous VID:PID match counts.
    wanted.serialNumber.clear();
    other.serialNumber.clear();
    moved.serialNumber.clear();
    EXPECT_EQ(findSameDevice(wanted, {moved})->name, "/dev/ttyUSB2");
    EXPECT_FALSE(findSameDevice(wanted, {other, moved}));
}

TEST(SerialPorts, ListingDoesNotCrash) {
    const auto ports = listSerialPorts();  // whatever this machine has, possibly nothing
    for (const auto& p : ports) EXPECT_FALSE(p.name.empty());
    std::printf("%zu serial ports listed\n", ports.size());
    EXPECT_FALSE(describePort("/nonexistent/tty"));
    EXPECT_FALSE(describePort("/etc/hostname"));  // a file, not a tty
}
