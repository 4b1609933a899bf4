#pragma once
// A link that loses whole MAVLink frames, for testing what runs over it (retries, restores,
// pause and resume): wraps any other link and drops each frame, in each direction, with the
// given probability. Seeded, so a test run repeats. Bytes between frames pass through; a frame
// split across reads or writes is held until it is complete. Spec: lossy:PCT[:SEED]:INNER, e.g.
// lossy:20:tcp:127.0.0.1:5760 or lossy:20:7:serial:/dev/ttyUSB0:921600.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "link/link.hpp"

namespace imu::link {

// Splits a byte stream into MAVLink v1/v2 frames; keeps or drops each whole frame.
class FrameDropper {
  public:
    FrameDropper(double dropProbability, std::uint32_t seed)
        : dropProbability_(dropProbability), rng_(seed) {}
    // Appends what survives of `bytes` (complete frames kept, bytes outside frames) to `out`.
    void feed(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out);
    std::uint64_t framesSeen() const { return seen_; }
    std::uint64_t framesDropped() const { return dropped_; }

  private:
    double dropProbability_;
    std::mt19937 rng_;
    std::vector<std::uint8_t> pending_;
    std::uint64_t seen_ = 0, dropped_ = 0;
};

class LossyLink : public Link {
  public:
    LossyLink(std::unique_ptr<Link> inner, double dropPercent, std::uint32_t seed);

    bool open() override;
    void close() override;
    std::ptrdiff_t read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
    std::ptrdiff_t write(std::span<const std::uint8_t> data,
                         std::chrono::milliseconds timeout) override;
    bool setBaud(int baud) override { return inner_->setBaud(baud); }
    int baud() const override { return inner_->baud(); }
    bool supportsBaud() const override { return inner_->supportsBaud(); }
    std::string describe() const override;

    std::uint64_t framesDroppedIn() const { return in_.framesDropped(); }
    std::uint64_t framesDroppedOut() const { return out_.framesDropped(); }

  private:
    std::unique_ptr<Link> inner_;
    double dropPercent_;
    FrameDropper in_, out_;
    std::vector<std::uint8_t> readScratch_, readReady_, writeReady_;
};

}  // namespace imu::link
