#pragma once
// Byte transport shared by serial ports, pseudo-terminals, TCP and UDP. A link is used by one
// thread at a time (LinkRunner's); state, last error and counters may be read from any thread.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>

#include "link/link_failure.hpp"

namespace imu::link {

enum class LinkState { Closed, Connecting, Open, Lost };

const char* toString(LinkState state);

struct LinkCounters {
    std::uint64_t bytesIn{0};
    std::uint64_t bytesOut{0};
};

class Link {
  public:
    virtual ~Link() = default;

    // Opens (or reopens) the transport. On failure the state is Closed, lastError() says why and
    // failure() names the reason (refused, no such port, permission denied, busy...).
    virtual bool open() = 0;
    virtual void close() = 0;

    // Waits up to `timeout` for input and copies what is there into `buffer`. Returns the number
    // of bytes read (0: nothing arrived), or -1 when the link failed: it is then closed, its state
    // is Lost and lastError() says why.
    virtual std::ptrdiff_t read(std::span<std::uint8_t> buffer,
                                std::chrono::milliseconds timeout) = 0;

    // Writes as much of `data` as the transport takes within `timeout`; returns the count written
    // or -1 when the link failed (closed, Lost).
    virtual std::ptrdiff_t write(std::span<const std::uint8_t> data,
                                 std::chrono::milliseconds timeout) = 0;

    // Serial-like links change their line rate (and drop stale input); others return false.
    virtual bool setBaud(int baud) {
        (void)baud;
        return false;
    }
    virtual int baud() const { return 0; }
    virtual bool supportsBaud() const { return false; }

    // What the link talks to, for logs and the user: "serial /dev/ttyUSB0 @ 921600".
    virtual std::string describe() const = 0;

    LinkState state() const { return state_.load(); }
    std::string lastError() const;
    LinkFailure failure() const;
    LinkCounters counters() const { return {bytesIn_.load(), bytesOut_.load()}; }

  protected:
    // Opening successfully forgets the reason of an earlier failure.
    void setState(LinkState state);
    void setError(std::string message, LinkFailure failure = LinkFailure::Other);
    void countIn(std::size_t n) { bytesIn_ += n; }
    void countOut(std::size_t n) { bytesOut_ += n; }

  private:
    std::atomic<LinkState> state_{LinkState::Closed};
    std::atomic<std::uint64_t> bytesIn_{0};
    std::atomic<std::uint64_t> bytesOut_{0};
    mutable std::mutex errorMutex_;
    std::string lastError_;
    LinkFailure failure_{LinkFailure::None};
};

}  // namespace imu::link
