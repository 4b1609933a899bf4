// imustation-cli param against the firmware (imu-sitl over TCP): list, get, set verified by the
// echo, save / diff / load in the GUI editor's file layout, --store surviving a restart, and the
// exit codes of an unknown parameter, a value out of range, no link and a silent link.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "sitl/sitl_client.hpp"
#include "support/run_cli.hpp"
#include "vehicle/param_file.hpp"

namespace {

namespace fs = std::filesystem;
using imu::testing_support::runCli;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string specOf(const imu::test::SitlProcess& sitl) {
    return "tcp:127.0.0.1:" + std::to_string(sitl.tcpPort());
}

fs::path tempPath(const std::string& name) {
    const auto dir =
        fs::temp_directory_path() / ("imu_test_cli_param_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

TEST(CliParamSitl, ListGetAndSetVerifiedByTheEcho) {
    imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty"});
    ASSERT_GT(sitl.tcpPort(), 0);
    const std::string spec = specOf(sitl);

    auto r = runCli("param", "list " + spec);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 21) << r.out;  // the firmware's table
    EXPECT_TRUE(contains(r.out, "MAG_SX           1\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "EKF_GYR_NSE      0.0035\n")) << r.out;

    r = runCli("param", "get " + spec + " 'MAG_B*' SR_GPS");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out,
              "MAG_BX           0\nMAG_BY           0\nMAG_BZ           0\n"
              "SR_GPS           1\n");

    r = runCli("param", "set " + spec + " MAG_SX 1.25 MAG_BZ -12.5");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "MAG_SX           1 -> 1.25 (verified by echo)")) << r.out;
    EXPECT_TRUE(contains(r.out, "MAG_BZ           0 -> -12.5 (verified by echo)")) << r.out;
    r = runCli("param", "get " + spec + " MAG_SX MAG_BZ");
    EXPECT_EQ(r.out, "MAG_SX           1.25\nMAG_BZ           -12.5\n");
}

TEST(CliParamSitl, UnknownOutOfRangeAndBadValues) {
    imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty"});
    ASSERT_GT(sitl.tcpPort(), 0);
    const std::string spec = specOf(sitl);

    auto r = runCli("param", "set " + spec + " MAG_SX 1.5 NO_SUCH 1");
    EXPECT_EQ(r.exitCode, 5) << r.out;
    EXPECT_TRUE(contains(r.out, "unknown parameter 'NO_SUCH'")) << r.out;
    EXPECT_TRUE(contains(r.out, "nothing written")) << r.out;
    EXPECT_EQ(runCli("param", "get " + spec + " MAG_SX").out, "MAG_SX           1\n");
    EXPECT_EQ(runCli("param", "get " + spec + " NO_SUCH").exitCode, 5);

    // The firmware keeps MAG_SX within 0.5..2 and says so in a STATUSTEXT.
    r = runCli("param", "set " + spec + " MAG_SX 5");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out,
                         "MAG_SX 5 refused: the device keeps 1 (out of range or "
                         "read-only); device: MAG_SX 5"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "device: MAG_SX 5.000 rejected: 0.5000..2.0000\n")) << r.out;

    EXPECT_EQ(runCli("param", "set " + spec + " MAG_SX abc").exitCode, 2);
    EXPECT_EQ(runCli("param", "set " + spec + " MAG_SX").exitCode, 2);
    EXPECT_EQ(runCli("param", "frob " + spec).exitCode, 2);
    EXPECT_EQ(runCli("param", "list " + spec + " --store").exitCode, 2);
    EXPECT_EQ(runCli("param", "load " + spec + " /nonexistent/x.params").exitCode, 3);
}

TEST(CliParamSitl, SaveDiffLoadRoundTrip) {
    imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty"});
    ASSERT_GT(sitl.tcpPort(), 0);
    const std::string spec = specOf(sitl);
    const auto file = tempPath("saved.params");

    auto r = runCli("param", "save " + spec + " " + file.string());
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // The GUI editor's layout, read back by its reader.
    const auto loaded = imu::vehicle::loadParameterFile(file.string());
    ASSERT_TRUE(loaded.opened);
    EXPECT_TRUE(loaded.errors.empty());
    EXPECT_EQ(loaded.entries.size(), 21u);

    r = runCli("param", "diff " + spec + " " + file.string());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "0 differ, 21 same")) << r.out;
    // '-' writes the same layout to stdout.
    r = runCli("param", "save " + spec + " -");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(imu::vehicle::parseParameterText(r.out, "stdout").entries.size(), 21u) << r.out;
    EXPECT_TRUE(contains(r.out, "1\t1\tMAG_SX\t1\t9\n")) << r.out;

    ASSERT_EQ(runCli("param", "set " + spec + " MAG_BX 12.5 SR_SYS_STATUS 2").exitCode, 0);
    r = runCli("param", "diff " + spec + " " + file.string());
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "MAG_BX           device 12.5  file 0\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "SR_SYS_STATUS    device 2  file 1\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "2 differ, 19 same")) << r.out;

    r = runCli("param", "load " + spec + " " + file.string());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "2 to write, 19 already equal")) << r.out;
    EXPECT_TRUE(contains(r.out, "MAG_BX           12.5 -> 0 (verified by echo)")) << r.out;
    EXPECT_EQ(runCli("param", "diff " + spec + " " + file.string()).exitCode, 0);

    // A partial file in the short form; a bad line or an unknown name writes nothing.
    const auto partial = tempPath("partial.params");
    std::ofstream(partial) << "# bench\nMAG_SY 1.125\n";
    r = runCli("param", "diff " + spec + " " + partial.string());
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "1 differ, 0 same, 20 on the device not in")) << r.out;
    const auto bad = tempPath("bad.params");
    std::ofstream(bad) << "MAG_SY 1.125\nMAG_SZ\n";
    r = runCli("param", "load " + spec + " " + bad.string());
    EXPECT_EQ(r.exitCode, 3) << r.out;
    EXPECT_TRUE(contains(r.out, ":2: ")) << r.out;
    const auto unknown = tempPath("unknown.params");
    std::ofstream(unknown) << "MAG_SY 1.125\nMAG_QQ 1\n";
    r = runCli("param", "load " + spec + " " + unknown.string());
    EXPECT_EQ(r.exitCode, 5) << r.out;
    EXPECT_EQ(runCli("param", "get " + spec + " MAG_SY").out, "MAG_SY           1\n");
}

// The firmware's table without a link: every row the device lists, with unit, range, default.
TEST(CliParamSitl, InfoPrintsTheFirmwaresTable) {
    auto r = runCli("param", "info");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 21) << r.out;
    r = runCli("param", "info 'MAG_B?' SR_GPS");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "MAG_BX           REAL32 uT             -200..200 default 0: "))
        << r.out;
    EXPECT_TRUE(contains(r.out, "SR_GPS           REAL32 -              0..1 default 1: "))
        << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4) << r.out;
    r = runCli("param", "info NO_SUCH");
    EXPECT_EQ(r.exitCode, 5) << r.out;
    EXPECT_TRUE(contains(r.out, "no parameter 'NO_SUCH'")) << r.out;
}

TEST(CliParamSitl, StoreSurvivesARestart) {
    const auto storage = tempPath("storage.bin");
    fs::remove(storage);
    {
        imu::test::SitlProcess sitl({"--tcp", "auto", "--no-pty", "--storage", storage.string()});
        ASSERT_GT(sitl.tcpPort(), 0);
        const auto r = runCli("param", "set " + specOf(sitl) + " MAG_SY 1.1 --store");
        ASSERT_EQ(r.exitCode, 0) << r.out;
        EXPECT_TRUE(contains(r.out, "stored (MAV_CMD_PREFLIGHT_STORAGE accepted)")) << r.out;
    }
    imu::test::SitlProcess again({"--tcp", "auto", "--no-pty", "--storage", storage.string()});
    ASSERT_GT(again.tcpPort(), 0);
    EXPECT_EQ(runCli("param", "get " + specOf(again) + " MAG_SY").out, "MAG_SY           1.1\n");
}

TEST(CliParamSitl, NoLinkAndASilentLink) {
    auto r = runCli("param", "list tcp:127.0.0.1:1");
    EXPECT_EQ(r.exitCode, 4) << r.out;
    EXPECT_TRUE(contains(r.out,
                         "no link to tcp:127.0.0.1:1: connect tcp 127.0.0.1:1: Connection "
                         "refused"))
        << r.out;

    // A server that accepts (the kernel's backlog) and never speaks.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(::listen(fd, 4), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    r = runCli("param", "list tcp:127.0.0.1:" + std::to_string(ntohs(a.sin_port)) + " --timeout 1");
    ::close(fd);
    EXPECT_EQ(r.exitCode, 4) << r.out;
    EXPECT_TRUE(contains(r.out, "no MAVLink frame from")) << r.out;
    EXPECT_TRUE(contains(r.out, "within 1 s (the link is open but silent)")) << r.out;
}

}  // namespace
