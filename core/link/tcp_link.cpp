#include "link/tcp_link.hpp"

#include <cerrno>
#include <cstring>

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "link/fd_io.hpp"

namespace imu::link {

TcpLink::TcpLink(std::string host, int port, std::chrono::milliseconds connectTimeout)
    : host_(std::move(host)), port_(port), connectTimeout_(connectTimeout) {}

TcpLink::~TcpLink() {
    close();
}

std::string TcpLink::describe() const {
    return "tcp " + host_ + ":" + std::to_string(port_);
}

bool TcpLink::connectTo(const addrinfo& address, std::string& error, LinkFailure& failure) {
    fd_ = ::socket(address.ai_family, address.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                   address.ai_protocol);
    if (fd_ < 0) {
        error = errnoText("socket");
        failure = failureFromErrno(errno);
        return false;
    }
    if (::connect(fd_, address.ai_addr, address.ai_addrlen) != 0) {
        if (errno != EINPROGRESS) {
            failure = failureFromErrno(errno);
            error = errnoText("connect " + describe());
            ::close(fd_);
            fd_ = -1;
            return false;
        }
        pollfd pfd{fd_, POLLOUT, 0};
        const int ready = ::poll(&pfd, 1, static_cast<int>(connectTimeout_.count()));
        int soError = 0;
        socklen_t length = sizeof soError;
        if (ready == 0) {
            error = "connect " + describe() + ": timed out after " +
                    std::to_string(connectTimeout_.count()) + " ms";
            failure = LinkFailure::TimedOut;
        } else if (ready < 0) {
            failure = LinkFailure::Other;
            error = errnoText("poll");
        } else if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &soError, &length) != 0 ||
                   soError != 0) {
            error = "connect " + describe() + ": " + std::strerror(soError);
            failure = failureFromErrno(soError);
        }
        if (!error.empty()) {
            ::close(fd_);
            fd_ = -1;
            return false;
        }
    }
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    return true;
}

bool TcpLink::open() {
    close();
    setState(LinkState::Connecting);
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* addresses = nullptr;
    const std::string service = std::to_string(port_);
    if (const int rc = ::getaddrinfo(host_.c_str(), service.c_str(), &hints, &addresses); rc != 0) {
        setError("cannot resolve host '" + host_ + "': " + ::gai_strerror(rc),
                 LinkFailure::UnknownHost);
        setState(LinkState::Closed);
        return false;
    }
    std::string error;
    LinkFailure failure = LinkFailure::Other;
    for (addrinfo* a = addresses; a != nullptr; a = a->ai_next) {
        error.clear();
        if (connectTo(*a, error, failure)) break;
    }
    ::freeaddrinfo(addresses);
    if (fd_ < 0) {
        setError(error, failure);
        setState(LinkState::Closed);
        return false;
    }
    setState(LinkState::Open);
    return true;
}

void TcpLink::close() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (state() != LinkState::Lost) setState(LinkState::Closed);
}

void TcpLink::fail(const std::string& message) {
    setError(describe() + ": " + message);
    close();
    setState(LinkState::Lost);
}

std::ptrdiff_t TcpLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    if (fd_ < 0) return -1;
    const FdResult r = readFd(fd_, buffer, timeout);
    if (r.failed) {
        fail(r.error);
        return -1;
    }
    countIn(r.count);
    return static_cast<std::ptrdiff_t>(r.count);
}

std::ptrdiff_t TcpLink::write(std::span<const std::uint8_t> data,
                              std::chrono::milliseconds timeout) {
    if (fd_ < 0) return -1;
    const FdResult r = writeFd(fd_, data, timeout, true);
    if (r.failed) {
        fail(r.error);
        return -1;
    }
    countOut(r.count);
    return static_cast<std::ptrdiff_t>(r.count);
}

}  // namespace imu::link
