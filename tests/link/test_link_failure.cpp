// Why a link cannot open, as the user reads it: the errno mapping, a refused TCP connect, a port
// that does not exist, a file that is not a serial port, and a serial port opened by a user who
// may not (permission denied: which group owns it, and the command that fixes it) or while
// another program holds it exclusively (busy: ModemManager). Root may open anything, so those two
// run in a child that dropped to the unprivileged user "nobody".
#include <grp.h>
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cerrno>

#include "link/link_runner.hpp"
#include "link/serial_access.hpp"
#include "link/serial_link.hpp"
#include "link/tcp_link.hpp"
#include "link_test_util.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

struct OpenResult {
    LinkFailure failure = LinkFailure::None;
    std::string error;
};

// SerialLink(path).open() as "nobody" when this test runs as root, else as ourselves.
OpenResult openAsUnprivileged(const std::string& path) {
    int out[2];
    if (::pipe(out) != 0) return {LinkFailure::Other, "pipe"};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(out[0]);
        if (::geteuid() == 0) {
            const passwd* nobody = ::getpwnam("nobody");
            const uid_t uid = nobody ? nobody->pw_uid : 65534;
            const gid_t gid = nobody ? nobody->pw_gid : 65534;
            if (::setgroups(0, nullptr) != 0 || ::setgid(gid) != 0 || ::setuid(uid) != 0)
                ::_exit(2);
        }
        SerialLink link(path, 115200);
        const bool opened = link.open();
        const std::string message = link.lastError();
        const int failure = opened ? 0 : static_cast<int>(link.failure());
        (void)!::write(out[1], &failure, sizeof failure);
        (void)!::write(out[1], message.data(), message.size());
        ::_exit(0);
    }
    ::close(out[1]);
    OpenResult r;
    int failure = 0;
    if (::read(out[0], &failure, sizeof failure) == sizeof failure)
        r.failure = static_cast<LinkFailure>(failure);
    char buffer[1024];
    for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) > 0;) r.error.append(buffer, n);
    ::close(out[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child could not drop to nobody";
    return r;
}

}  // namespace

TEST(LinkFailure, ErrnoNamesTheReasonAUserActsOn) {
    EXPECT_EQ(failureFromErrno(ECONNREFUSED), LinkFailure::Refused);
    EXPECT_EQ(failureFromErrno(ENOENT), LinkFailure::NoSuchPort);
    EXPECT_EQ(failureFromErrno(ENODEV), LinkFailure::NoSuchPort);
    EXPECT_EQ(failureFromErrno(EACCES), LinkFailure::PermissionDenied);
    EXPECT_EQ(failureFromErrno(EBUSY), LinkFailure::Busy);
    EXPECT_EQ(failureFromErrno(ENOTTY), LinkFailure::NotSerial);
    EXPECT_EQ(failureFromErrno(EADDRINUSE), LinkFailure::AddressInUse);
    EXPECT_EQ(failureFromErrno(EIO), LinkFailure::Other);
    EXPECT_STREQ(toString(LinkFailure::Refused), "connection refused");
    EXPECT_STREQ(toString(LinkFailure::NoSuchPort), "no such port");
    EXPECT_STREQ(toString(LinkFailure::PermissionDenied), "permission denied");
    EXPECT_STREQ(toString(LinkFailure::Busy), "device busy");
}

TEST(LinkFailure, RunnerSaysWhyWhileItKeepsRetrying) {
    // tcp:127.0.0.1:1, as the user tried: nothing listens on port 1.
    LinkRunnerOptions options;
    options.reconnectInterval = 50ms;
    LinkRunner runner(std::make_unique<TcpLink>("127.0.0.1", 1), options);
    runner.start();
    for (int i = 0; i < 200 && runner.lastFailure() == LinkFailure::None; ++i)
        std::this_thread::sleep_for(10ms);
    EXPECT_EQ(runner.state(), LinkState::Connecting);
    EXPECT_EQ(runner.lastFailure(), LinkFailure::Refused) << runner.lastError();
}

TEST(LinkFailure, MissingSerialPortIsNoSuchPort) {
    SerialLink link("/dev/imustation-no-such-port", 115200);
    EXPECT_FALSE(link.open());
    EXPECT_EQ(link.failure(), LinkFailure::NoSuchPort) << link.lastError();
}

TEST(LinkFailure, FileThatIsNoTerminalIsNotASerialPort) {
    SerialLink link("/dev/null", 115200);
    EXPECT_FALSE(link.open());
    EXPECT_EQ(link.failure(), LinkFailure::NotSerial) << link.lastError();
}

TEST(LinkFailure, PermissionDeniedNamesTheGroupAndTheFix) {
    imu::link::test::PtyPair pty;
    ASSERT_FALSE(pty.slavePath.empty());
    const group* dialout = ::getgrnam("dialout");
    if (::geteuid() != 0 || dialout == nullptr) {
        // Not root: our own port with no permission at all still says "permission denied".
        ASSERT_EQ(::chmod(pty.slavePath.c_str(), 0), 0);
        EXPECT_EQ(openAsUnprivileged(pty.slavePath).failure, LinkFailure::PermissionDenied);
        GTEST_SKIP() << "naming the dialout group needs root (to give the port to it)";
    }
    // As udev leaves a USB serial port: root:dialout, crw-rw----.
    ASSERT_EQ(::chown(pty.slavePath.c_str(), 0, dialout->gr_gid), 0);
    ASSERT_EQ(::chmod(pty.slavePath.c_str(), 0660), 0);
    const OpenResult r = openAsUnprivileged(pty.slavePath);
    std::printf("permission denied: %s\n", r.error.c_str());
    EXPECT_EQ(r.failure, LinkFailure::PermissionDenied) << r.error;
    EXPECT_NE(r.error.find("belongs to group 'dialout'"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("sudo usermod -aG dialout $USER"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("log out and in again"), std::string::npos) << r.error;
}

TEST(LinkFailure, PortHeldExclusivelyByAnotherProgramIsBusy) {
    imu::link::test::PtyPair pty;
    ASSERT_FALSE(pty.slavePath.empty());
    // The other program: holds the port open in exclusive mode, as ModemManager may.
    ASSERT_EQ(::ioctl(pty.slave, TIOCEXCL), 0);
    ASSERT_EQ(::chmod(pty.slavePath.c_str(), 0666), 0);
    const OpenResult r = openAsUnprivileged(pty.slavePath);
    std::printf("busy: %s\n", r.error.c_str());
    EXPECT_EQ(r.failure, LinkFailure::Busy) << r.error;
    EXPECT_NE(r.error.find("Another program holds " + pty.slavePath), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("ModemManager"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(kUdevRuleName), std::string::npos) << r.error;
}
