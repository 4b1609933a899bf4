#pragma once
// imu-sitl (or the QEMU launcher, which prints the same lines) as a child process of a test:
// started with the given arguments, ready once it printed where COM2 listens
// ("COM2 tcp HOST:PORT", "COM2 pty PATH"); SIGTERM to end it, SIGKILL if it does not.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "loopback_socket.hpp"

namespace imu::test {

// A TCP port that was free a moment ago (for a restart on the same port).
inline int freeTcpPort() {
    int port = 0;
    const int fd = bindLoopback(SOCK_STREAM, port);
    if (fd >= 0) ::close(fd);
    return port;
}

class SitlChild {
  public:
    SitlChild(const std::string& program, const std::vector<std::string>& args,
              std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
        if (!child_.start(program, args)) return;
        const auto flag = std::find(args.begin(), args.end(), "--tcp");
        const bool wantTcp = flag == args.end() || flag + 1 == args.end() || *(flag + 1) != "0";
        const bool wantPty = std::find(args.begin(), args.end(), "--no-pty") == args.end();
        if (wantTcp) {
            const std::string where = lineAfterWhenComplete("COM2 tcp ", timeout);
            if (const auto colon = where.rfind(':'); colon != std::string::npos)
                tcpPort_ = std::atoi(where.c_str() + colon + 1);
        }
        if (wantPty) ptyPath_ = lineAfterWhenComplete("COM2 pty ", timeout);
    }
    ~SitlChild() { stop(); }
    SitlChild(const SitlChild&) = delete;
    SitlChild& operator=(const SitlChild&) = delete;

    bool ready() const { return tcpPort_ != 0 || !ptyPath_.empty(); }
    bool started() const { return ready(); }
    int tcpPort() const { return tcpPort_; }
    const std::string& ptyPath() const { return ptyPath_; }
    const std::string& output() {
        child_.drainOutput();
        return child_.output();
    }
    pid_t pid() const { return child_.pid(); }

    // Sends `signal` and waits (1 s, then SIGKILL); the exit code, -1 when killed or not running.
    int stop(int signal = SIGTERM) {
        if (child_.pid() <= 0 || stopped_) return -1;
        stopped_ = true;
        child_.signal(signal);
        if (!child_.waitFor(std::chrono::seconds(1))) {
            child_.signal(SIGKILL);
            child_.wait();
            return -1;
        }
        const int status = child_.wait();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

  private:
    // The rest of the line after `prefix`, once the whole line has arrived ("" at the timeout).
    std::string lineAfterWhenComplete(const std::string& prefix,
                                      std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            if (std::string line = child_.lineAfter(prefix); !line.empty()) return line;
            if (!child_.waitForOutput(prefix, std::chrono::milliseconds(50)))
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            child_.drainOutput();
        }
        return {};
    }

    testing_support::ChildProcess child_;
    int tcpPort_ = 0;
    std::string ptyPath_;
    bool stopped_ = false;
};

}  // namespace imu::test
