// imustation-cli export FILE.tlog: CSV per message type and/or a GPX track (core/log export).
#include <cstdio>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_reader.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli export FILE.tlog [--csv DIR] [--gpx FILE] [--from T] [--to T]\n"
    "Exports a telemetry log. Without --csv or --gpx prints what the log holds.\n"
    "  --csv DIR   one NAME.csv per message type: time [s] (from the first record),\n"
    "              unix_time [s], sysid, compid, one column per field with its unit, arrays\n"
    "              expanded (q[0]...)\n"
    "  --gpx FILE  the GPS_RAW_INT track (fix >= 2D) as GPX 1.1\n"
    "  --from T, --to T  time range, seconds from the first record (inclusive)\n"
    "Damaged bytes are skipped and reported. Exit code 3 when the log cannot be opened or\n"
    "holds no record, 1 when an output cannot be written.\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("export", code, message);
}

int runExport(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"csv", "gpx", "from", "to"}, {});
    imu::log::ExportRange range;
    if (args.has("from")) range.fromS = args.number("from", 0);
    if (args.has("to")) range.toS = args.number("to", 0);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1) return fail(kExitUsage, "expected one FILE.tlog");
    if (range.fromS && range.toS && *range.toS < *range.fromS)
        return fail(kExitUsage, "--to is before --from");

    std::string error;
    const auto file = imu::log::TlogFile::open(args.positional()[0], error);
    if (!file) return fail(kExitInput, error);
    const auto& scan = file->report();
    std::printf("%s: %zu records, %.3f s, %s (indexed in %.3f s)\n", file->path().c_str(),
                file->size(), file->durationS(), scan.summary().c_str(), file->indexSeconds());
    for (const auto& m : scan.messages) std::printf("  %s\n", imu::cli::printable(m).c_str());
    if (file->size() == 0)
        return fail(kExitInput, "no records in " + file->path() + ": nothing to export");
    const auto [first, last] = imu::log::recordsInRange(*file, range);
    if (range.fromS || range.toS) std::printf("range: %zu records\n", last - first);

    int code = kExitOk;
    if (args.has("csv")) {
        const auto r = imu::log::exportCsv(*file, *args.value("csv"), range);
        for (const auto& [name, rows] : r.rowsPerMessage)
            std::printf("  %-22s %10llu rows\n", name.c_str(),
                        static_cast<unsigned long long>(rows));
        std::printf("csv: %zu files, %llu rows, %llu undecodable records\n", r.files.size(),
                    static_cast<unsigned long long>(r.rows),
                    static_cast<unsigned long long>(r.unknownRecords));
        if (!r.ok()) {
            std::fprintf(stderr, "imustation-cli export: %s\n", r.error.c_str());
            code = kExitFailure;
        }
    }
    if (args.has("gpx")) {
        const auto r = imu::log::exportGpx(*file, *args.value("gpx"), range);
        std::printf("gpx: %llu track points, %llu fixes below 2D skipped\n",
                    static_cast<unsigned long long>(r.points),
                    static_cast<unsigned long long>(r.withoutFix));
        if (!r.ok()) {
            std::fprintf(stderr, "imustation-cli export: %s\n", r.error.c_str());
            code = kExitFailure;
        }
    }
    return code;
}

const imu::cli::Registration reg{"export", "Export a .tlog to CSV per message type and GPX", kUsage,
                                 &runExport};

}  // namespace
