#include "log/tlog_recorder.hpp"

namespace imu::log {

void TlogRecorder::record(Direction& d, std::span<const std::uint8_t> bytes, std::uint64_t nowUs) {
    std::lock_guard lock(d.mutex);
    d.bytes += bytes.size();
    d.parser.feed(bytes, [&](const mavlink::Frame& f) {
        const std::uint64_t discarded = d.parser.stats().bytesDiscarded;
        const bool adjacent = d.afterFrame && discarded == d.discardedAtFrame;
        d.discardedAtFrame = discarded;
        d.afterFrame = f.verified() || adjacent;
        if (!d.afterFrame) {
            ++d.unknownSkipped;
            return;
        }
        writer_.write(nowUs, f.bytes());
        ++d.frames;
    });
}

void TlogRecorder::received(std::span<const std::uint8_t> bytes, std::uint64_t nowUs) {
    record(in_, bytes, nowUs);
}

void TlogRecorder::sent(std::span<const std::uint8_t> bytes, std::uint64_t nowUs) {
    record(out_, bytes, nowUs);
}

void TlogRecorder::newConnection() {
    std::lock_guard lock(in_.mutex);
    in_.parser.restart();
    in_.afterFrame = false;
}

TlogRecorderCounts TlogRecorder::counts() const {
    TlogRecorderCounts c;
    {
        std::lock_guard lock(in_.mutex);
        c.framesReceived = in_.frames;
        c.bytesReceived = in_.bytes;
        c.unknownSkipped = in_.unknownSkipped;
    }
    std::lock_guard lock(out_.mutex);
    c.framesSent = out_.frames;
    c.bytesSent = out_.bytes;
    c.unknownSkipped += out_.unknownSkipped;
    return c;
}

}  // namespace imu::log
