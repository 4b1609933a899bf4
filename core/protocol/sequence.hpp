#pragma once
// What a MAVLink frame's sequence number says about the frames of the same (system, component)
// before it: one meaning for the parser's per-source statistics and the link's loss figure.
// Header-only, allocation-free (the firmware parses with it too).
//
// The sequence number counts 0..255 and wraps. With `previous` the last one seen, the frames
// missing in between are (current - previous - 1) mod 256. A repeated number (current ==
// previous, which that formula makes 255) is a duplicate: the same frame delivered twice (a
// radio retransmission, a frame forwarded by two routes), not 255 lost frames: QGroundControl
// counts no loss for it (it counts no backwards step as loss), where pymavlink's mavutil (the
// figure MAVProxy shows) adds (current - expected) mod 256 = 255, so that one duplicate on a
// quiet link reads as 99 % loss. Any other step, backwards too, is a gap of that many frames.
#include <cstdint>

namespace imu::mavlink {

struct SequenceStep {
    std::uint8_t lost = 0;   // frames missing between the previous one and this
    bool duplicate = false;  // the same number again
    bool gap() const { return lost != 0; }
};

constexpr SequenceStep sequenceStep(std::uint8_t previous, std::uint8_t current) {
    if (current == previous) return {0, true};
    return {static_cast<std::uint8_t>(current - previous - 1), false};
}

}  // namespace imu::mavlink
