// The .tlog reader and indexer (TlogFile::open memory-maps a file, so each input is written to
// one scratch file first), every record's frame, the field visitor, and the export time range
// (recordsInRange) with times taken from the input. Invariants: the scan report adds up to the
// file's size; every record lies inside the file, carries a plausible timestamp and a frame
// the probe accepts; ranges are ordered and within the index.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_check.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_format.hpp"
#include "log/tlog_reader.hpp"
#include "protocol/inspect.hpp"

using namespace imu;

namespace {

const std::string& scratchPath() {
    static const std::string path = [] {
        std::string p = "/tmp/imu-fuzz-tlog-XXXXXX";
        const int fd = ::mkstemp(p.data());
        FUZZ_CHECK(fd >= 0);
        ::close(fd);
        std::atexit([] { ::unlink(scratchPath().c_str()); });
        return p;
    }();
    return path;
}

bool writeScratch(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(scratchPath().c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

double secondsFrom(const std::uint8_t* p) {
    double d;
    std::memcpy(&d, p, sizeof d);
    return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FUZZ_CHECK(writeScratch(data, size));
    std::string error;
    const auto file = log::TlogFile::open(scratchPath(), error);
    FUZZ_CHECK(file != nullptr);
    const log::TlogScanReport& report = file->report();
    FUZZ_CHECK(report.fileBytes == size);
    FUZZ_CHECK(report.records == file->size());
    FUZZ_CHECK(report.bytesSkipped <= size && report.truncatedTailBytes <= report.bytesSkipped);
    FUZZ_CHECK(report.messages.size() <= log::TlogScanReport::kMaxMessages);
    std::uint64_t recordBytes = 0;
    mavlink::Frame frame;
    for (std::size_t i = 0; i < file->size(); ++i) {
        const log::TlogRecord r = file->record(i);
        FUZZ_CHECK(log::plausibleTimestamp(r.timeUs));
        FUZZ_CHECK(!r.frame.empty());
        const log::FrameProbe probe = log::probeFrame(r.frame);
        FUZZ_CHECK(probe.length == r.frame.size());
        FUZZ_CHECK(r.verified == (probe.check == log::FrameCheck::Verified));
        recordBytes += log::kTimestampLength + r.frame.size();
        if (file->frame(i, frame)) {
            FUZZ_CHECK(frame.rawLength == r.frame.size());
            FUZZ_CHECK(std::memcmp(frame.raw.data(), r.frame.data(), r.frame.size()) == 0);
            mavlink::visitFrameFields(frame, [](const mavlink::FieldValue&) {});
        }
    }
    FUZZ_CHECK(recordBytes + report.bytesSkipped == size);
    // Export ranges from the input's last 16 bytes (any double: NaN, inf, 1e300, negative).
    if (size >= 16) {
        log::ExportRange range{secondsFrom(data + size - 16), secondsFrom(data + size - 8)};
        const auto [first, last] = log::recordsInRange(*file, range);
        FUZZ_CHECK(first <= last && last <= file->size());
        range.toS.reset();
        const auto open = log::recordsInRange(*file, range);
        FUZZ_CHECK(open.first <= open.second && open.second == file->size());
    }
    FUZZ_CHECK(std::isfinite(file->durationS()) || file->empty());
    return 0;
}
