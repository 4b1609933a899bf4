#pragma once
// A bounded FIFO of bytes (ring buffer, capacity fixed at construction). Not thread-safe: the
// owner locks around it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace imu::link {

class ByteQueue {
  public:
    explicit ByteQueue(std::size_t capacity) : buffer_(capacity) {}

    std::size_t capacity() const { return buffer_.size(); }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

    // Appends all of `data`, dropping the oldest bytes to make room. Returns the bytes dropped.
    std::size_t pushDroppingOldest(std::span<const std::uint8_t> data);
    // Appends `data` only if it fits whole; false (nothing appended) otherwise.
    bool tryPush(std::span<const std::uint8_t> data);
    // Copies up to out.size() bytes from the front without removing them; returns the count.
    std::size_t peek(std::span<std::uint8_t> out) const;
    void drop(std::size_t n);
    // Removes up to `max` bytes from the front and appends them to `out`; returns the count.
    std::size_t popInto(std::vector<std::uint8_t>& out, std::size_t max);
    void clear() { head_ = size_ = 0; }

  private:
    void append(std::span<const std::uint8_t> data);

    std::vector<std::uint8_t> buffer_;
    std::size_t head_{0};
    std::size_t size_{0};
};

}  // namespace imu::link
