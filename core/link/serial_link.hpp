#pragma once
// A serial link, 8N1, no flow control. Real ports go through libserialport; pseudo-terminals
// (/dev/pts/N and symlinks to them), which libserialport refuses, through POSIX termios. The
// backend is chosen at each open() by what the path resolves to then.
//
// On reopen after a loss the link follows the device: if the path is gone but a port with the
// same USB serial number (or the only one with the same VID:PID) exists, it opens that one.
#include <chrono>
#include <optional>
#include <string>

#include "link/link.hpp"
#include "link/serial_ports.hpp"

struct sp_port;

namespace imu::link {

class SerialLink final : public Link {
  public:
    SerialLink(std::string path, int baud);
    ~SerialLink() override;
    SerialLink(const SerialLink&) = delete;
    SerialLink& operator=(const SerialLink&) = delete;

    bool open() override;
    void close() override;
    std::ptrdiff_t read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
    std::ptrdiff_t write(std::span<const std::uint8_t> data,
                         std::chrono::milliseconds timeout) override;
    bool setBaud(int baud) override;
    int baud() const override { return baud_; }
    bool supportsBaud() const override { return true; }
    std::string describe() const override;

    // The path currently used (it changes when the device re-enumerated under another name).
    const std::string& path() const { return path_; }
    bool usesTermios() const { return port_ == nullptr && fd_ >= 0; }
    // The USB identity remembered from the first successful open, if it was a USB device.
    const std::optional<PortInfo>& identity() const { return identity_; }

  private:
    bool openLibserialport(const std::string& path);
    bool openTermiosPath(const std::string& path);
    void fail(const std::string& message);
    bool deviceStillThere();

    std::string path_;
    int baud_;
    int fd_{-1};
    sp_port* port_{nullptr};
    std::optional<PortInfo> identity_;
    std::chrono::steady_clock::time_point lastPresenceCheck_{};
};

}  // namespace imu::link
