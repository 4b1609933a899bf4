#pragma once
// Every sample of one message type, for readers that must not miss any (the calibration wizard,
// the host EKF), while the display only polls the latest state. A bounded ring: the source thread
// pushes, each reader keeps its own cursor and takes what arrived since; a reader that fell
// further behind than the ring holds is told how many samples it lost.
#include <cstdint>
#include <mutex>
#include <vector>

namespace imu::vehicle {

template <typename Sample>
class SampleTap {
  public:
    explicit SampleTap(std::size_t capacity = 4096) : ring_(capacity ? capacity : 1) {}

    void push(const Sample& s) {
        std::lock_guard lock(mutex_);
        ring_[next_ % ring_.size()] = s;
        ++next_;
    }

    // Appends the samples after `cursor` to `out` and moves the cursor to the newest. Returns the
    // number of samples that were overwritten before this reader got them.
    std::uint64_t readSince(std::uint64_t& cursor, std::vector<Sample>& out) const {
        std::lock_guard lock(mutex_);
        const std::uint64_t oldest = next_ > ring_.size() ? next_ - ring_.size() : 0;
        std::uint64_t lost = 0;
        if (cursor < oldest) {
            lost = oldest - cursor;
            cursor = oldest;
        }
        for (; cursor < next_; ++cursor) out.push_back(ring_[cursor % ring_.size()]);
        return lost;
    }

    // A cursor that starts at the newest sample: the reader only gets what arrives from now on.
    std::uint64_t cursorAtEnd() const {
        std::lock_guard lock(mutex_);
        return next_;
    }

    std::uint64_t pushed() const {
        std::lock_guard lock(mutex_);
        return next_;
    }

    std::size_t capacity() const { return ring_.size(); }

  private:
    mutable std::mutex mutex_;
    std::vector<Sample> ring_;
    std::uint64_t next_ = 0;
};

}  // namespace imu::vehicle
