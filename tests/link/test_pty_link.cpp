// The serial link on pseudo-terminals: libserialport refuses /dev/pts, so these go through the
// termios backend, chosen by what the path resolves to (also through a symlink, as imu-sitl's
// --pty-link makes).
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "link/link_runner.hpp"
#include "link/serial_link.hpp"
#include "link/termios_port.hpp"
#include "link_test_util.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

std::vector<std::uint8_t> readAll(Link& link, std::size_t want) {
    std::vector<std::uint8_t> got;
    std::array<std::uint8_t, 256> buffer{};
    for (int i = 0; i < 100 && got.size() < want; ++i) {
        const auto n = link.read(buffer, 20ms);
        if (n < 0) break;
        got.insert(got.end(), buffer.begin(), buffer.begin() + n);
    }
    return got;
}

std::vector<std::uint8_t> readFdAll(int fd, std::size_t want) {
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 100 && got.size() < want; ++i) {
        std::uint8_t buffer[256];
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0)
            got.insert(got.end(), buffer, buffer + n);
        else
            std::this_thread::sleep_for(10ms);
    }
    return got;
}

std::string tempLinkPath(const char* name) {
    return (std::filesystem::temp_directory_path() /
            (std::string(name) + "-" + std::to_string(::getpid())))
        .string();
}

}  // namespace

TEST(PtyLink, DetectsPseudoTerminals) {
    test::PtyPair pty;
    ASSERT_FALSE(pty.slavePath.empty());
    EXPECT_TRUE(isPseudoTerminal(pty.slavePath));
    const std::string link = tempLinkPath("imu-pty-detect");
    std::filesystem::remove(link);
    std::filesystem::create_symlink(pty.slavePath, link);
    EXPECT_TRUE(isPseudoTerminal(link));
    std::filesystem::remove(link);
    EXPECT_FALSE(isPseudoTerminal(link));
    EXPECT_FALSE(isPseudoTerminal("/dev/null"));
}

TEST(PtyLink, BytesBothWaysThroughTermios) {
    test::PtyPair pty;
    ::fcntl(pty.master, F_SETFL, O_NONBLOCK);
    SerialLink link(pty.slavePath, 115200);
    ASSERT_TRUE(link.open()) << link.lastError();
    EXPECT_TRUE(link.usesTermios());
    EXPECT_EQ(link.state(), LinkState::Open);
    EXPECT_EQ(pty.slaveSpeed(), B115200);

    const std::vector<std::uint8_t> down = test::goodStream(3);  // binary, includes 0x00 and 0xFD
    ASSERT_EQ(::write(pty.master, down.data(), down.size()), ssize_t(down.size()));
    EXPECT_EQ(readAll(link, down.size()), down);

    std::vector<std::uint8_t> up(300);
    for (std::size_t i = 0; i < up.size(); ++i) up[i] = static_cast<std::uint8_t>(i * 7);
    ASSERT_EQ(link.write(up, 100ms), std::ptrdiff_t(up.size()));
    EXPECT_EQ(readFdAll(pty.master, up.size()), up);

    const auto counters = link.counters();
    EXPECT_EQ(counters.bytesIn, down.size());
    EXPECT_EQ(counters.bytesOut, up.size());
}

TEST(PtyLink, BaudSettingAccepted) {
    test::PtyPair pty;
    SerialLink link(pty.slavePath, 57600);
    ASSERT_TRUE(link.open()) << link.lastError();
    EXPECT_EQ(pty.slaveSpeed(), B57600);
    for (const int rate : {921600, 460800, 230400, 115200, 57600}) {
        EXPECT_TRUE(link.setBaud(rate)) << rate << ": " << link.lastError();
        EXPECT_EQ(link.baud(), rate);
        EXPECT_EQ(termiosBaud(pty.slave), rate);
    }
    EXPECT_FALSE(link.setBaud(123457));
    EXPECT_NE(link.lastError().find("123457"), std::string::npos) << link.lastError();
    EXPECT_EQ(link.baud(), 57600);
}

TEST(PtyLink, OpensThroughSymlink) {
    test::PtyPair pty;
    const std::string path = tempLinkPath("imu-pty-link");
    std::filesystem::remove(path);
    std::filesystem::create_symlink(pty.slavePath, path);
    SerialLink link(path, 921600);
    ASSERT_TRUE(link.open()) << link.lastError();
    EXPECT_TRUE(link.usesTermios());
    const std::vector<std::uint8_t> hello{'h', 'i'};
    ::write(pty.master, hello.data(), hello.size());
    EXPECT_EQ(readAll(link, 2), hello);
    std::filesystem::remove(path);
}

TEST(PtyLink, MissingPathFailsWithClearError) {
    SerialLink link("/dev/does-not-exist-imu", 115200);
    EXPECT_FALSE(link.open());
    EXPECT_EQ(link.state(), LinkState::Closed);
    EXPECT_NE(link.lastError().find("/dev/does-not-exist-imu"), std::string::npos)
        << link.lastError();
}

TEST(PtyLink, PeerCloseMakesTheLinkLostAndReleasesThePort) {
    test::PtyPair pty;
    SerialLink link(pty.slavePath, 115200);
    ASSERT_TRUE(link.open()) << link.lastError();
    pty.closeSlave();   // the link's descriptor is now the only slave reference
    pty.closeMaster();  // the "device" goes away
    std::array<std::uint8_t, 64> buffer{};
    std::ptrdiff_t n = 0;
    for (int i = 0; i < 50 && n >= 0; ++i) n = link.read(buffer, 20ms);
    EXPECT_LT(n, 0);
    EXPECT_EQ(link.state(), LinkState::Lost);
    EXPECT_FALSE(link.lastError().empty());
    EXPECT_FALSE(link.usesTermios());  // descriptor closed
}

// imu-sitl restarting: its pty symlink vanishes, then reappears pointing at a new pty.
TEST(PtyLink, RunnerReconnectsWhenThePtyComesBack) {
    const std::string path = tempLinkPath("imu-pty-restart");
    std::filesystem::remove(path);
    auto first = std::make_unique<test::PtyPair>();
    std::filesystem::create_symlink(first->slavePath, path);
    first->closeSlave();

    LinkRunner runner(std::make_unique<SerialLink>(path, 115200));
    runner.start();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 2s)) << runner.lastError();

    std::filesystem::remove(path);
    first.reset();  // master closed: hang-up on the slave
    ASSERT_TRUE(runner.waitForState(LinkState::Lost, 2s));

    test::PtyPair second;
    second.closeSlave();
    std::filesystem::create_symlink(second.slavePath, path);
    const auto back = std::chrono::steady_clock::now();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 3s)) << runner.lastError();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - back).count();
    std::printf("pty reconnect after the device came back: %.3f s\n", seconds);

    const std::vector<std::uint8_t> data{1, 2, 3};
    ::write(second.master, data.data(), data.size());
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 100 && got.size() < 3; ++i) {
        runner.receive(got);
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_EQ(got, data);
    EXPECT_EQ(runner.counters().connects, 2u);
    runner.stop();
    std::filesystem::remove(path);
}
