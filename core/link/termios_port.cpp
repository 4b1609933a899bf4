#include "link/termios_port.hpp"

#include <array>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <utility>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "link/fd_io.hpp"

namespace imu::link {
namespace {

constexpr std::array<std::pair<int, speed_t>, 14> kSpeeds{{{1200, B1200},
                                                           {2400, B2400},
                                                           {4800, B4800},
                                                           {9600, B9600},
                                                           {19200, B19200},
                                                           {38400, B38400},
                                                           {57600, B57600},
                                                           {115200, B115200},
                                                           {230400, B230400},
                                                           {460800, B460800},
                                                           {500000, B500000},
                                                           {921600, B921600},
                                                           {1000000, B1000000},
                                                           {2000000, B2000000}}};

bool speedFor(int baud, speed_t& speed) {
    for (const auto& [rate, constant] : kSpeeds) {
        if (rate == baud) {
            speed = constant;
            return true;
        }
    }
    return false;
}

}  // namespace

bool setTermiosBaud(int fd, int baud, std::string& error) {
    speed_t speed{};
    if (!speedFor(baud, speed)) {
        error = "baud rate " + std::to_string(baud) + " is not supported on this port";
        return false;
    }
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        error = errnoText("tcgetattr");
        return false;
    }
    ::cfsetispeed(&tio, speed);
    ::cfsetospeed(&tio, speed);
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        error = errnoText("tcsetattr");
        return false;
    }
    ::tcflush(fd, TCIFLUSH);
    return true;
}

int termiosBaud(int fd) {
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) return 0;
    const speed_t speed = ::cfgetospeed(&tio);
    for (const auto& [rate, constant] : kSpeeds) {
        if (constant == speed) return rate;
    }
    return 0;
}

int openTermios(const std::string& path, int baud, std::string& error) {
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = errnoText("open " + path);
        return -1;
    }
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        error = errnoText("tcgetattr " + path);
        ::close(fd);
        return -1;
    }
    ::cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        error = errnoText("tcsetattr " + path);
        ::close(fd);
        return -1;
    }
    if (!setTermiosBaud(fd, baud, error)) {
        ::close(fd);
        return -1;
    }
    return fd;
}

bool isPseudoTerminal(const std::string& path) {
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved) == nullptr) return false;
    return std::string(resolved).starts_with("/dev/pts/");
}

}  // namespace imu::link
