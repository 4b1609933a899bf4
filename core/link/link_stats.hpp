#pragma once
// Link health over a sliding window: bytes/s in and out, frames/s per message id, checksum
// errors, loss from sequence gaps, time since the last HEARTBEAT. Fed by the LinkRunner (bytes)
// and by the protocol parser (frames, checksum errors); read by the user interface. Thread-safe.
//
// The window is split into buckets (default 2 s in 20 buckets of 100 ms); rates are the sums over
// the window divided by the time covered (the window, or less right after the start).
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

namespace imu::link {

struct LinkStatsSnapshot {
    double bytesInPerSecond{0};
    double bytesOutPerSecond{0};
    double framesPerSecond{0};
    std::map<std::uint32_t, double> framesPerSecondById;
    double checksumErrorsPerSecond{0};
    double lossPercent{0};  // lost / (lost + received) over the window, from sequence gaps
    std::optional<double> heartbeatAgeSeconds;  // empty: no HEARTBEAT seen yet
    // Totals since the start (or reset()).
    std::uint64_t bytesIn{0};
    std::uint64_t bytesOut{0};
    std::uint64_t frames{0};
    std::uint64_t checksumErrors{0};
    std::uint64_t framesLost{0};       // protocol/sequence.hpp: missing sequence numbers
    std::uint64_t framesDuplicate{0};  // a repeated sequence number (not counted as lost)
};

class LinkStats {
  public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::uint32_t kHeartbeatId = 0;

    explicit LinkStats(Clock::duration window = std::chrono::seconds(2), int buckets = 20,
                       Clock::time_point start = Clock::now());

    void addBytesIn(std::size_t n, Clock::time_point now = Clock::now());
    void addBytesOut(std::size_t n, Clock::time_point now = Clock::now());
    // One frame with a good checksum. Sequence gaps are tracked per (system, component).
    void addFrame(std::uint8_t systemId, std::uint8_t componentId, std::uint32_t messageId,
                  std::uint8_t sequence, Clock::time_point now = Clock::now());
    void addChecksumError(Clock::time_point now = Clock::now());
    // Forget sequence history (e.g. after a reconnect, so a device restart is not counted as loss).
    void resetSequences();
    void reset(Clock::time_point now = Clock::now());

    LinkStatsSnapshot snapshot(Clock::time_point now = Clock::now()) const;

  private:
    struct Bucket {
        std::int64_t index{-1};  // absolute bucket number since start_
        std::uint64_t bytesIn{0}, bytesOut{0}, frames{0}, checksumErrors{0}, lost{0};
        std::map<std::uint32_t, std::uint64_t> framesById;
    };
    Bucket& bucketAt(Clock::time_point now);
    std::int64_t indexOf(Clock::time_point now) const;

    mutable std::mutex mutex_;
    Clock::duration bucketLength_;
    Clock::time_point start_;
    std::vector<Bucket> buckets_;
    std::map<std::uint16_t, std::uint8_t> lastSequence_;  // key: system << 8 | component
    std::optional<Clock::time_point> lastHeartbeat_;
    LinkStatsSnapshot totals_;
};

}  // namespace imu::link
