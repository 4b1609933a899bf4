#include "log/tlog_recorder.hpp"

namespace imu::log {

void TlogRecorder::record(Direction& d, std::span<const std::uint8_t> bytes, std::uint64_t nowUs) {
    std::lock_guard lock(d.mutex);
    d.bytes += bytes.size();
    d.parser.feed(bytes, [&](const mavlink::Frame& f) {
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
}

TlogRecorderCounts TlogRecorder::counts() const {
    TlogRecorderCounts c;
    {
        std::lock_guard lock(in_.mutex);
        c.framesReceived = in_.frames;
        c.bytesReceived = in_.bytes;
    }
    std::lock_guard lock(out_.mutex);
    c.framesSent = out_.frames;
    c.bytesSent = out_.bytes;
    return c;
}

}  // namespace imu::log
