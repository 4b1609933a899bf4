#pragma once
// Owns one link on its own thread, outside any GUI thread: reads continuously, hands the bytes
// to a callback or a bounded queue, writes what was queued for sending, and reconnects by itself
// (every reconnectInterval) after an unplug, a remote close or a device restart. A failed link is
// closed at once, so a port is never held once its device is gone.
//
// Inbound: with a bytes callback set, bytes go to it (on the runner thread); otherwise they are
// queued for receive(); when the queue is full the oldest bytes are dropped and counted.
// Outbound: send() queues whole messages; a message that does not fit is refused and counted.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "link/baud_probe.hpp"
#include "link/byte_queue.hpp"
#include "link/frame_validator.hpp"
#include "link/link.hpp"

namespace imu::link {

class LinkStats;

struct LinkRunnerOptions {
    std::size_t inboundCapacity{1 << 20};  // bytes
    std::size_t outboundCapacity{64 << 10};
    std::chrono::milliseconds reconnectInterval{200};
    std::chrono::milliseconds readTimeout{5};  // also the latency of queued output
    bool autoBaud{false};                      // probe at each (re)connect; needs validatorFactory
    BaudProbeOptions probe;
    FrameValidatorFactory validatorFactory;
};

struct LinkRunnerCounters {
    std::uint64_t bytesIn{0};
    std::uint64_t bytesOut{0};
    std::uint64_t inboundDropped{0};   // bytes dropped because the inbound queue was full
    std::uint64_t outboundRefused{0};  // bytes send() refused because the outbound queue was full
    std::uint64_t connects{0};         // successful opens (1 + reconnects)
    std::uint64_t losses{0};
    int baud{0};  // current rate of a serial link (locked rate when probed)
};

class LinkRunner {
  public:
    using BytesCallback = std::function<void(std::span<const std::uint8_t>)>;
    using StateCallback = std::function<void(LinkState state, const std::string& error)>;

    explicit LinkRunner(std::unique_ptr<Link> link, LinkRunnerOptions options = {});
    ~LinkRunner();
    LinkRunner(const LinkRunner&) = delete;
    LinkRunner& operator=(const LinkRunner&) = delete;

    // Set these before start(). Callbacks run on the runner thread. Every (re)connect calls the
    // state callback with Open before the bytes callback sees the first byte of that connection:
    // a consumer that parses the stream restarts its parser there (a partial frame of the old
    // connection must not join the new bytes).
    void setBytesCallback(BytesCallback callback) { onBytes_ = std::move(callback); }
    void setStateCallback(StateCallback callback) { onState_ = std::move(callback); }
    void setStats(LinkStats* stats) { stats_ = stats; }

    void start();
    void stop();  // closes the link; state Closed
    bool running() const { return running_.load(); }

    bool send(std::span<const std::uint8_t> data);
    // Moves up to `max` queued inbound bytes to the end of `out`; returns the count.
    std::size_t receive(std::vector<std::uint8_t>& out, std::size_t max = SIZE_MAX);
    std::size_t pendingInbound() const;

    LinkState state() const { return state_.load(); }
    std::string lastError() const;
    // The reason of the last failed open or loss; None while the link is open.
    LinkFailure lastFailure() const;
    LinkRunnerCounters counters() const;
    std::string describe() const;
    // Waits until the state is `wanted` (or the timeout passes); true if it is.
    bool waitForState(LinkState wanted, std::chrono::milliseconds timeout) const;

  private:
    void run();
    bool connect(std::string& error, std::vector<std::uint8_t>& firstBytes);
    void deliver(std::span<const std::uint8_t> bytes);
    void flushOutbound();
    void changeState(LinkState state, const std::string& error,
                     LinkFailure failure = LinkFailure::None);
    void sleepFor(std::chrono::milliseconds duration);

    std::unique_ptr<Link> link_;
    LinkRunnerOptions options_;
    BytesCallback onBytes_;
    StateCallback onState_;
    LinkStats* stats_{nullptr};

    std::thread thread_;
    std::atomic<bool> running_{false};
    std::atomic<bool> stopRequested_{false};
    std::atomic<LinkState> state_{LinkState::Closed};
    int lockedBaud_{0};

    mutable std::mutex mutex_;  // guards queues, counters, error
    mutable std::condition_variable changed_;
    ByteQueue inbound_;
    ByteQueue outbound_;
    LinkRunnerCounters counters_;
    std::string lastError_;
    LinkFailure lastFailure_{LinkFailure::None};
};

}  // namespace imu::link
