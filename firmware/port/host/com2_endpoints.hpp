#pragma once
// Where imu-sitl's COM2 goes: a pseudo-terminal (raw mode, optional symlink) and a TCP server
// with one client at a time (a new client replaces the old one). Both non-blocking; bytes a
// consumer cannot take are kept up to a limit, then dropped and counted.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace imu::fw::host {

class OutputQueue {
  public:
    static constexpr std::size_t kLimit = 256 * 1024;
    void append(const std::vector<std::uint8_t>& bytes);
    // Writes as much as the descriptor takes; false when the descriptor failed (closed).
    bool writeTo(int fd);
    std::size_t size() const { return bytes_.size() - sent_; }
    void clear() {
        bytes_.clear();
        sent_ = 0;
    }
    std::uint64_t dropped() const { return dropped_; }

  private:
    std::vector<std::uint8_t> bytes_;
    std::size_t sent_ = 0;
    std::uint64_t dropped_ = 0;
};

class PtyEndpoint {
  public:
    PtyEndpoint() = default;
    ~PtyEndpoint();
    PtyEndpoint(const PtyEndpoint&) = delete;
    PtyEndpoint& operator=(const PtyEndpoint&) = delete;

    // Opens the pty (raw mode) and makes `linkPath` (if not empty) a symlink to it.
    bool open(const std::string& linkPath, std::string& error);
    const std::string& path() const { return slavePath_; }
    int fd() const { return master_; }

    void send(const std::vector<std::uint8_t>& bytes);
    void flush();
    std::size_t pending() const { return out_.size(); }
    // Appends what the other side wrote.
    void receive(std::vector<std::uint8_t>& into);
    void close();

  private:
    int master_ = -1;
    int slaveKeepAlive_ = -1;  // keeps the line open (and raw) while no client has it open
    std::string slavePath_;
    std::string linkPath_;
    OutputQueue out_;
};

class TcpServerEndpoint {
  public:
    TcpServerEndpoint() = default;
    ~TcpServerEndpoint();
    TcpServerEndpoint(const TcpServerEndpoint&) = delete;
    TcpServerEndpoint& operator=(const TcpServerEndpoint&) = delete;

    bool listen(const std::string& host, std::uint16_t port, std::string& error);
    std::uint16_t port() const { return port_; }
    int listenFd() const { return listen_; }
    int clientFd() const { return client_; }
    bool connected() const { return client_ >= 0; }

    // Accepts a waiting client (replacing the current one).
    void acceptPending();
    void send(const std::vector<std::uint8_t>& bytes);
    void flush();
    std::size_t pending() const { return out_.size(); }
    void receive(std::vector<std::uint8_t>& into);
    void close();
    std::uint32_t clientsAccepted() const { return accepted_; }

  private:
    void dropClient();

    int listen_ = -1;
    int client_ = -1;
    std::uint16_t port_ = 0;
    OutputQueue out_;
    std::uint32_t accepted_ = 0;
};

}  // namespace imu::fw::host
