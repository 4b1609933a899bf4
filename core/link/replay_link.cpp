#include "link/replay_link.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace imu::link {

ReplayLink::ReplayLink(std::string path) : path_(std::move(path)) {}

ReplayLink::ReplayLink(std::shared_ptr<const log::TlogFile> file) : file_(std::move(file)) {
    if (file_) path_ = file_->path();
}

bool ReplayLink::open() {
    std::unique_lock lock(mutex_);
    if (!file_) {
        std::string error;
        lock.unlock();
        auto file = log::TlogFile::open(path_, error);
        lock.lock();
        if (!file) {
            setError(error);
            setState(LinkState::Closed);
            return false;
        }
        file_ = std::move(file);
    }
    next_ = 0;
    nextOffset_ = 0;
    anchorLogUs_ = file_->startUs();
    lastDeliveredUs_ = anchorLogUs_;
    anchorWall_ = Clock::now();
    ++generation_;
    setState(LinkState::Open);
    return true;
}

void ReplayLink::close() {
    std::lock_guard lock(mutex_);
    ++generation_;
    setState(LinkState::Closed);
    changed_.notify_all();
}

std::uint64_t ReplayLink::clockUsLocked(Clock::time_point now) const {
    if (!file_) return 0;
    if (speed_ == kAsFastAsPossible) return lastDeliveredUs_;
    if (!playing_) return anchorLogUs_;
    const double elapsedUs =
        std::chrono::duration<double, std::micro>(now - anchorWall_).count() * speed_;
    return anchorLogUs_ + static_cast<std::uint64_t>(std::max(0.0, elapsedUs));
}

void ReplayLink::rebaseLocked(Clock::time_point now) {
    anchorLogUs_ = clockUsLocked(now);
    anchorWall_ = now;
}

std::ptrdiff_t ReplayLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (state() != LinkState::Open || !file_) return -1;
    const auto deadline = Clock::now() + timeout;
    for (;;) {
        const auto now = Clock::now();
        const std::uint64_t clockUs = clockUsLocked(now);
        const bool unpaced = speed_ == kAsFastAsPossible && playing_;
        std::size_t copied = 0;
        while (next_ < file_->size() && copied < buffer.size()) {
            const auto rec = file_->record(next_);
            if (!unpaced && rec.timeUs > clockUs) break;
            const std::size_t n = std::min(rec.frame.size() - nextOffset_, buffer.size() - copied);
            std::memcpy(buffer.data() + copied, rec.frame.data() + nextOffset_, n);
            copied += n;
            nextOffset_ += n;
            if (nextOffset_ == rec.frame.size()) {
                nextOffset_ = 0;
                ++next_;
                ++delivered_;
                lastDeliveredUs_ = std::max(lastDeliveredUs_, rec.timeUs);
            }
        }
        if (copied > 0) {
            countIn(copied);
            return static_cast<std::ptrdiff_t>(copied);
        }
        if (now >= deadline) return 0;
        // Sleep until the next record is due, the timeout, or a control change.
        auto wakeAt = deadline;
        if (playing_ && next_ < file_->size() && speed_ > 0) {
            const double waitUs = double(file_->timeUs(next_) - clockUs) / speed_;
            wakeAt = std::min(
                wakeAt, now + std::chrono::microseconds(static_cast<std::int64_t>(waitUs) + 1));
        }
        const std::uint64_t generation = generation_;
        changed_.wait_until(lock, wakeAt, [&] { return generation_ != generation; });
        if (state() != LinkState::Open) return -1;
    }
}

std::ptrdiff_t ReplayLink::write(std::span<const std::uint8_t> data, std::chrono::milliseconds) {
    if (state() != LinkState::Open) return -1;
    countOut(data.size());
    return static_cast<std::ptrdiff_t>(data.size());
}

std::string ReplayLink::describe() const {
    return "replay " + path_;
}

void ReplayLink::play() {
    std::lock_guard lock(mutex_);
    if (playing_) return;
    anchorWall_ = Clock::now();
    playing_ = true;
    ++generation_;
    changed_.notify_all();
}

void ReplayLink::pause() {
    std::lock_guard lock(mutex_);
    if (!playing_) return;
    rebaseLocked(Clock::now());
    playing_ = false;
    ++generation_;
    changed_.notify_all();
}

bool ReplayLink::playing() const {
    std::lock_guard lock(mutex_);
    return playing_;
}

void ReplayLink::seek(double logSeconds) {
    std::lock_guard lock(mutex_);
    if (!file_) return;
    const double clamped = std::clamp(logSeconds, 0.0, file_->durationS());
    const std::uint64_t target = file_->startUs() + static_cast<std::uint64_t>(clamped * 1e6);
    next_ = file_->lowerBound(target);
    nextOffset_ = 0;
    anchorLogUs_ = target;
    lastDeliveredUs_ = target;
    anchorWall_ = Clock::now();
    ++generation_;
    changed_.notify_all();
}

void ReplayLink::setSpeed(double speed) {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    rebaseLocked(now);
    if (speed_ == kAsFastAsPossible) anchorLogUs_ = lastDeliveredUs_;
    speed_ = (speed == kAsFastAsPossible || !std::isfinite(speed))
                 ? kAsFastAsPossible
                 : std::clamp(speed, kMinSpeed, kMaxSpeed);
    ++generation_;
    changed_.notify_all();
}

double ReplayLink::speed() const {
    std::lock_guard lock(mutex_);
    return speed_;
}

std::uint64_t ReplayLink::logTimeUs() const {
    std::lock_guard lock(mutex_);
    if (!file_) return 0;
    return std::min(clockUsLocked(Clock::now()), std::max(file_->endUs(), file_->startUs()));
}

double ReplayLink::logTime() const {
    const std::uint64_t us = logTimeUs();
    std::lock_guard lock(mutex_);
    return file_ && us >= file_->startUs() ? double(us - file_->startUs()) * 1e-6 : 0.0;
}

double ReplayLink::durationS() const {
    std::lock_guard lock(mutex_);
    return file_ ? file_->durationS() : 0.0;
}

bool ReplayLink::atEnd() const {
    std::lock_guard lock(mutex_);
    return file_ && next_ >= file_->size();
}

std::uint64_t ReplayLink::recordsDelivered() const {
    std::lock_guard lock(mutex_);
    return delivered_;
}

std::shared_ptr<const log::TlogFile> ReplayLink::file() const {
    std::lock_guard lock(mutex_);
    return file_;
}

}  // namespace imu::link
