#pragma once
// The link layer's view of MAVLink: a FrameValidator for the baud probe, and a tap that parses
// the received bytes to feed LinkStats (frames per id, sequence loss, checksum errors, heartbeat
// age) while handing each frame on.
#include <functional>
#include <memory>

#include "link/frame_validator.hpp"
#include "link/link_stats.hpp"
#include "protocol/parser.hpp"

namespace imu::link {

// Counts frames of known message ids whose checksum is correct (unknown ids cannot be verified
// and do not count).
class MavlinkFrameValidator final : public FrameValidator {
  public:
    void reset() override { parser_ = mavlink::Parser(); }
    std::size_t feed(std::span<const std::uint8_t> bytes) override;

  private:
    mavlink::Parser parser_;
};

FrameValidatorFactory mavlinkValidatorFactory();

class MavlinkStatsTap {
  public:
    using FrameCallback = std::function<void(const mavlink::Frame&)>;
    explicit MavlinkStatsTap(LinkStats& stats) : stats_(stats) {}

    // Parses `bytes`; verified frames go to the stats and to `onFrame` (if given).
    void feed(std::span<const std::uint8_t> bytes, const FrameCallback& onFrame = {},
              LinkStats::Clock::time_point now = LinkStats::Clock::now());
    const mavlink::ParserStats& parserStats() const { return parser_.stats(); }

  private:
    LinkStats& stats_;
    mavlink::Parser parser_;
    std::uint32_t checksumErrorsSeen_{0};
};

}  // namespace imu::link
