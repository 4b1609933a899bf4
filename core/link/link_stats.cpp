#include "link/link_stats.hpp"

#include "protocol/sequence.hpp"

#include <algorithm>

namespace imu::link {

LinkStats::LinkStats(Clock::duration window, int buckets, Clock::time_point start)
    : bucketLength_(window / std::max(buckets, 1)),
      start_(start),
      buckets_(static_cast<std::size_t>(std::max(buckets, 1))) {}

std::int64_t LinkStats::indexOf(Clock::time_point now) const {
    if (now < start_) return 0;
    return static_cast<std::int64_t>((now - start_) / bucketLength_);
}

LinkStats::Bucket& LinkStats::bucketAt(Clock::time_point now) {
    const std::int64_t index = indexOf(now);
    Bucket& bucket = buckets_[static_cast<std::size_t>(index) % buckets_.size()];
    if (bucket.index != index) {
        bucket = Bucket{};
        bucket.index = index;
    }
    return bucket;
}

void LinkStats::addBytesIn(std::size_t n, Clock::time_point now) {
    std::lock_guard lock(mutex_);
    bucketAt(now).bytesIn += n;
    totals_.bytesIn += n;
}

void LinkStats::addBytesOut(std::size_t n, Clock::time_point now) {
    std::lock_guard lock(mutex_);
    bucketAt(now).bytesOut += n;
    totals_.bytesOut += n;
}

void LinkStats::addFrame(std::uint8_t systemId, std::uint8_t componentId, std::uint32_t messageId,
                         std::uint8_t sequence, Clock::time_point now) {
    std::lock_guard lock(mutex_);
    Bucket& bucket = bucketAt(now);
    ++bucket.frames;
    ++bucket.framesById[messageId];
    ++totals_.frames;
    const auto key = static_cast<std::uint16_t>(systemId << 8 | componentId);
    if (const auto it = lastSequence_.find(key); it != lastSequence_.end()) {
        const mavlink::SequenceStep step = mavlink::sequenceStep(it->second, sequence);
        bucket.lost += step.lost;
        totals_.framesLost += step.lost;
        if (step.duplicate) ++totals_.framesDuplicate;
    }
    lastSequence_[key] = sequence;
    if (messageId == kHeartbeatId) lastHeartbeat_ = now;
}

void LinkStats::addChecksumError(Clock::time_point now) {
    std::lock_guard lock(mutex_);
    ++bucketAt(now).checksumErrors;
    ++totals_.checksumErrors;
}

void LinkStats::resetSequences() {
    std::lock_guard lock(mutex_);
    lastSequence_.clear();
}

void LinkStats::reset(Clock::time_point now) {
    std::lock_guard lock(mutex_);
    start_ = now;
    std::fill(buckets_.begin(), buckets_.end(), Bucket{});
    lastSequence_.clear();
    lastHeartbeat_.reset();
    totals_ = {};
}

LinkStatsSnapshot LinkStats::snapshot(Clock::time_point now) const {
    std::lock_guard lock(mutex_);
    LinkStatsSnapshot s = totals_;
    const std::int64_t newest = indexOf(now);
    const std::int64_t count = static_cast<std::int64_t>(buckets_.size());
    std::uint64_t bytesIn = 0, bytesOut = 0, frames = 0, errors = 0, lost = 0;
    std::map<std::uint32_t, std::uint64_t> byId;
    for (const Bucket& b : buckets_) {
        if (b.index < 0 || b.index > newest || b.index <= newest - count) continue;
        bytesIn += b.bytesIn;
        bytesOut += b.bytesOut;
        frames += b.frames;
        errors += b.checksumErrors;
        lost += b.lost;
        for (const auto& [id, n] : b.framesById) byId[id] += n;
    }
    // Time covered: from the start of the oldest bucket in the window (or the start, if later)
    // to now, the newest bucket counting only as far as it has run; at least one bucket, so the
    // first events do not read as enormous rates.
    const auto oldestStart = start_ + bucketLength_ * std::max<std::int64_t>(newest - count + 1, 0);
    const auto covered = std::max(now - oldestStart, bucketLength_);
    const double seconds = std::chrono::duration<double>(covered).count();
    s.bytesInPerSecond = double(bytesIn) / seconds;
    s.bytesOutPerSecond = double(bytesOut) / seconds;
    s.framesPerSecond = double(frames) / seconds;
    s.checksumErrorsPerSecond = double(errors) / seconds;
    for (const auto& [id, n] : byId) s.framesPerSecondById[id] = double(n) / seconds;
    s.lossPercent = frames + lost > 0 ? 100.0 * double(lost) / double(frames + lost) : 0.0;
    if (lastHeartbeat_) {
        s.heartbeatAgeSeconds = std::chrono::duration<double>(now - *lastHeartbeat_).count();
    }
    return s;
}

}  // namespace imu::link
