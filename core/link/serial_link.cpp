#include "link/serial_link.hpp"

#include <cerrno>

#include <fcntl.h>
#include <libserialport.h>
#include <sys/stat.h>
#include <unistd.h>

#include "link/fd_io.hpp"
#include "link/serial_access.hpp"
#include "link/termios_port.hpp"

namespace imu::link {
namespace {

// The failure's text with what to do about it (group to join, program holding the port).
std::string withHint(std::string message, const std::string& path, LinkFailure failure) {
    const std::string hint = serialAccessHint(path, failure);
    return hint.empty() ? message : message + ". " + hint;
}

std::string spError(const std::string& what) {
    char* message = sp_last_error_message();
    std::string text = what + ": " + (message ? message : "unknown error");
    sp_free_error_message(message);
    return text;
}

bool pathExists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

bool isTerminal(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return false;
    const bool tty = ::isatty(fd) == 1;
    ::close(fd);
    return tty;
}

// A path that exists but cannot be a serial port (a file, /dev/null): why, or "" when it may be
// one (or cannot be told: opening it fails, and the open's own error says why).
std::string notASerialPort(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    if (!S_ISCHR(st.st_mode)) return "not a serial port (not a character device)";
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return {};
    const bool tty = ::isatty(fd) == 1;
    ::close(fd);
    return tty ? std::string() : "not a serial port (a character device, but not a terminal)";
}

constexpr auto kPresenceCheckInterval = std::chrono::milliseconds(250);

}  // namespace

SerialLink::SerialLink(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}

SerialLink::~SerialLink() {
    close();
}

std::string SerialLink::describe() const {
    return "serial " + path_ + " @ " + std::to_string(baud_) + (usesTermios() ? " (termios)" : "");
}

bool SerialLink::open() {
    close();
    setState(LinkState::Connecting);
    std::string path = path_;
    if (!pathExists(path) && identity_) {
        if (auto moved = findSameDevice(*identity_, listSerialPorts())) path = moved->name;
    }
    bool ok = isPseudoTerminal(path) ? openTermiosPath(path) : openLibserialport(path);
    if (!ok && port_ == nullptr && isTerminal(path)) {
        // A tty libserialport does not know (gadget serial, some virtual ports): plain termios.
        const std::string libserialportError = lastError();
        const LinkFailure libserialportFailure = failure();
        ok = openTermiosPath(path);
        if (!ok) setError(libserialportError + "; termios: " + lastError(), libserialportFailure);
    }
    if (!ok) {
        // Checked only now: opening a real port just to look would pulse its DTR once more.
        if (const std::string why = notASerialPort(path); !why.empty())
            setError(path + ": " + why, LinkFailure::NotSerial);
        setState(LinkState::Closed);
        return false;
    }
    path_ = path;
    if (!identity_) {
        if (auto info = describePort(path); info && info->usbVid >= 0) identity_ = info;
    }
    lastPresenceCheck_ = std::chrono::steady_clock::now();
    setState(LinkState::Open);
    return true;
}

bool SerialLink::openTermiosPath(const std::string& path) {
    std::string error;
    fd_ = openTermios(path, baud_, error);
    if (fd_ < 0) {
        const LinkFailure why = failureFromErrno(errno);
        setError(withHint(error, path, why), why);
        return false;
    }
    return true;
}

bool SerialLink::openLibserialport(const std::string& path) {
    if (sp_get_port_by_name(path.c_str(), &port_) != SP_OK) {
        port_ = nullptr;
        if (pathExists(path))
            setError(spError("not a serial port " + path), LinkFailure::NotSerial);
        else
            setError("no such port: " + path, LinkFailure::NoSuchPort);
        return false;
    }
    std::string error;
    LinkFailure why = LinkFailure::Other;
    if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
        why = failureFromErrno(sp_last_error_code());
        error = withHint(spError("cannot open " + path), path, why);
    } else if (sp_set_baudrate(port_, baud_) != SP_OK || sp_set_bits(port_, 8) != SP_OK ||
               sp_set_parity(port_, SP_PARITY_NONE) != SP_OK ||
               sp_set_stopbits(port_, 1) != SP_OK ||
               sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE) != SP_OK) {
        error = spError("cannot configure " + path + " as 8N1 @ " + std::to_string(baud_));
    } else if (sp_get_port_handle(port_, &fd_) != SP_OK || fd_ < 0) {
        error = spError("no handle for " + path);
    } else {
        setNonBlocking(fd_, error);
    }
    if (!error.empty()) {
        setError(error, why);
        fd_ = -1;
        sp_close(port_);
        sp_free_port(port_);
        port_ = nullptr;
        return false;
    }
    sp_flush(port_, SP_BUF_INPUT);
    return true;
}

void SerialLink::close() {
    if (port_ != nullptr) {
        sp_close(port_);
        sp_free_port(port_);
        port_ = nullptr;
        fd_ = -1;
    } else if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (state() != LinkState::Lost) setState(LinkState::Closed);
}

void SerialLink::fail(const std::string& message) {
    setError(path_ + ": " + message);
    close();
    setState(LinkState::Lost);
}

bool SerialLink::deviceStillThere() {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastPresenceCheck_ < kPresenceCheckInterval) return true;
    lastPresenceCheck_ = now;
    return pathExists(path_);
}

std::ptrdiff_t SerialLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    if (fd_ < 0) return -1;
    const FdResult r = readFd(fd_, buffer, timeout);
    if (r.failed) {
        fail(r.error);
        return -1;
    }
    if (r.count == 0 && !deviceStillThere()) {
        fail("device removed");
        return -1;
    }
    countIn(r.count);
    return static_cast<std::ptrdiff_t>(r.count);
}

std::ptrdiff_t SerialLink::write(std::span<const std::uint8_t> data,
                                 std::chrono::milliseconds timeout) {
    if (fd_ < 0) return -1;
    const FdResult r = writeFd(fd_, data, timeout, false);
    if (r.failed) {
        fail(r.error);
        return -1;
    }
    countOut(r.count);
    return static_cast<std::ptrdiff_t>(r.count);
}

bool SerialLink::setBaud(int baud) {
    if (fd_ < 0) {
        baud_ = baud;
        return true;
    }
    if (port_ != nullptr) {
        if (sp_set_baudrate(port_, baud) != SP_OK) {
            setError(spError("cannot set " + std::to_string(baud) + " baud on " + path_));
            return false;
        }
        sp_flush(port_, SP_BUF_INPUT);
    } else {
        std::string error;
        if (!setTermiosBaud(fd_, baud, error)) {
            setError(path_ + ": " + error);
            return false;
        }
    }
    baud_ = baud;
    return true;
}

}  // namespace imu::link
