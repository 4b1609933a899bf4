#pragma once
// A program run as a child process for tests: stdout (and stderr, if asked) on a pipe that the
// test reads until a line appears; signals sent by pid; reaped when done.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace imu::testing_support {

class ChildProcess {
  public:
    ChildProcess() = default;
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess() {
        if (pid_ > 0 && !reaped_) {
            ::kill(pid_, SIGKILL);
            wait();
        }
        if (out_ >= 0) ::close(out_);
    }

    // Starts `program` with `args`; `env` entries ("NAME=value") are added to the environment.
    bool start(const std::string& program, const std::vector<std::string>& args,
               const std::vector<std::string>& env = {}, bool withStderr = false) {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0) return false;
        pid_ = ::fork();
        if (pid_ < 0) return false;
        if (pid_ == 0) {
            ::dup2(fds[1], STDOUT_FILENO);
            if (withStderr) ::dup2(fds[1], STDERR_FILENO);
            for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
            std::vector<char*> argv{const_cast<char*>(program.c_str())};
            for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(program.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(fds[1]);
        out_ = fds[0];
        return true;
    }

    // Reads output until `text` has appeared (true) or the timeout or the end of the output.
    bool waitForOutput(const std::string& text, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (output_.find(text) == std::string::npos) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0 || !readSome(static_cast<int>(left.count()))) return false;
        }
        return true;
    }
    // Reads what is there now (without waiting).
    void drainOutput() {
        while (readSome(0)) {
        }
    }

    // The text after `prefix` up to the end of its line ("" when not there yet).
    std::string lineAfter(const std::string& prefix) const {
        const auto at = output_.find(prefix);
        if (at == std::string::npos) return {};
        const auto end = output_.find('\n', at);
        if (end == std::string::npos) return {};
        return output_.substr(at + prefix.size(), end - at - prefix.size());
    }

    bool signal(int sig) const { return pid_ > 0 && !reaped_ && ::kill(pid_, sig) == 0; }
    // Waits for the exit; the raw waitpid status.
    int wait() {
        if (pid_ <= 0 || reaped_) return status_;
        while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
        }
        reaped_ = true;
        return status_;
    }
    // Waits at most `timeout`; false if the process is still running.
    bool waitFor(std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (!reaped_) {
            const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
            if (r == pid_) reaped_ = true;
            if (reaped_ || std::chrono::steady_clock::now() > deadline) break;
            drainOutput();
            ::usleep(5000);
        }
        return reaped_;
    }

    pid_t pid() const { return pid_; }
    const std::string& output() const { return output_; }

  private:
    bool readSome(int timeoutMs) {
        pollfd p{out_, POLLIN, 0};
        if (::poll(&p, 1, timeoutMs) <= 0) return false;
        char buf[4096];
        const ssize_t n = ::read(out_, buf, sizeof buf);
        if (n <= 0) return false;
        output_.append(buf, static_cast<std::size_t>(n));
        return true;
    }

    pid_t pid_ = -1;
    int out_ = -1;
    int status_ = 0;
    bool reaped_ = false;
    std::string output_;
};

// True while a process with this pid exists and is not a zombie.
inline bool processAlive(pid_t pid) {
    if (::kill(pid, 0) != 0) return false;
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/stat", static_cast<int>(pid));
    FILE* f = std::fopen(path, "r");
    if (!f) return false;
    char state = '?';
    const int n = std::fscanf(f, "%*d %*s %c", &state);
    std::fclose(f);
    return n == 1 && state != 'Z';
}

}  // namespace imu::testing_support
