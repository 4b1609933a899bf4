#pragma once
// TCP client link: non-blocking connect with a timeout, TCP_NODELAY. A remote close or reset
// makes the link Lost; open() connects again.
#include <chrono>
#include <string>

#include "link/link.hpp"

struct addrinfo;

namespace imu::link {

class TcpLink final : public Link {
  public:
    TcpLink(std::string host, int port,
            std::chrono::milliseconds connectTimeout = std::chrono::milliseconds(500));
    ~TcpLink() override;
    TcpLink(const TcpLink&) = delete;
    TcpLink& operator=(const TcpLink&) = delete;

    bool open() override;
    void close() override;
    std::ptrdiff_t read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
    std::ptrdiff_t write(std::span<const std::uint8_t> data,
                         std::chrono::milliseconds timeout) override;
    std::string describe() const override;

  private:
    void fail(const std::string& message);
    bool connectTo(const ::addrinfo& address, std::string& error, LinkFailure& failure);

    std::string host_;
    int port_;
    std::chrono::milliseconds connectTimeout_;
    int fd_{-1};
};

}  // namespace imu::link
