#pragma once
// A .tlog opened for reading: the file is memory-mapped and indexed when it opens (offset, time
// and length of every record; payloads are not decoded), so seeking by time is a binary search
// and a one-hour log opens in a fraction of a second.
//
// Damaged bytes: a record is accepted where a plausible timestamp (2001..2100) is followed by a
// frame whose checksum verifies; a frame of a message this build does not know (checksum not
// checkable) is accepted only straight after a good record. Everything else is skipped, counted
// and described ("offset 1234: skipped 57 damaged bytes"); a record cut by the end of the file
// is reported as a truncated tail.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "log/tlog_format.hpp"
#include "protocol/frame.hpp"

namespace imu::log {

struct TlogRecord {
    std::uint64_t timeUs = 0;  // since the Unix epoch
    std::span<const std::uint8_t> frame;
    bool verified = false;  // known message, checksum checked
};

struct TlogScanReport {
    std::uint64_t fileBytes = 0;
    std::uint64_t records = 0;
    std::uint64_t unverifiedRecords = 0;  // unknown message ids
    std::uint64_t bytesSkipped = 0;       // damaged bytes, truncated tail included
    std::uint64_t damagedRegions = 0;
    std::uint64_t truncatedTailBytes = 0;
    std::vector<std::string> messages;  // the first kMaxMessages descriptions
    static constexpr std::size_t kMaxMessages = 20;
    // No damaged bytes and every record decodable (a frame of an unknown id is not: it may be one
    // nobody sent, e.g. spliced from two streams).
    bool clean() const { return bytesSkipped == 0 && unverifiedRecords == 0; }
    // "3 damaged regions, 120 bytes skipped (incl. 17-byte truncated tail), 2 undecodable
    // records (unknown message ids)" or "clean".
    std::string summary() const;
};

class TlogFile {
  public:
    // nullptr and `error` set when the file cannot be opened or mapped. An empty or wholly
    // damaged file opens (with no records).
    static std::shared_ptr<const TlogFile> open(const std::string& path, std::string& error);
    ~TlogFile();
    TlogFile(const TlogFile&) = delete;
    TlogFile& operator=(const TlogFile&) = delete;

    const std::string& path() const { return path_; }
    std::size_t size() const { return index_.size(); }
    bool empty() const { return index_.empty(); }
    TlogRecord record(std::size_t i) const;
    std::uint64_t timeUs(std::size_t i) const { return index_[i].timeUs; }
    // Fills `frame` from record i (header fields and raw bytes); false if unverified.
    bool frame(std::size_t i, mavlink::Frame& frame) const;

    std::uint64_t startUs() const { return index_.empty() ? 0 : index_.front().timeUs; }
    std::uint64_t endUs() const { return index_.empty() ? 0 : index_.back().timeUs; }
    double durationS() const { return double(endUs() - startUs()) * 1e-6; }
    // First record at or after `timeUs` (size() when none). Records are in arrival order;
    // a clock step backwards makes this the first record of the sorted run it falls in.
    std::size_t lowerBound(std::uint64_t timeUs) const;

    const TlogScanReport& report() const { return report_; }
    double indexSeconds() const { return indexSeconds_; }  // time spent building the index

  private:
    struct IndexEntry {
        std::uint64_t timeUs;
        std::uint64_t offset;  // of the frame (after the timestamp)
        std::uint16_t length;
        bool verified;
    };
    TlogFile() = default;
    void buildIndex();
    void skipped(std::uint64_t offset, std::uint64_t count, bool tail);

    std::string path_;
    const std::uint8_t* data_ = nullptr;
    std::size_t bytes_ = 0;
    std::vector<IndexEntry> index_;
    TlogScanReport report_;
    double indexSeconds_ = 0;
};

}  // namespace imu::log
