#pragma once
// Single-producer single-consumer byte ring for an interrupt and the main loop (one side each).
// Capacity is a power of two; the indices run freely and wrap.
#include <cstddef>
#include <cstdint>

namespace imu::fw::cortexm {

template <size_t N>
class ByteRing {
    static_assert((N & (N - 1)) == 0, "power of two");

  public:
    size_t size() const { return static_cast<uint32_t>(head_ - tail_); }
    size_t space() const { return N - size(); }
    bool empty() const { return head_ == tail_; }

    bool push(uint8_t b) {
        if (space() == 0) return false;
        data_[head_ % N] = b;
        __asm volatile("" ::: "memory");
        head_ = head_ + 1;
        return true;
    }
    size_t push(const uint8_t* p, size_t n) {
        size_t k = 0;
        while (k < n && push(p[k])) ++k;
        return k;
    }
    bool pop(uint8_t& b) {
        if (empty()) return false;
        b = data_[tail_ % N];
        __asm volatile("" ::: "memory");
        tail_ = tail_ + 1;
        return true;
    }
    size_t pop(uint8_t* out, size_t capacity) {
        size_t k = 0;
        while (k < capacity && pop(out[k])) ++k;
        return k;
    }

  private:
    uint8_t data_[N]{};
    volatile uint32_t head_{0};
    volatile uint32_t tail_{0};
};

}  // namespace imu::fw::cortexm
