#include "link/link_runner.hpp"

#include <array>

#include "io/thread_name.hpp"
#include "link/link_stats.hpp"

namespace imu::link {

LinkRunner::LinkRunner(std::unique_ptr<Link> link, LinkRunnerOptions options)
    : link_(std::move(link)),
      options_(std::move(options)),
      inbound_(options_.inboundCapacity),
      outbound_(options_.outboundCapacity) {}

LinkRunner::~LinkRunner() {
    stop();
}

std::string LinkRunner::describe() const {
    return link_ ? link_->describe() : "no link";
}

void LinkRunner::start() {
    if (running_.exchange(true)) return;
    stopRequested_ = false;
    thread_ = std::thread([this] { run(); });
}

void LinkRunner::stop() {
    if (!running_.load()) return;
    {
        std::lock_guard lock(mutex_);
        stopRequested_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    running_ = false;
}

bool LinkRunner::send(std::span<const std::uint8_t> data) {
    std::lock_guard lock(mutex_);
    if (!outbound_.tryPush(data)) {
        counters_.outboundRefused += data.size();
        return false;
    }
    return true;
}

std::size_t LinkRunner::receive(std::vector<std::uint8_t>& out, std::size_t max) {
    std::lock_guard lock(mutex_);
    return inbound_.popInto(out, max);
}

std::size_t LinkRunner::pendingInbound() const {
    std::lock_guard lock(mutex_);
    return inbound_.size();
}

std::string LinkRunner::lastError() const {
    std::lock_guard lock(mutex_);
    return lastError_;
}

LinkFailure LinkRunner::lastFailure() const {
    std::lock_guard lock(mutex_);
    return lastFailure_;
}

LinkRunnerCounters LinkRunner::counters() const {
    std::lock_guard lock(mutex_);
    return counters_;
}

bool LinkRunner::waitForState(LinkState wanted, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return state_.load() == wanted; });
}

void LinkRunner::changeState(LinkState state, const std::string& error, LinkFailure failure) {
    {
        std::lock_guard lock(mutex_);
        if (!error.empty()) lastError_ = error;
        if (!error.empty() || state == LinkState::Open) lastFailure_ = failure;
        if (state == LinkState::Lost && state_.load() == LinkState::Open) ++counters_.losses;
        if (state == LinkState::Open) ++counters_.connects;
        state_ = state;
    }
    changed_.notify_all();
    if (onState_) onState_(state, error);
}

void LinkRunner::sleepFor(std::chrono::milliseconds duration) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, duration, [&] { return stopRequested_.load(); });
}

void LinkRunner::deliver(std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) return;
    if (stats_) stats_->addBytesIn(bytes.size());
    {
        std::lock_guard lock(mutex_);
        counters_.bytesIn += bytes.size();
        if (!onBytes_) counters_.inboundDropped += inbound_.pushDroppingOldest(bytes);
    }
    if (onBytes_) onBytes_(bytes);
}

bool LinkRunner::connect(std::string& error, std::vector<std::uint8_t>& firstBytes) {
    if (!link_->open()) {
        error = link_->lastError();
        return false;
    }
    if (options_.autoBaud && link_->supportsBaud() && options_.validatorFactory) {
        auto validator = options_.validatorFactory();
        const BaudProbeResult probe = probeBaud(*link_, *validator, options_.probe, lockedBaud_,
                                                [this] { return stopRequested_.load(); });
        if (!probe.locked()) {
            link_->close();
            error = link_->describe() + ": " + probe.error;
            return false;
        }
        lockedBaud_ = probe.baud;
        firstBytes = probe.bytes;
    }
    {
        std::lock_guard lock(mutex_);
        counters_.baud = link_->baud();
    }
    if (stats_) stats_->resetSequences();
    return true;
}

void LinkRunner::flushOutbound() {
    std::array<std::uint8_t, 4096> chunk{};
    for (;;) {
        std::size_t n = 0;
        {
            std::lock_guard lock(mutex_);
            n = outbound_.peek(chunk);
        }
        if (n == 0) return;
        const auto written =
            link_->write(std::span(chunk.data(), n), std::chrono::milliseconds(50));
        if (written <= 0) return;  // failure is noticed (and handled) by the read path
        {
            std::lock_guard lock(mutex_);
            outbound_.drop(static_cast<std::size_t>(written));
            counters_.bytesOut += static_cast<std::uint64_t>(written);
        }
        if (stats_) stats_->addBytesOut(static_cast<std::size_t>(written));
    }
}

void LinkRunner::run() {
    io::nameThisThread("imu-link");
    changeState(LinkState::Connecting, {});
    bool everOpen = false;
    std::array<std::uint8_t, 16384> buffer{};
    std::vector<std::uint8_t> probed;
    while (!stopRequested_) {
        std::string error;
        probed.clear();
        if (!connect(error, probed)) {
            changeState(everOpen ? LinkState::Lost : LinkState::Connecting, error,
                        link_->failure());
            sleepFor(options_.reconnectInterval);
            continue;
        }
        everOpen = true;
        // Open is reported before any byte of the new connection (the probe's included), so a
        // consumer restarts its parser there.
        changeState(LinkState::Open, {});
        deliver(probed);
        while (!stopRequested_) {
            flushOutbound();
            const auto n = link_->read(buffer, options_.readTimeout);
            if (n < 0) break;
            deliver(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
        }
        if (stopRequested_) break;
        link_->close();  // already closed by the failing call; make sure
        changeState(LinkState::Lost, link_->lastError(), link_->failure());
        sleepFor(options_.reconnectInterval);
    }
    link_->close();
    changeState(LinkState::Closed, {});
}

}  // namespace imu::link
