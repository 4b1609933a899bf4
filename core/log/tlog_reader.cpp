#include "log/tlog_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace imu::log {

std::string TlogScanReport::summary() const {
    if (clean()) return "clean";
    std::string s;
    if (bytesSkipped > 0) {
        s = std::to_string(damagedRegions) + " damaged region(s), " + std::to_string(bytesSkipped) +
            " bytes skipped";
        if (truncatedTailBytes > 0)
            s += " (incl. " + std::to_string(truncatedTailBytes) + "-byte truncated tail)";
    }
    if (unverifiedRecords > 0) {
        if (!s.empty()) s += ", ";
        s += std::to_string(unverifiedRecords) + " undecodable record(s) (unknown message ids)";
    }
    return s;
}

std::shared_ptr<const TlogFile> TlogFile::open(const std::string& path, std::string& error) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = "cannot open '" + path + "': " + std::strerror(errno);
        return nullptr;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        error = "'" + path + "' is not a regular file";
        ::close(fd);
        return nullptr;
    }
    std::shared_ptr<TlogFile> file(new TlogFile);
    file->path_ = path;
    file->bytes_ = static_cast<std::size_t>(st.st_size);
    if (file->bytes_ > 0) {
        void* map = ::mmap(nullptr, file->bytes_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (map == MAP_FAILED) {
            error = "cannot map '" + path + "': " + std::strerror(errno);
            ::close(fd);
            return nullptr;
        }
        ::madvise(map, file->bytes_, MADV_SEQUENTIAL);
        file->data_ = static_cast<const std::uint8_t*>(map);
    }
    ::close(fd);
    const auto start = std::chrono::steady_clock::now();
    file->buildIndex();
    file->indexSeconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (file->data_) ::madvise(const_cast<std::uint8_t*>(file->data_), file->bytes_, MADV_NORMAL);
    return file;
}

TlogFile::~TlogFile() {
    if (data_) ::munmap(const_cast<std::uint8_t*>(data_), bytes_);
}

void TlogFile::skipped(std::uint64_t offset, std::uint64_t count, bool tail) {
    report_.bytesSkipped += count;
    ++report_.damagedRegions;
    if (tail) report_.truncatedTailBytes += count;
    if (report_.messages.size() < TlogScanReport::kMaxMessages) {
        report_.messages.push_back("offset " + std::to_string(offset) + ": skipped " +
                                   std::to_string(count) +
                                   (tail ? " bytes of a truncated last record" : " damaged bytes"));
    }
}

void TlogFile::buildIndex() {
    report_.fileBytes = bytes_;
    index_.reserve(bytes_ / 40 + 16);  // ~41 bytes per record at the default stream
    const std::uint8_t* d = data_;
    const std::size_t n = bytes_;
    std::size_t pos = 0;
    bool inSync = true;
    auto accept = [&](std::size_t at, bool allowUnverified, FrameProbe& probe) {
        if (at + kTimestampLength + 2 > n) return false;
        const std::uint8_t start = d[at + kTimestampLength];
        if (start != mavlink::kStartV2 && start != mavlink::kStartV1) return false;
        if (!plausibleTimestamp(getTimestamp(d + at))) return false;
        probe = probeFrame({d + at + kTimestampLength, n - at - kTimestampLength});
        return probe.check == FrameCheck::Verified ||
               (allowUnverified && probe.check == FrameCheck::Unverifiable);
    };
    while (pos < n) {
        FrameProbe probe;
        if (accept(pos, inSync, probe)) {
            const bool verified = probe.check == FrameCheck::Verified;
            index_.push_back({getTimestamp(d + pos), pos + kTimestampLength,
                              static_cast<std::uint16_t>(probe.length), verified});
            if (!verified) ++report_.unverifiedRecords;
            pos += kTimestampLength + probe.length;
            inSync = true;
            continue;
        }
        // A good-looking record cut by the end of the file: the tail of an interrupted recording.
        if (n - pos < kTimestampLength + mavlink::kMaxFrameLength &&
            (n - pos <= kTimestampLength || probe.check == FrameCheck::Truncated) &&
            (n - pos < kTimestampLength || plausibleTimestamp(getTimestamp(d + pos)))) {
            skipped(pos, n - pos, true);
            break;
        }
        std::size_t next = pos + 1;
        while (next < n && !accept(next, false, probe)) ++next;
        skipped(pos, next - pos, false);
        inSync = false;
        pos = next;
    }
    report_.records = index_.size();
}

TlogRecord TlogFile::record(std::size_t i) const {
    const IndexEntry& e = index_[i];
    return {e.timeUs, {data_ + e.offset, e.length}, e.verified};
}

bool TlogFile::frame(std::size_t i, mavlink::Frame& frame) const {
    const IndexEntry& e = index_[i];
    frameFromBytes({data_ + e.offset, e.length},
                   e.verified ? FrameCheck::Verified : FrameCheck::Unverifiable, frame);
    return e.verified;
}

std::size_t TlogFile::lowerBound(std::uint64_t timeUs) const {
    const auto it = std::partition_point(index_.begin(), index_.end(),
                                         [&](const IndexEntry& e) { return e.timeUs < timeUs; });
    return static_cast<std::size_t>(it - index_.begin());
}

}  // namespace imu::log
