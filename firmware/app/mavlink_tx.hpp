#pragma once
// MAVLink output on a UART that is never asked to take more than it has room for. Stream frames
// (telemetry) are dropped and counted when the UART is full; reply frames (PARAM_VALUE,
// COMMAND_ACK, STATUSTEXT) wait in a small queue and go out before any further stream frame.
// Sequence numbers are used only by frames that are actually queued to the UART or the reply
// queue, so a receiver's gap count means real loss on the wire.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/uart.hpp"
#include "protocol/encoder.hpp"

namespace imu::fw::app {

enum class Priority : uint8_t { Stream, Reply };

struct TxCounters {
    uint32_t framesSent{0};
    uint32_t streamDropped{0};  // no room in the UART
    uint32_t replyDropped{0};   // reply queue full
    uint32_t replyDeferred{0};  // replies that had to wait
    uint64_t bytesSent{0};
};

class MavlinkTx {
  public:
    static constexpr size_t kReplyQueueFrames = 8;
    static constexpr size_t kReplyFrameBytes = 72;  // our largest reply (STATUSTEXT) is 66

    MavlinkTx(hal::Uart& uart, uint8_t sysid, uint8_t compid)
        : uart_(uart), sysid_(sysid), compid_(compid) {}

    template <typename M>
    bool send(const M& msg, Priority priority) {
        std::array<uint8_t, mavlink::kMaxFrameLength> frame{};
        const size_t n =
            mavlink::encodeFrame(msg, mavlink::FrameHeader{seq_, sysid_, compid_}, frame);
        if (n == 0) return false;
        if (priority == Priority::Stream) {
            if (!queueEmpty() || uart_.writeSpace() < n) {
                ++counters_.streamDropped;
                return false;
            }
            write(frame.data(), n);
            return true;
        }
        if (queueEmpty() && uart_.writeSpace() >= n) {
            write(frame.data(), n);
            return true;
        }
        if (n > kReplyFrameBytes || queued_ == kReplyQueueFrames) {
            ++counters_.replyDropped;
            return false;
        }
        Slot& slot = queue_[(head_ + queued_) % kReplyQueueFrames];
        for (size_t i = 0; i < n; ++i) slot.bytes[i] = frame[i];
        slot.length = static_cast<uint8_t>(n);
        ++queued_;
        ++seq_;
        ++counters_.replyDeferred;
        return true;
    }

    // Moves waiting replies to the UART as room allows (call every loop).
    void flush() {
        while (!queueEmpty()) {
            const Slot& slot = queue_[head_];
            if (uart_.writeSpace() < slot.length) return;
            uart_.write(slot.bytes, slot.length);
            ++counters_.framesSent;
            counters_.bytesSent += slot.length;
            head_ = (head_ + 1) % kReplyQueueFrames;
            --queued_;
        }
    }

    bool queueEmpty() const { return queued_ == 0; }
    size_t queued() const { return queued_; }
    // Room for one more reply right now (used to pace a parameter list).
    bool replyRoom(size_t bytes) const {
        return queueEmpty() ? uart_.writeSpace() >= bytes : queued_ < kReplyQueueFrames;
    }
    const TxCounters& counters() const { return counters_; }

  private:
    struct Slot {
        uint8_t bytes[kReplyFrameBytes];
        uint8_t length{0};
    };

    void write(const uint8_t* data, size_t n) {
        uart_.write(data, n);
        ++seq_;
        ++counters_.framesSent;
        counters_.bytesSent += n;
    }

    hal::Uart& uart_;
    uint8_t sysid_;
    uint8_t compid_;
    uint8_t seq_{0};
    std::array<Slot, kReplyQueueFrames> queue_{};
    size_t head_{0};
    size_t queued_{0};
    TxCounters counters_{};
};

}  // namespace imu::fw::app
