#include "link/lossy_link.hpp"

#include <algorithm>
#include <cstdio>

namespace imu::link {

namespace {
constexpr std::uint8_t kMagicV1 = 0xFE;
constexpr std::uint8_t kMagicV2 = 0xFD;
constexpr std::uint8_t kSignedFlag = 0x01;

// Length of the frame starting at bytes[0], or 0 while its header is incomplete.
std::size_t frameLength(const std::vector<std::uint8_t>& bytes) {
    if (bytes[0] == kMagicV1) return bytes.size() >= 2 ? std::size_t(8) + bytes[1] : 0;
    if (bytes.size() < 3) return 0;
    return std::size_t(12) + bytes[1] + ((bytes[2] & kSignedFlag) ? 13 : 0);
}
}  // namespace

void FrameDropper::feed(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& out) {
    pending_.insert(pending_.end(), bytes.begin(), bytes.end());
    std::bernoulli_distribution drop(dropProbability_);
    std::size_t at = 0;
    while (at < pending_.size()) {
        const std::uint8_t b = pending_[at];
        if (b != kMagicV1 && b != kMagicV2) {
            out.push_back(b);
            ++at;
            continue;
        }
        std::vector<std::uint8_t> head(
            pending_.begin() + std::ptrdiff_t(at),
            pending_.begin() + std::ptrdiff_t(std::min(at + 3, pending_.size())));
        const std::size_t len = frameLength(head);
        if (len == 0 || at + len > pending_.size()) break;  // wait for the rest
        ++seen_;
        if (drop(rng_)) {
            ++dropped_;
        } else {
            out.insert(out.end(), pending_.begin() + std::ptrdiff_t(at),
                       pending_.begin() + std::ptrdiff_t(at + len));
        }
        at += len;
    }
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(at));
}

LossyLink::LossyLink(std::unique_ptr<Link> inner, double dropPercent, std::uint32_t seed)
    : inner_(std::move(inner)),
      dropPercent_(dropPercent),
      in_(dropPercent / 100, seed),
      out_(dropPercent / 100, seed * 2654435761u + 1) {}

bool LossyLink::open() {
    const bool ok = inner_->open();
    setState(inner_->state());
    if (!ok) setError(inner_->lastError());
    return ok;
}

void LossyLink::close() {
    inner_->close();
    setState(inner_->state());
}

std::ptrdiff_t LossyLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    if (readReady_.empty()) {
        readScratch_.resize(std::max<std::size_t>(buffer.size(), 256));
        const std::ptrdiff_t n = inner_->read(readScratch_, timeout);
        setState(inner_->state());
        if (n < 0) {
            setError(inner_->lastError());
            return n;
        }
        in_.feed(std::span(readScratch_.data(), std::size_t(n)), readReady_);
    }
    const std::size_t n = std::min(buffer.size(), readReady_.size());
    std::copy_n(readReady_.begin(), n, buffer.begin());
    readReady_.erase(readReady_.begin(), readReady_.begin() + std::ptrdiff_t(n));
    countIn(n);
    return std::ptrdiff_t(n);
}

std::ptrdiff_t LossyLink::write(std::span<const std::uint8_t> data,
                                std::chrono::milliseconds timeout) {
    out_.feed(data, writeReady_);
    while (!writeReady_.empty()) {
        const std::ptrdiff_t n = inner_->write(writeReady_, timeout);
        setState(inner_->state());
        if (n < 0) {
            setError(inner_->lastError());
            writeReady_.clear();
            return n;
        }
        if (n == 0) break;  // the rest goes with the next write
        writeReady_.erase(writeReady_.begin(), writeReady_.begin() + n);
    }
    countOut(data.size());
    return std::ptrdiff_t(data.size());
}

std::string LossyLink::describe() const {
    char buf[48];
    std::snprintf(buf, sizeof buf, " losing %g %% of frames", dropPercent_);
    return inner_->describe() + buf;
}

}  // namespace imu::link
