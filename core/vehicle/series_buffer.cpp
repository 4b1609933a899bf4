#include "vehicle/series_buffer.hpp"

#include <algorithm>

namespace imu::vehicle {

SeriesBuffer::SeriesBuffer(std::size_t capacity) : data_(std::max<std::size_t>(capacity, 2)) {}

void SeriesBuffer::append(double t, double value) {
    if (size_ > 0 && t < newestTime()) {
        ++droppedOutOfOrder_;
        return;
    }
    if (size_ < data_.size()) {
        data_[(head_ + size_) % data_.size()] = {t, value};
        ++size_;
    } else {
        data_[head_] = {t, value};
        head_ = (head_ + 1) % data_.size();
    }
}

void SeriesBuffer::clear() {
    head_ = 0;
    size_ = 0;
}

std::size_t SeriesBuffer::lowerBound(double time) const {
    std::size_t lo = 0, hi = size_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (at(mid).t < time)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

std::size_t SeriesBuffer::upperBound(double time) const {
    std::size_t lo = 0, hi = size_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (at(mid).t <= time)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

void SeriesBuffer::copyWindow(double t0, double t1, std::size_t maxPoints,
                              std::vector<SeriesPoint>& out) const {
    const std::size_t first = lowerBound(t0);
    const std::size_t last = std::max(first, upperBound(t1));
    const std::size_t count = last - first;
    if (count == 0) return;
    out.reserve(out.size() + std::min(count, std::max<std::size_t>(maxPoints, 4) + 1));
    maxPoints = std::max<std::size_t>(maxPoints, 4);
    if (count <= maxPoints) {
        for (std::size_t i = first; i < last; ++i) out.push_back(at(i));
        return;
    }
    const std::size_t buckets = maxPoints / 2;
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t from = first + count * b / buckets;
        const std::size_t to = first + count * (b + 1) / buckets;
        if (from >= to) continue;
        std::size_t iMin = from, iMax = from;
        for (std::size_t i = from + 1; i < to; ++i) {
            if (at(i).value < at(iMin).value) iMin = i;
            if (at(i).value > at(iMax).value) iMax = i;
        }
        out.push_back(at(std::min(iMin, iMax)));
        if (iMin != iMax) out.push_back(at(std::max(iMin, iMax)));
    }
}

}  // namespace imu::vehicle
