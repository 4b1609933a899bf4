#pragma once
// A Link whose input comes from a .tlog, paced by log time: the records are delivered when the
// replay clock (log time, running at `speed` times wall time) passes their timestamps. Controls
// (play, pause, seek, speed) and the log time may be used from any thread, e.g. a GUI's, while
// the link's own thread reads. Writes are accepted and discarded (counted as bytesOut).
// At the end of the log the link stays open and read() returns 0; atEnd() tells.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "link/link.hpp"
#include "log/tlog_reader.hpp"

namespace imu::link {

class ReplayLink : public Link {
  public:
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 10.0;
    static constexpr double kAsFastAsPossible = 0.0;  // setSpeed(0): no pacing

    // Opens `path` on open(); the file is indexed then.
    explicit ReplayLink(std::string path);
    // Replays an already opened log.
    explicit ReplayLink(std::shared_ptr<const log::TlogFile> file);

    bool open() override;
    void close() override;
    std::ptrdiff_t read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
    std::ptrdiff_t write(std::span<const std::uint8_t> data,
                         std::chrono::milliseconds timeout) override;
    std::string describe() const override;

    void play();
    void pause();
    bool playing() const;
    // Seconds of log time from the first record; clamped to the log.
    void seek(double logSeconds);
    // 0.1..10 (clamped), or kAsFastAsPossible.
    void setSpeed(double speed);
    double speed() const;

    // Log time of the replay clock, seconds from the first record.
    double logTime() const;
    // Absolute log time, us since the Unix epoch (0 before open()).
    std::uint64_t logTimeUs() const;
    double durationS() const;
    bool atEnd() const;
    std::uint64_t recordsDelivered() const;
    std::shared_ptr<const log::TlogFile> file() const;

  private:
    using Clock = std::chrono::steady_clock;
    std::uint64_t clockUsLocked(Clock::time_point now) const;
    void rebaseLocked(Clock::time_point now);

    std::string path_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::shared_ptr<const log::TlogFile> file_;
    bool playing_ = true;
    double speed_ = 1.0;
    std::uint64_t anchorLogUs_ = 0;  // log time at anchorWall_
    Clock::time_point anchorWall_{};
    std::size_t next_ = 0;        // next record to deliver
    std::size_t nextOffset_ = 0;  // bytes of it already delivered
    std::uint64_t lastDeliveredUs_ = 0;
    std::uint64_t delivered_ = 0;
    std::uint64_t generation_ = 0;  // bumped by every control change
};

}  // namespace imu::link
