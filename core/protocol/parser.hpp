#pragma once
// Byte-at-a-time MAVLink parser (v2 and v1), allocation-free.
//
//   Parser parser;
//   for (std::uint8_t b : bytes)
//       if (const Frame* f = parser.feed(b))
//           if (auto att = f->as<msg::Attitude>()) use(*att);
//
// The returned frame stays valid until the next feed(). Resynchronisation: the bytes of the
// frame being assembled are kept, so when a candidate fails (unknown incompat flags, bad
// checksum) parsing restarts at the byte after its start byte and a real frame inside the
// false one is not lost.
//
// Unknown message ids: without CRC_EXTRA the checksum cannot be verified, so such a frame is
// passed through as FrameKind::UnknownMessage and counted in `unknownMessages`, never as a
// checksum error. Because it may just as well be garbage that happened to start with 0xFD or
// 0xFE, its bytes are scanned again after it is reported: a verified frame inside it is still
// found; further unknown frames and failed candidates inside it are not reported or counted.
// Unknown frames count towards the sequence statistics of a source only once that source has
// sent a verified frame.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/crc.hpp"
#include "protocol/frame.hpp"
#include "protocol/registry.hpp"
#include "protocol/sequence.hpp"

namespace imu::mavlink {

struct ParserStats {
    std::uint64_t bytesReceived = 0;
    std::uint64_t bytesInFrames = 0;   // bytes that belong to reported frames
    std::uint64_t bytesDiscarded = 0;  // bytes that belong to no reported frame
    std::uint32_t framesOk = 0;        // verified frames (v1 and v2)
    std::uint32_t framesV1 = 0;        // of which v1
    std::uint32_t framesSigned = 0;    // of which carried a signature (not checked)
    std::uint32_t unknownMessages = 0;
    std::uint32_t badChecksums = 0;
    std::uint32_t badHeaders = 0;       // unknown incompat flags
    std::uint32_t untrackedFrames = 0;  // source table full: no sequence statistics
};

// Sequence statistics of one (sysid, compid) source.
struct SourceStats {
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint8_t lastSeq = 0;
    std::uint32_t frames = 0;      // frames counted for this source
    std::uint32_t lost = 0;        // frames missing according to the sequence numbers
    std::uint32_t gaps = 0;        // number of sequence discontinuities
    std::uint32_t duplicates = 0;  // frames that repeated the previous sequence number
};

class Parser {
  public:
    static constexpr std::size_t kMaxSources = 16;

    // `table` must be sorted by id and outlive the parser.
    explicit Parser(MessageTable table = kMessageTable) : table_(table) {}

    const Frame* feed(std::uint8_t byte) {
        ++stats_.bytesReceived;
        append(byte);
        while (cursor_ < tail_) {
            const Step step = parseNext();
            if (step == Step::Complete) return &frame_;
        }
        return nullptr;
    }

    // Feeds every byte and calls onFrame(const Frame&) for each frame.
    template <typename OnFrame>
    void feed(std::span<const std::uint8_t> bytes, OnFrame&& onFrame) {
        for (std::uint8_t b : bytes) {
            if (const Frame* f = feed(b)) onFrame(*f);
        }
    }

    // A new byte stream begins (a reconnect, a device restart): the frame being assembled is
    // dropped (its bytes counted as discarded), so the old stream's tail never joins the new
    // stream's first bytes into a frame nobody sent, and the sequence history is forgotten.
    // The counters are kept.
    void restart() {
        stats_.bytesDiscarded += pendingBytes();
        head_ = cursor_ = tail_ = coveredEnd_ = 0;
        crc_ = kCrcInit;
        info_ = nullptr;
        sourceCount_ = 0;
    }

    const ParserStats& stats() const { return stats_; }
    std::span<const SourceStats> sources() const { return {sources_.data(), sourceCount_}; }
    const SourceStats* source(std::uint8_t sysid, std::uint8_t compid) const {
        for (std::size_t i = 0; i < sourceCount_; ++i) {
            if (sources_[i].sysid == sysid && sources_[i].compid == compid) return &sources_[i];
        }
        return nullptr;
    }
    std::uint64_t framesLost() const {
        std::uint64_t lost = 0;
        for (std::size_t i = 0; i < sourceCount_; ++i) lost += sources_[i].lost;
        return lost;
    }
    // Bytes held for a frame not yet complete (and not part of a reported frame), so that
    // bytesReceived == bytesInFrames + bytesDiscarded + pendingBytes() at all times.
    std::size_t pendingBytes() const { return tail_ - (coveredEnd_ > head_ ? coveredEnd_ : head_); }

  private:
    static constexpr std::size_t kWindow = 2 * kMaxFrameLength;
    enum class Step { NeedMore, Dropped, Complete };

    void append(std::uint8_t byte) {
        if (tail_ == kWindow) {
            const std::size_t n = tail_ - head_;
            for (std::size_t i = 0; i < n; ++i) window_[i] = window_[head_ + i];
            cursor_ -= head_;
            coveredEnd_ = coveredEnd_ > head_ ? coveredEnd_ - head_ : 0;
            head_ = 0;
            tail_ = n;
        }
        if (tail_ == kWindow) dropStart();  // cannot happen (a candidate is < 281 bytes)
        window_[tail_++] = byte;
    }

    bool inCoveredSpan() const { return head_ < coveredEnd_; }

    // Gives up the candidate at head_ and restarts parsing at the byte after its start.
    Step dropStart() {
        if (!inCoveredSpan()) ++stats_.bytesDiscarded;
        ++head_;
        cursor_ = head_;
        return Step::Dropped;
    }

    Step reject(std::uint32_t& counter) {
        if (!inCoveredSpan()) ++counter;
        return dropStart();
    }

    Step parseNext() {
        const std::size_t n = cursor_ - head_ + 1;  // candidate length including this byte
        const std::uint8_t byte = window_[cursor_++];
        const std::uint8_t* c = &window_[head_];
        if (n == 1) {
            if (byte != kStartV2 && byte != kStartV1) return dropStart();
            crc_ = kCrcInit;
            return Step::NeedMore;
        }
        const bool v2 = c[0] == kStartV2;
        const std::size_t headerLength = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
        const std::size_t payloadLength = c[1];
        const std::size_t checksumEnd = headerLength + payloadLength + kChecksumLength;
        if (n < checksumEnd - 1) crc_ = crcAccumulate(byte, crc_);  // header and payload
        if (v2 && n == 3 && (byte & ~kKnownIncompatFlags) != 0) return reject(stats_.badHeaders);
        if (n == headerLength) {
            const std::uint32_t msgid =
                v2 ? static_cast<std::uint32_t>(c[7] | (c[8] << 8) | (c[9] << 16)) : c[5];
            info_ = findMessage(msgid, table_);
        }
        if (n < checksumEnd) return Step::NeedMore;
        if (n == checksumEnd && info_ != nullptr) {
            const std::uint16_t expected = crcAccumulate(info_->crcExtra, crc_);
            const std::uint16_t received =
                static_cast<std::uint16_t>(c[checksumEnd - 2] | (c[checksumEnd - 1] << 8));
            if (expected != received) return reject(stats_.badChecksums);
        }
        const bool isSigned = v2 && (c[2] & kIncompatSigned) != 0;
        const std::size_t total = checksumEnd + (isSigned ? kSignatureLength : 0);
        if (n < total) return Step::NeedMore;
        return complete(total, v2);
    }

    Step complete(std::size_t total, bool v2) {
        const std::uint8_t* c = &window_[head_];
        const bool inCovered = inCoveredSpan();
        if (info_ == nullptr && inCovered) return dropStart();  // unknown inside reported bytes

        Frame& f = frame_;
        f.kind = info_ ? FrameKind::Verified : FrameKind::UnknownMessage;
        f.version = v2 ? 2 : 1;
        f.payloadLength = c[1];
        if (v2) {
            f.incompatFlags = c[2];
            f.compatFlags = c[3];
            f.seq = c[4];
            f.sysid = c[5];
            f.compid = c[6];
            f.msgid = static_cast<std::uint32_t>(c[7] | (c[8] << 8) | (c[9] << 16));
        } else {
            f.incompatFlags = 0;
            f.compatFlags = 0;
            f.seq = c[2];
            f.sysid = c[3];
            f.compid = c[4];
            f.msgid = c[5];
        }
        const std::size_t checksumAt = (v2 ? kHeaderLengthV2 : kHeaderLengthV1) + f.payloadLength;
        f.checksum = static_cast<std::uint16_t>(c[checksumAt] | (c[checksumAt + 1] << 8));
        f.rawLength = static_cast<std::uint16_t>(total);
        for (std::size_t i = 0; i < total; ++i) f.raw[i] = c[i];

        const std::size_t end = head_ + total;
        const std::size_t newlyCovered = end - (inCovered ? coveredEnd_ : head_);
        stats_.bytesInFrames += end > coveredEnd_ ? newlyCovered : 0;
        if (f.verified()) {
            ++stats_.framesOk;
            if (!v2) ++stats_.framesV1;
            if (f.isSigned()) ++stats_.framesSigned;
            trackSequence(f, true);
            head_ = end;
        } else {
            ++stats_.unknownMessages;
            trackSequence(f, false);
            ++head_;  // rescan the unverified bytes (see the file comment)
        }
        if (end > coveredEnd_) coveredEnd_ = end;
        cursor_ = head_;
        return Step::Complete;
    }

    void trackSequence(const Frame& f, bool mayAddSource) {
        for (std::size_t i = 0; i < sourceCount_; ++i) {
            SourceStats& s = sources_[i];
            if (s.sysid != f.sysid || s.compid != f.compid) continue;
            const SequenceStep step = sequenceStep(s.lastSeq, f.seq);
            s.lost += step.lost;
            if (step.gap()) ++s.gaps;
            if (step.duplicate) ++s.duplicates;
            s.lastSeq = f.seq;
            ++s.frames;
            return;
        }
        if (!mayAddSource) return;
        if (sourceCount_ == kMaxSources) {
            ++stats_.untrackedFrames;
            return;
        }
        sources_[sourceCount_++] = SourceStats{f.sysid, f.compid, f.seq, 1, 0, 0, 0};
    }

    MessageTable table_;
    std::array<std::uint8_t, kWindow> window_{};
    std::size_t head_ = 0;        // start of the candidate frame
    std::size_t cursor_ = 0;      // next byte to parse
    std::size_t tail_ = 0;        // end of received bytes
    std::size_t coveredEnd_ = 0;  // bytes before this index belong to a reported frame
    std::uint16_t crc_ = kCrcInit;
    const MessageInfo* info_ = nullptr;
    Frame frame_{};
    ParserStats stats_{};
    std::array<SourceStats, kMaxSources> sources_{};
    std::size_t sourceCount_ = 0;
};

}  // namespace imu::mavlink
