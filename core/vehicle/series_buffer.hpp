#pragma once
// A bounded, time-indexed ring buffer of (t, value) samples: the data store the plots read from.
// Times are expected to be non-decreasing; a sample older than the newest is dropped and counted.
#include <cstddef>
#include <vector>

namespace imu::vehicle {

struct SeriesPoint {
    double t = 0;
    double value = 0;
};

class SeriesBuffer {
  public:
    explicit SeriesBuffer(std::size_t capacity);

    void append(double t, double value);
    void clear();

    std::size_t size() const { return size_; }
    std::size_t capacity() const { return data_.size(); }
    unsigned long droppedOutOfOrder() const { return droppedOutOfOrder_; }
    // i = 0 is the oldest sample kept.
    const SeriesPoint& at(std::size_t i) const {
        const std::size_t k = head_ + i;  // < 2 * capacity for i < size(): no division needed
        return data_[k < data_.size() ? k : k - data_.size()];
    }
    bool empty() const { return size_ == 0; }
    double newestTime() const { return empty() ? 0 : at(size_ - 1).t; }

    // Index of the first sample with t >= time (size() when none).
    std::size_t lowerBound(double time) const;
    // Index of the first sample with t > time (size() when none).
    std::size_t upperBound(double time) const;

    // Appends the samples with t in [t0, t1] to out. When there are more than maxPoints, buckets
    // of consecutive samples are reduced to their min and max (in time order), so spikes survive.
    void copyWindow(double t0, double t1, std::size_t maxPoints,
                    std::vector<SeriesPoint>& out) const;

  private:
    std::vector<SeriesPoint> data_;
    std::size_t head_ = 0;  // index of the oldest sample
    std::size_t size_ = 0;
    unsigned long droppedOutOfOrder_ = 0;
};

}  // namespace imu::vehicle
