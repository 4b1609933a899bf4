#pragma once
// UDP link. Listening (`udp:PORT`): binds the port on all interfaces and replies to whoever
// sent the last datagram; output before anyone has written is discarded (counted). Sending
// (`udp:HOST:PORT`): sends to that address from an ephemeral port and reads the replies.
// UDP has no connection, so the link is never Lost by the peer going away.
#include <cstdint>
#include <string>

#include <sys/socket.h>

#include "link/link.hpp"

namespace imu::link {

class UdpLink final : public Link {
  public:
    // host empty: listen on `port`; otherwise send to host:port.
    UdpLink(std::string host, int port);
    ~UdpLink() override;
    UdpLink(const UdpLink&) = delete;
    UdpLink& operator=(const UdpLink&) = delete;

    bool open() override;
    void close() override;
    std::ptrdiff_t read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
    std::ptrdiff_t write(std::span<const std::uint8_t> data,
                         std::chrono::milliseconds timeout) override;
    std::string describe() const override;

    // The local port (useful after listening on port 0).
    int localPort() const;
    bool hasPeer() const { return peerLength_ != 0; }
    std::uint64_t bytesDiscarded() const { return discarded_; }

  private:
    std::string host_;
    int port_;
    int fd_{-1};
    sockaddr_storage peer_{};
    socklen_t peerLength_{0};
    std::uint64_t discarded_{0};
};

}  // namespace imu::link
