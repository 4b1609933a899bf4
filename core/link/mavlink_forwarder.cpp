#include "link/mavlink_forwarder.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/thread_name.hpp"
#include "link/link_spec.hpp"

namespace imu::link {

struct MavlinkForwarder::Peer {
    ForwardTarget target;
    int fd{-1};
    std::atomic<std::uint64_t> framesOut{0}, bytesOut{0}, framesDropped{0}, datagramsIn{0},
        bytesIn{0}, refusals{0};
    ~Peer() {
        if (fd >= 0) ::close(fd);
    }
};

std::optional<ForwardTarget> parseForwardTarget(std::string_view text, std::string& error) {
    const LinkSpecResult parsed = parseLinkSpec(text);
    if (!parsed) {
        error = parsed.error;
        return std::nullopt;
    }
    if (parsed.spec->kind != LinkKind::Udp || parsed.spec->host.empty()) {
        error = "a forward target is udp:HOST:PORT, not '" + std::string(text) + "'";
        return std::nullopt;
    }
    return ForwardTarget{parsed.spec->host, parsed.spec->port};
}

std::string toString(const ForwardTarget& t) {
    const bool ipv6 = t.host.find(':') != std::string::npos;
    return "udp:" + (ipv6 ? "[" + t.host + "]" : t.host) + ":" + std::to_string(t.port);
}

MavlinkForwarder::MavlinkForwarder(std::vector<ForwardTarget> targets)
    : targets_(std::move(targets)) {}

MavlinkForwarder::~MavlinkForwarder() {
    stop();
}

bool MavlinkForwarder::start(ToVehicle toVehicle, std::string& error) {
    stop();
    peers_.clear();
    for (const ForwardTarget& t : targets_) {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_DGRAM;
        addrinfo* address = nullptr;
        const std::string service = std::to_string(t.port);
        if (const int rc = ::getaddrinfo(t.host.c_str(), service.c_str(), &hints, &address);
            rc != 0 || address == nullptr) {
            error = "forward " + toString(t) + ": cannot resolve host '" + t.host +
                    "': " + ::gai_strerror(rc);
            peers_.clear();
            return false;
        }
        auto peer = std::make_unique<Peer>();
        peer->target = t;
        peer->fd = ::socket(address->ai_family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        // Connected: send() needs no address, and only this peer's datagrams are received.
        const bool ok =
            peer->fd >= 0 && ::connect(peer->fd, address->ai_addr, address->ai_addrlen) == 0;
        const int err = errno;
        ::freeaddrinfo(address);
        if (!ok) {
            error = "forward " + toString(t) + ": " + std::strerror(err);
            peers_.clear();
            return false;
        }
        peers_.push_back(std::move(peer));
    }
    int wake[2];
    if (::pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0) {
        error = std::string("forward: pipe: ") + std::strerror(errno);
        peers_.clear();
        return false;
    }
    wakeRead_ = wake[0];
    wakeWrite_ = wake[1];
    toVehicle_ = std::move(toVehicle);
    parser_ = mavlink::Parser();
    running_ = true;
    thread_ = std::thread([this] { receiveLoop(); });
    return true;
}

void MavlinkForwarder::stop() {
    if (!running_.exchange(false)) return;
    const char byte = 1;
    (void)!::write(wakeWrite_, &byte, 1);
    if (thread_.joinable()) thread_.join();
    ::close(wakeRead_);
    ::close(wakeWrite_);
    wakeRead_ = wakeWrite_ = -1;
}

void MavlinkForwarder::fromVehicle(std::span<const std::uint8_t> bytes) {
    if (!running_) return;
    parser_.feed(bytes, [this](const mavlink::Frame& frame) {
        const auto raw = frame.bytes();
        for (const auto& peer : peers_) {
            const ssize_t n = ::send(peer->fd, raw.data(), raw.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
            if (n == static_cast<ssize_t>(raw.size())) {
                ++peer->framesOut;
                peer->bytesOut += raw.size();
            } else {
                ++peer->framesDropped;  // EAGAIN, ENOBUFS, ECONNREFUSED: gone, the link goes on
            }
        }
    });
}

void MavlinkForwarder::receiveLoop() {
    io::nameThisThread("imu-forward");
    std::vector<pollfd> fds;
    fds.push_back({wakeRead_, POLLIN, 0});
    for (const auto& peer : peers_) fds.push_back({peer->fd, POLLIN, 0});
    std::array<std::uint8_t, 65536> buffer{};
    while (running_) {
        if (::poll(fds.data(), fds.size(), 500) <= 0) continue;
        if (fds[0].revents != 0) break;
        for (std::size_t i = 1; i < fds.size(); ++i) {
            if (fds[i].revents == 0) continue;
            Peer& peer = *peers_[i - 1];
            for (;;) {
                const ssize_t n = ::recv(peer.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
                // n < 0: drained (EAGAIN), or the ICMP "refused" of a peer not listening yet.
                if (n < 0 && errno != ECONNREFUSED) break;
                if (n < 0) ++peer.refusals;
                if (n <= 0) continue;
                ++peer.datagramsIn;
                peer.bytesIn += static_cast<std::uint64_t>(n);
                if (toVehicle_) toVehicle_(std::span(buffer.data(), static_cast<std::size_t>(n)));
            }
        }
    }
}

std::vector<ForwardPeerCounters> MavlinkForwarder::counters() const {
    std::vector<ForwardPeerCounters> out;
    for (const auto& p : peers_)
        out.push_back({toString(p->target), p->framesOut, p->bytesOut, p->framesDropped,
                       p->datagramsIn, p->bytesIn, p->refusals});
    return out;
}

std::string describe(const ForwardPeerCounters& f) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s: %llu frames (%llu bytes) out, %llu dropped, %llu datagrams (%llu bytes) in",
                  f.target.c_str(), static_cast<unsigned long long>(f.framesOut),
                  static_cast<unsigned long long>(f.bytesOut),
                  static_cast<unsigned long long>(f.framesDropped),
                  static_cast<unsigned long long>(f.datagramsIn),
                  static_cast<unsigned long long>(f.bytesIn));
    std::string out = text;
    if (f.refusals > 0) out += ", not listening (" + std::to_string(f.refusals) + " refusals)";
    return out;
}

}  // namespace imu::link
