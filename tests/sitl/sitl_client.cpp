#include "sitl_client.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <thread>

namespace imu::test {

MavClient MavClient::tcp(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    for (int attempt = 0; attempt < 50; ++attempt) {
        if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0)
            return MavClient(fd);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::close(fd);
    return MavClient(-1);
}

MavClient MavClient::pty(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd < 0) return MavClient(-1);
    termios tio{};
    ::tcgetattr(fd, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(fd, TCSANOW, &tio);
    return MavClient(fd);
}

MavClient::MavClient(MavClient&& other) noexcept
    : fd_(other.fd_), parser_(other.parser_), encoder_(other.encoder_) {
    other.fd_ = -1;
}

MavClient::~MavClient() {
    close();
}

void MavClient::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

bool MavClient::writeAll(const std::uint8_t* data, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd_, data, n);
        if (w <= 0) return false;
        data += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}

bool MavClient::readUntil(std::chrono::milliseconds timeout,
                          const std::function<bool(const mavlink::Frame&)>& onFrame) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::uint8_t buf[4096];
    while (fd_ >= 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return false;
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n <= 0) return false;
        for (ssize_t i = 0; i < n; ++i)
            if (const mavlink::Frame* f = parser_.feed(buf[i]))
                if (onFrame(*f)) return true;
    }
    return false;
}

mavlink::msg::ParamSet paramSet(const char* id, float value) {
    mavlink::msg::ParamSet m;
    m.paramValue = value;
    m.targetSystem = 1;
    m.targetComponent = 1;
    m.paramId = mavlink::makeText<16>(id);
    m.paramType = mavlink::MAV_PARAM_TYPE_REAL32;
    return m;
}

mavlink::msg::ParamRequestRead paramRead(const char* id, int index) {
    mavlink::msg::ParamRequestRead m;
    m.paramIndex = static_cast<std::int16_t>(index);
    m.targetSystem = 1;
    m.targetComponent = 1;
    m.paramId = mavlink::makeText<16>(id);
    return m;
}

mavlink::msg::CommandLong command(std::uint16_t cmd, float p1, float p2) {
    mavlink::msg::CommandLong m;
    m.command = cmd;
    m.param1 = p1;
    m.param2 = p2;
    m.targetSystem = 1;
    m.targetComponent = 1;
    return m;
}

std::string tempPath(const std::string& stem) {
    static std::atomic<int> counter{0};
    return "/tmp/imu_sitl_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
           "_" + stem;
}

}  // namespace imu::test
