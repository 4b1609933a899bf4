#include "link/mavlink_monitor.hpp"

namespace imu::link {

std::size_t MavlinkFrameValidator::feed(std::span<const std::uint8_t> bytes) {
    std::size_t good = 0;
    parser_.feed(bytes, [&](const mavlink::Frame& frame) {
        if (frame.verified()) ++good;
    });
    return good;
}

FrameValidatorFactory mavlinkValidatorFactory() {
    return [] { return std::make_unique<MavlinkFrameValidator>(); };
}

void MavlinkStatsTap::feed(std::span<const std::uint8_t> bytes, const FrameCallback& onFrame,
                           LinkStats::Clock::time_point now) {
    parser_.feed(bytes, [&](const mavlink::Frame& frame) {
        if (!frame.verified()) return;
        stats_.addFrame(frame.sysid, frame.compid, frame.msgid, frame.seq, now);
        if (onFrame) onFrame(frame);
    });
    const std::uint32_t errors = parser_.stats().badChecksums;
    for (; checksumErrorsSeen_ < errors; ++checksumErrorsSeen_) stats_.addChecksumError(now);
}

}  // namespace imu::link
