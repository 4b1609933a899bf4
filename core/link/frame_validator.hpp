#pragma once
// What the baud probe needs from a protocol parser: feed bytes, learn how many complete frames
// with good checksums they finished. The MAVLink implementation lives next to the parser.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

namespace imu::link {

class FrameValidator {
  public:
    virtual ~FrameValidator() = default;
    // Forget any partial frame (called at each new baud rate).
    virtual void reset() = 0;
    // Number of valid frames completed by these bytes.
    virtual std::size_t feed(std::span<const std::uint8_t> bytes) = 0;
};

using FrameValidatorFactory = std::function<std::unique_ptr<FrameValidator>()>;

}  // namespace imu::link
