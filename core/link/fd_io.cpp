#include "link/fd_io.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace imu::link {

std::string errnoText(const std::string& what) {
    return what + ": " + std::strerror(errno);
}

bool setNonBlocking(int fd, std::string& error) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
        error = errnoText("fcntl O_NONBLOCK");
        return false;
    }
    return true;
}

FdResult readFd(int fd, std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    FdResult result;
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(timeout.count()));
    if (ready < 0) {
        if (errno == EINTR) return result;
        result.failed = true;
        result.error = errnoText("poll");
        return result;
    }
    if (ready == 0) return result;
    if (pfd.revents & POLLNVAL) {
        result.failed = true;
        result.error = "descriptor is not open";
        return result;
    }
    // Read even on POLLHUP/POLLERR: the last bytes before a hang-up are still delivered.
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) {
        result.count = static_cast<std::size_t>(n);
        return result;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        if (pfd.revents & (POLLHUP | POLLERR)) {
            result.failed = true;
            result.error = "hang-up";
        }
        return result;
    }
    result.failed = true;
    result.error = n == 0 ? std::string("closed by the other end") : errnoText("read");
    return result;
}

FdResult writeFd(int fd, std::span<const std::uint8_t> data, std::chrono::milliseconds timeout,
                 bool isSocket) {
    FdResult result;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (result.count < data.size()) {
        const auto rest = data.subspan(result.count);
        const ssize_t n = isSocket ? ::send(fd, rest.data(), rest.size(), MSG_NOSIGNAL)
                                   : ::write(fd, rest.data(), rest.size());
        if (n > 0) {
            result.count += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
            result.failed = true;
            result.error = errnoText("write");
            return result;
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        pollfd pfd{fd, POLLOUT, 0};
        if (::poll(&pfd, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) {
            result.failed = true;
            result.error = errnoText("poll");
            return result;
        }
        if (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) {
            result.failed = true;
            result.error = "hang-up while writing";
            return result;
        }
    }
    return result;
}

}  // namespace imu::link
