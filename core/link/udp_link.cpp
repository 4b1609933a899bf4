#include "link/udp_link.hpp"

#include <cerrno>
#include <cstring>

#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <unistd.h>

#include "link/fd_io.hpp"

namespace imu::link {

UdpLink::UdpLink(std::string host, int port) : host_(std::move(host)), port_(port) {}

UdpLink::~UdpLink() {
    close();
}

std::string UdpLink::describe() const {
    return host_.empty() ? "udp listen :" + std::to_string(port_)
                         : "udp " + host_ + ":" + std::to_string(port_);
}

int UdpLink::localPort() const {
    sockaddr_storage local{};
    socklen_t length = sizeof local;
    if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &length) != 0) {
        return 0;
    }
    if (local.ss_family == AF_INET6) {
        return ntohs(reinterpret_cast<sockaddr_in6*>(&local)->sin6_port);
    }
    return ntohs(reinterpret_cast<sockaddr_in*>(&local)->sin_port);
}

bool UdpLink::open() {
    close();
    setState(LinkState::Connecting);
    peerLength_ = 0;
    std::string error;
    LinkFailure failure = LinkFailure::Other;
    if (host_.empty()) {
        fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        sockaddr_in local{};
        local.sin_family = AF_INET;
        local.sin_addr.s_addr = htonl(INADDR_ANY);
        local.sin_port = htons(static_cast<std::uint16_t>(port_));
        if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
            failure = failureFromErrno(errno);
            error = errnoText("bind udp port " + std::to_string(port_));
        }
    } else {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_DGRAM;
        addrinfo* addresses = nullptr;
        const std::string service = std::to_string(port_);
        if (const int rc = ::getaddrinfo(host_.c_str(), service.c_str(), &hints, &addresses);
            rc != 0 || addresses == nullptr) {
            error = "cannot resolve host '" + host_ + "': " + ::gai_strerror(rc);
            failure = LinkFailure::UnknownHost;
        } else {
            fd_ = ::socket(addresses->ai_family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
            if (fd_ < 0) error = errnoText("socket");
            std::memcpy(&peer_, addresses->ai_addr, addresses->ai_addrlen);
            peerLength_ = addresses->ai_addrlen;
            ::freeaddrinfo(addresses);
        }
    }
    if (!error.empty()) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        setError(error, failure);
        setState(LinkState::Closed);
        return false;
    }
    setState(LinkState::Open);
    return true;
}

void UdpLink::close() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    setState(LinkState::Closed);
}

std::ptrdiff_t UdpLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    if (fd_ < 0) return -1;
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, static_cast<int>(timeout.count())) <= 0) return 0;
    sockaddr_storage from{};
    socklen_t length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), 0,
                                 reinterpret_cast<sockaddr*>(&from), &length);
    if (n <= 0) return 0;  // ICMP errors and empty datagrams: nothing to deliver
    if (host_.empty()) {
        peer_ = from;
        peerLength_ = length;
    }
    countIn(static_cast<std::size_t>(n));
    return n;
}

std::ptrdiff_t UdpLink::write(std::span<const std::uint8_t> data, std::chrono::milliseconds) {
    if (fd_ < 0) return -1;
    if (peerLength_ == 0) {
        discarded_ += data.size();
        return static_cast<std::ptrdiff_t>(data.size());
    }
    const ssize_t n = ::sendto(fd_, data.data(), data.size(), 0,
                               reinterpret_cast<const sockaddr*>(&peer_), peerLength_);
    if (n < 0) {
        // A full socket buffer or an unreachable peer: the datagram is gone, the link stays.
        discarded_ += data.size();
        return static_cast<std::ptrdiff_t>(data.size());
    }
    countOut(static_cast<std::size_t>(n));
    return n;
}

}  // namespace imu::link
