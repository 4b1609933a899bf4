#pragma once
// imu-sitl as a child process of a test: started with the given arguments, ready once it printed
// where COM2 listens ("COM2 tcp HOST:PORT", "COM2 pty PATH"); SIGTERM (or SIGKILL) to end it.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

namespace imu::test {

// A TCP port that was free a moment ago (for a restart on the same port).
inline int freeTcpPort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

class SitlChild {
  public:
    SitlChild(const std::string& program, const std::vector<std::string>& args,
              std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
        int out[2];
        if (::pipe(out) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(out[1], STDOUT_FILENO);
            ::close(out[0]);
            ::close(out[1]);
            std::vector<char*> argv;
            argv.push_back(const_cast<char*>(program.c_str()));
            for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(program.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(out[1]);
        out_ = out[0];
        const bool wantTcp = hasPair(args, "--tcp") ? valueOf(args, "--tcp") != "0" : true;
        const bool wantPty = !has(args, "--no-pty");
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        std::string text;
        while (std::chrono::steady_clock::now() < deadline) {
            pollfd p{out_, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            char buf[256];
            const ssize_t n = ::read(out_, buf, sizeof buf);
            if (n <= 0) break;
            text.append(buf, std::size_t(n));
            parse(text);
            if ((!wantTcp || tcpPort_ != 0) && (!wantPty || !ptyPath_.empty())) break;
        }
        output_ = text;
    }
    ~SitlChild() { stop(); }
    SitlChild(const SitlChild&) = delete;
    SitlChild& operator=(const SitlChild&) = delete;

    bool ready() const { return tcpPort_ != 0 || !ptyPath_.empty(); }
    int tcpPort() const { return tcpPort_; }
    const std::string& ptyPath() const { return ptyPath_; }
    const std::string& output() const { return output_; }

    void stop(int signal = SIGTERM) {
        if (pid_ <= 0) return;
        ::kill(pid_, signal);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        if (out_ >= 0) ::close(out_);
        out_ = -1;
    }

  private:
    static bool has(const std::vector<std::string>& args, const std::string& flag) {
        for (const auto& a : args)
            if (a == flag) return true;
        return false;
    }
    static bool hasPair(const std::vector<std::string>& args, const std::string& flag) {
        for (std::size_t i = 0; i + 1 < args.size(); ++i)
            if (args[i] == flag) return true;
        return false;
    }
    static std::string valueOf(const std::vector<std::string>& args, const std::string& flag) {
        for (std::size_t i = 0; i + 1 < args.size(); ++i)
            if (args[i] == flag) return args[i + 1];
        return {};
    }
    void parse(const std::string& text) {
        std::size_t start = 0;
        for (std::size_t end; (end = text.find('\n', start)) != std::string::npos;
             start = end + 1) {
            const std::string line = text.substr(start, end - start);
            if (line.rfind("COM2 tcp ", 0) == 0)
                tcpPort_ = std::stoi(line.substr(line.rfind(':') + 1));
            else if (line.rfind("COM2 pty ", 0) == 0)
                ptyPath_ = line.substr(9);
        }
    }

    pid_t pid_ = -1;
    int out_ = -1;
    int tcpPort_ = 0;
    std::string ptyPath_;
    std::string output_;
};

}  // namespace imu::test
