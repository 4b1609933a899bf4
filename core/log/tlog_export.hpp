#pragma once
// Export of a .tlog, for the CLI and the GUI alike.
//   CSV: one file per message type (NAME.csv), driven by the generic field visitor:
//        time [s] (log time from the first record), unix_time [s], sysid, compid, then one
//        column per field, "name [unit]" (units as MAVLink states them), arrays expanded
//        "q[0]"...; text fields quoted.
//   GPX: the GPS_RAW_INT track (fix_type >= 2) as one GPX 1.1 trkseg, times from the log.
// A damaged log exports what is readable; the file's scan report says what was skipped.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "log/tlog_reader.hpp"

namespace imu::log {

// Seconds of log time from the first record; both ends inclusive, open when unset.
struct ExportRange {
    std::optional<double> fromS;
    std::optional<double> toS;
};

// Records [first, last) of `file` that fall in `range`.
std::pair<std::size_t, std::size_t> recordsInRange(const TlogFile& file, const ExportRange& range);

struct CsvExportReport {
    std::map<std::string, std::uint64_t> rowsPerMessage;  // by message name
    std::vector<std::string> files;                       // paths written
    std::uint64_t rows = 0;
    std::uint64_t unknownRecords = 0;  // messages this build cannot decode (not exported)
    std::string error;                 // set when a file could not be written
    bool ok() const { return error.empty(); }
};

CsvExportReport exportCsv(const TlogFile& file, const std::string& directory,
                          const ExportRange& range = {});

struct GpxExportReport {
    std::uint64_t points = 0;
    std::uint64_t withoutFix = 0;  // GPS_RAW_INT with fix_type < 2, not exported
    std::string error;
    bool ok() const { return error.empty(); }
};

GpxExportReport exportGpx(const TlogFile& file, const std::string& path,
                          const ExportRange& range = {});

// "2024-05-01T14:03:59.123Z"
std::string isoTimeUtc(std::uint64_t unixUs);

}  // namespace imu::log
