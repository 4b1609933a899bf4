#pragma once
// Records a byte stream in both directions into a TlogWriter: each direction has its own
// parser, and every complete frame is written with the time it completed, in arrival order (the
// format has no direction field; MAVProxy does the same). A frame of a message id this build does
// not know (its checksum cannot be checked) is written only straight after a recorded frame of
// the same connection, as TlogFile accepts it: one that follows damaged bytes or starts a
// connection may be garbage that begins with a start byte, never a frame that was sent, and is
// counted instead. Thread-safe: the link thread may call received() while another thread calls
// sent().
#include <cstdint>
#include <mutex>
#include <span>

#include "log/tlog_writer.hpp"
#include "protocol/parser.hpp"

namespace imu::log {

struct TlogRecorderCounts {
    std::uint64_t framesReceived = 0;
    std::uint64_t framesSent = 0;
    std::uint64_t bytesReceived = 0;
    std::uint64_t bytesSent = 0;
    std::uint64_t unknownSkipped = 0;  // unknown-id frames not straight after a recorded frame
};

class TlogRecorder {
  public:
    explicit TlogRecorder(TlogWriter& writer) : writer_(writer) {}

    void received(std::span<const std::uint8_t> bytes, std::uint64_t nowUs = unixMicros());
    void sent(std::span<const std::uint8_t> bytes, std::uint64_t nowUs = unixMicros());
    // The link (re)connected: a partial frame received before is dropped, never joined to the
    // new stream's bytes.
    void newConnection();

    TlogRecorderCounts counts() const;

  private:
    struct Direction {
        mutable std::mutex mutex;
        mavlink::Parser parser;
        std::uint64_t frames = 0;
        std::uint64_t bytes = 0;
        std::uint64_t unknownSkipped = 0;
        bool afterFrame = false;             // the last parsed frame was recorded
        std::uint64_t discardedAtFrame = 0;  // the parser's discarded bytes at that frame
    };
    void record(Direction& d, std::span<const std::uint8_t> bytes, std::uint64_t nowUs);

    TlogWriter& writer_;
    Direction in_;
    Direction out_;
};

}  // namespace imu::log
