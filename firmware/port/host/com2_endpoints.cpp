#include "port/host/com2_endpoints.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace imu::fw::host {
namespace {

void setNonBlocking(int fd) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

// Reads everything available; false when the peer closed or the descriptor failed.
bool readAvailable(int fd, std::vector<std::uint8_t>& into) {
    std::uint8_t buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            into.insert(into.end(), buffer, buffer + n);
            continue;
        }
        if (n == 0) return false;
        return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    }
}

}  // namespace

void OutputQueue::append(const std::vector<std::uint8_t>& bytes) {
    if (size() + bytes.size() > kLimit) {
        dropped_ += bytes.size();
        return;
    }
    if (sent_ > 0 && sent_ == bytes_.size()) {
        bytes_.clear();
        sent_ = 0;
    }
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
}

bool OutputQueue::writeTo(int fd) {
    while (sent_ < bytes_.size()) {
        const ssize_t n = ::send(fd, bytes_.data() + sent_, bytes_.size() - sent_, MSG_NOSIGNAL);
        if (n < 0 && errno == ENOTSOCK) {
            const ssize_t w = ::write(fd, bytes_.data() + sent_, bytes_.size() - sent_);
            if (w > 0) {
                sent_ += static_cast<std::size_t>(w);
                continue;
            }
            return w < 0 && (errno == EAGAIN || errno == EINTR);
        }
        if (n > 0) {
            sent_ += static_cast<std::size_t>(n);
            continue;
        }
        return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR);
    }
    bytes_.clear();
    sent_ = 0;
    return true;
}

// --- pty ---

PtyEndpoint::~PtyEndpoint() {
    close();
}

bool PtyEndpoint::open(const std::string& linkPath, std::string& error) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
        error = std::string("posix_openpt: ") + std::strerror(errno);
        return false;
    }
    const char* name = ::ptsname(master_);
    if (name == nullptr) {
        error = "ptsname failed";
        return false;
    }
    slavePath_ = name;
    slaveKeepAlive_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slaveKeepAlive_ >= 0) {
        termios tio{};
        if (::tcgetattr(slaveKeepAlive_, &tio) == 0) {
            ::cfmakeraw(&tio);
            ::cfsetispeed(&tio, B921600);
            ::cfsetospeed(&tio, B921600);
            ::tcsetattr(slaveKeepAlive_, TCSANOW, &tio);
        }
    }
    setNonBlocking(master_);
    if (!linkPath.empty()) {
        ::unlink(linkPath.c_str());
        if (::symlink(slavePath_.c_str(), linkPath.c_str()) != 0) {
            error = "symlink " + linkPath + ": " + std::strerror(errno);
            return false;
        }
        linkPath_ = linkPath;
    }
    return true;
}

void PtyEndpoint::send(const std::vector<std::uint8_t>& bytes) {
    if (master_ < 0 || bytes.empty()) return;
    out_.append(bytes);
    flush();
}

void PtyEndpoint::flush() {
    if (master_ >= 0) out_.writeTo(master_);
}

void PtyEndpoint::receive(std::vector<std::uint8_t>& into) {
    if (master_ >= 0) readAvailable(master_, into);
}

void PtyEndpoint::close() {
    if (!linkPath_.empty()) {
        ::unlink(linkPath_.c_str());
        linkPath_.clear();
    }
    if (slaveKeepAlive_ >= 0) ::close(slaveKeepAlive_);
    if (master_ >= 0) ::close(master_);
    slaveKeepAlive_ = master_ = -1;
}

// --- TCP ---

TcpServerEndpoint::~TcpServerEndpoint() {
    close();
}

bool TcpServerEndpoint::listen(const std::string& host, std::uint16_t port, std::string& error) {
    listen_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (listen_ < 0) {
        error = std::string("socket: ") + std::strerror(errno);
        return false;
    }
    const int one = 1;
    ::setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
        error = "bad TCP host address " + host;
        return false;
    }
    if (::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(listen_, 4) != 0) {
        error = "TCP " + host + ":" + std::to_string(port) + ": " + std::strerror(errno);
        return false;
    }
    socklen_t len = sizeof addr;
    ::getsockname(listen_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    setNonBlocking(listen_);
    return true;
}

void TcpServerEndpoint::acceptPending() {
    if (listen_ < 0) return;
    for (;;) {
        const int fd = ::accept(listen_, nullptr, nullptr);
        if (fd < 0) return;
        dropClient();
        setNonBlocking(fd);
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        client_ = fd;
        ++accepted_;
    }
}

void TcpServerEndpoint::dropClient() {
    if (client_ >= 0) ::close(client_);
    client_ = -1;
    out_.clear();
}

void TcpServerEndpoint::send(const std::vector<std::uint8_t>& bytes) {
    if (client_ < 0 || bytes.empty()) return;
    out_.append(bytes);
    flush();
}

void TcpServerEndpoint::flush() {
    if (client_ >= 0 && !out_.writeTo(client_)) dropClient();
}

void TcpServerEndpoint::receive(std::vector<std::uint8_t>& into) {
    if (client_ >= 0 && !readAvailable(client_, into)) dropClient();
}

void TcpServerEndpoint::close() {
    dropClient();
    if (listen_ >= 0) ::close(listen_);
    listen_ = -1;
}

}  // namespace imu::fw::host
