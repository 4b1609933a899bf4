// Log benchmarks on a synthetic one-hour full-rate log (default stream): generation, index build
// (open), CSV and GPX export, replay-link throughput, host EKF replay speed. Prints a table.
//   bench_log [--minutes N] [--dir DIR]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>

#include "hostekf/host_ekf_replay.hpp"
#include "link/replay_link.hpp"
#include "log/synthetic_tlog.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_reader.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// CPU time of this process, s: on a shared, loaded machine wall time overstates the work.
double cpuNow() {
    return double(std::clock()) / CLOCKS_PER_SEC;
}
double gCpuMark = 0;

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

void row(const char* what, double seconds, const std::string& figure, const char* target) {
    const double cpu = cpuNow() - gCpuMark;
    std::printf("| %-32s | %8.3f s | %8.3f s | %-26s | %-6s |\n", what, seconds, cpu,
                figure.c_str(), target);
    gCpuMark = cpuNow();
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

}  // namespace

int main(int argc, char** argv) {
    double minutes = 60;
    std::string base = std::filesystem::temp_directory_path().string();
    std::string given;  // --tlog FILE: measure on that log (e.g. recorded from imu-sitl --speed 0)
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--minutes") == 0) minutes = std::atof(argv[i + 1]);
        if (std::strcmp(argv[i], "--dir") == 0) base = argv[i + 1];
        if (std::strcmp(argv[i], "--tlog") == 0) given = argv[i + 1];
    }
    const std::string dir = base + "/imu_bench_log_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    const std::string path = given.empty() ? dir + "/hour.tlog" : given;

    imu::log::SyntheticTlogCounts counts;
    gCpuMark = cpuNow();
    auto t = Clock::now();
    double genS = 0;
    if (given.empty()) {
        imu::log::SyntheticTlogOptions o;
        o.seconds = minutes * 60;
        if (!imu::log::writeSyntheticTlog(path, o, &counts)) {
            std::fprintf(stderr, "bench_log: cannot write %s\n", path.c_str());
            return 1;
        }
        genS = since(t);
        std::printf("synthetic log: %.0f min, %llu records, %.1f MB (%s)\n\n", minutes,
                    static_cast<unsigned long long>(counts.records), double(counts.bytes) / 1e6,
                    path.c_str());
    } else {
        std::error_code ec;
        counts.bytes = std::filesystem::file_size(path, ec);
        if (ec) {
            std::fprintf(stderr, "bench_log: cannot read %s: %s\n", path.c_str(),
                         ec.message().c_str());
            return 1;
        }
        std::printf("log: %s, %.1f MB\n\n", path.c_str(), double(counts.bytes) / 1e6);
    }
    std::printf("| %-32s | %10s | %10s | %-26s | %-6s |\n", "step", "wall", "cpu", "figure",
                "target");
    std::printf("|%s|%s|%s|%s|%s|\n", std::string(34, '-').c_str(), std::string(12, '-').c_str(),
                std::string(12, '-').c_str(), std::string(28, '-').c_str(),
                std::string(8, '-').c_str());
    if (given.empty())
        row("generate (encoder + fwrite)", genS,
            fmt("%.2f M records/s", counts.records / genS / 1e6), "");

    std::string error;
    double bestIndex = 1e9;
    std::shared_ptr<const imu::log::TlogFile> file;
    gCpuMark = cpuNow();
    const double cpuBefore = gCpuMark;
    for (int i = 0; i < 3; ++i) {
        t = Clock::now();
        file = imu::log::TlogFile::open(path, error);
        const double s = since(t);
        if (!file) {
            std::fprintf(stderr, "bench_log: %s\n", error.c_str());
            return 1;
        }
        bestIndex = std::min(bestIndex, s);
    }
    gCpuMark = cpuNow() - (cpuNow() - cpuBefore) / 3;  // cpu column: mean of the 3
    row("open + index (best of 3)", bestIndex,
        fmt("%.0f MB/s", double(counts.bytes) / bestIndex / 1e6), "< 1 s");
    if (!given.empty())
        std::printf("|   %zu records, %.1f s of log time, %s\n", file->size(), file->durationS(),
                    file->report().summary().c_str());

    t = Clock::now();
    const auto csv = imu::log::exportCsv(*file, dir + "/csv");
    const double csvS = since(t);
    std::uintmax_t csvBytes = 0;
    for (const auto& f : csv.files) csvBytes += std::filesystem::file_size(f);
    row("export CSV (all messages)", csvS,
        fmt("%.2f M rows/s", double(csv.rows) / csvS / 1e6) + fmt(", %.0f MB", csvBytes / 1e6),
        "< 3 s");
    if (!csv.ok()) std::printf("  csv error: %s\n", csv.error.c_str());

    gCpuMark = cpuNow();
    t = Clock::now();
    const auto gpx = imu::log::exportGpx(*file, dir + "/track.gpx");
    row("export GPX", since(t), fmt("%.0f points", double(gpx.points)), "");

    imu::link::ReplayLink link(file);
    link.open();
    link.setSpeed(imu::link::ReplayLink::kAsFastAsPossible);
    std::uint8_t buf[16384];
    std::uint64_t bytes = 0;
    t = Clock::now();
    while (!link.atEnd()) {
        const auto n = link.read(buf, std::chrono::milliseconds(1));
        if (n < 0) break;
        bytes += std::uint64_t(n);
    }
    const double replayS = since(t);
    row("replay link, as fast as possible", replayS, fmt("%.0f MB/s", bytes / replayS / 1e6), "");

    t = Clock::now();
    const auto ekf = imu::hostekf::runHostEkf(*file);
    const double ekfS = since(t);
    row("host EKF replay (RAW_IMU)", ekfS,
        fmt("%.0f k samples/s", double(ekf.rawSamples) / ekfS / 1e3) +
            fmt(" (%.0fx RT)", double(ekf.rawSamples) / 100.0 / ekfS),
        "");
    std::printf("\nhost EKF vs logged attitude after 5 s: RMS %.3f deg, max %.3f deg\n",
                ekf.settled.rmsDeg, ekf.settled.maxDeg);

    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    return 0;
}
