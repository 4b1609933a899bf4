#include "link/byte_queue.hpp"

#include <algorithm>

namespace imu::link {

void ByteQueue::append(std::span<const std::uint8_t> data) {
    const std::size_t cap = buffer_.size();
    std::size_t tail = (head_ + size_) % cap;
    for (std::size_t done = 0; done < data.size();) {
        const std::size_t chunk = std::min(data.size() - done, cap - tail);
        std::copy_n(data.data() + done, chunk, buffer_.data() + tail);
        done += chunk;
        tail = (tail + chunk) % cap;
    }
    size_ += data.size();
}

std::size_t ByteQueue::pushDroppingOldest(std::span<const std::uint8_t> data) {
    const std::size_t cap = buffer_.size();
    if (cap == 0) return data.size();
    std::size_t dropped = 0;
    if (data.size() > cap) {
        dropped += data.size() - cap;
        data = data.last(cap);
    }
    if (size_ + data.size() > cap) {
        const std::size_t excess = size_ + data.size() - cap;
        drop(excess);
        dropped += excess;
    }
    append(data);
    return dropped;
}

bool ByteQueue::tryPush(std::span<const std::uint8_t> data) {
    if (size_ + data.size() > buffer_.size()) return false;
    if (!data.empty()) append(data);
    return true;
}

std::size_t ByteQueue::peek(std::span<std::uint8_t> out) const {
    const std::size_t n = std::min(out.size(), size_);
    const std::size_t cap = buffer_.size();
    for (std::size_t i = 0; i < n; ++i) out[i] = buffer_[(head_ + i) % cap];
    return n;
}

void ByteQueue::drop(std::size_t n) {
    n = std::min(n, size_);
    if (n == 0) return;
    head_ = (head_ + n) % buffer_.size();
    size_ -= n;
}

std::size_t ByteQueue::popInto(std::vector<std::uint8_t>& out, std::size_t max) {
    const std::size_t n = std::min(max, size_);
    const std::size_t start = out.size();
    out.resize(start + n);
    peek(std::span(out).subspan(start, n));
    drop(n);
    return n;
}

}  // namespace imu::link
