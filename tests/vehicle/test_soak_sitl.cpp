// The test-sized soak (issue 15): imu-sitl --speed 0 (as fast as the ground station reads) into
// the ground station's core without a window (vehicle/soak.hpp: link, vehicle state and series,
// .tlog recorder, host EKF) for 40 s of wall time, many minutes of stream. Memory stays flat
// after the warm-up, nothing queues up and nothing is dropped. scripts/soak --hours H is the
// long-sized run of the same core.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "log/tlog_writer.hpp"
#include "sitl_client.hpp"
#include "vehicle/soak.hpp"

namespace {

// How long and how often. The warm-up covers the allocations a run makes once: every series
// ring is allocated in full when its first sample arrives (60000 points each, about 1 MB), the
// recorder's buffer and the threads' malloc arenas reach their working size within the first
// flushes, and the host EKF's comparison window (10 s of firmware time) fills within a second
// of wall time at --speed 0.
constexpr double kRunS = 40;
constexpr double kWarmUpS = 10;
constexpr double kSampleEveryS = 2;

// Bounds, with why they are what they are:
// - Memory: a leak in the per-message path shows as growth proportional to the traffic. The
//   smallest heap block glibc hands out is 32 bytes, so one leaked allocation per frame over
//   the frames after the warm-up grows RSS by at least 32 B x frames; the test requires enough
//   frames that such a leak is 4 times the allowed growth. The allowed growth is what the run
//   may legitimately still add after the warm-up: the .tlog writer's two buffers (swapped at
//   each flush) grow to the largest backlog seen, up to its 8 MB limit, so twice the largest
//   recorder backlog, plus 2 MB of allocator slack (arenas trimmed and grown back).
constexpr double kSlackMb = 2.0;
constexpr double kLeakBlockBytes = 32;
// - Backlog: the recorder's writer thread flushes every 250 ms and fdatasync()s; at --speed 0
//   about 4 MB/s of .tlog arrive. On a machine whose disk is busy one fdatasync can take over a
//   second (seen in CI: 5.0 MB once in 20 samples, median 1.3 MB), so a single sample says
//   little. A writer that no longer keeps up grows until its limit and then drops: the backlog
//   never reaches the limit, and the median sample stays below half of it. The series are
//   rings and the status texts capped at 100, so they cannot grow; the test checks the caps.
// - The host EKF is stepped at display rate from the vehicle's 4096-sample RAW_IMU tap, as in
//   the GUI; at --speed 0 (26,000 RAW_IMU/s) a loaded machine cannot step it that fast, and the
//   tap drops what it has not read (counted, never a backlog: vehicle/soak.hpp). That is
//   reported, not failed; nothing else may be dropped.
constexpr std::uint64_t kMaxMedianRecorderBuffered =
    imu::log::TlogWriterOptions{}.maxBufferedBytes / 2;

std::uint64_t medianRecorderBuffered(const std::vector<imu::vehicle::SoakSample>& samples,
                                     double warmUpS) {
    std::vector<std::uint64_t> buffered;
    for (const auto& s : samples)
        if (s.wallS >= warmUpS) buffered.push_back(s.recorderBuffered);
    if (buffered.empty()) return 0;
    std::nth_element(buffered.begin(), buffered.begin() + buffered.size() / 2, buffered.end());
    return buffered[buffered.size() / 2];
}

TEST(SoakSitl, FlatMemoryAndNoBacklogAtFullSpeed) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    imu::test::SitlProcess sitl(
        {"--tcp", "auto", "--no-pty", "--speed", "0", "--motion", "tumble"});
    ASSERT_TRUE(sitl.started());
    const std::string log = (std::filesystem::temp_directory_path() /
                             ("imu-soak-test-" + std::to_string(::getpid()) + ".tlog"))
                                .string();
    imu::vehicle::SoakOptions options;
    options.spec = "tcp:127.0.0.1:" + std::to_string(sitl.tcpPort());
    options.recordPath = log;
    imu::vehicle::Soak soak(options);
    std::string error;
    ASSERT_TRUE(soak.start(error)) << error;

    std::vector<imu::vehicle::SoakSample> samples{soak.sample()};
    const auto start = std::chrono::steady_clock::now();
    double nextSample = kSampleEveryS;
    for (;;) {
        std::this_thread::sleep_for(std::chrono::microseconds(33333));
        soak.tick();
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (t < nextSample) continue;
        nextSample += kSampleEveryS;
        samples.push_back(soak.sample());
        std::printf("%s\n", imu::vehicle::formatSoakSample(samples.back()).c_str());
        if (t >= kRunS) break;
    }
    soak.stop();
    std::filesystem::remove(log);
    const auto summary = imu::vehicle::summariseSoak(samples, kWarmUpS);
    std::printf("%s\n", imu::vehicle::formatSoakSummary(summary).c_str());

    std::uint64_t framesAtWarmUp = 0;
    for (const auto& s : samples)
        if (s.wallS >= kWarmUpS) {
            framesAtWarmUp = s.frames;
            break;
        }
    const auto& last = samples.back();
#ifdef __SANITIZE_ADDRESS__
    // Under AddressSanitizer (scripts/sanitize) freed blocks wait in its quarantine (256 MB) and
    // every call is several times slower: RSS grows by design and the traffic is lower, so the
    // memory bounds are not held there; leaks are LeakSanitizer's to find at exit.
    std::printf("ASan build: memory bounds not checked (RSS growth %.2f MB)\n",
                summary.rssGrowthMb);
    (void)framesAtWarmUp;
#else
    const double allowedMb = kSlackMb + 2.0 * double(summary.maxRecorderBuffered) / (1 << 20);
    const double leakMb = double(last.frames - framesAtWarmUp) * kLeakBlockBytes / (1 << 20);
    std::printf(
        "RSS growth after the warm-up %.2f MB, allowed %.2f MB; a leak of one block per "
        "frame would add %.1f MB\n",
        summary.rssGrowthMb, allowedMb, leakMb);
    EXPECT_GE(leakMb, 4 * allowedMb) << "too little traffic to see a leak of one block per frame";
    EXPECT_LE(summary.rssGrowthMb, allowedMb);
#endif
    EXPECT_EQ(last.dropped(), 0u) << imu::vehicle::formatSoakSample(last);
    EXPECT_EQ(last.connects, 1u);
    EXPECT_LE(summary.maxHostBacklog, 4096u);
    EXPECT_LT(summary.maxRecorderBuffered, imu::log::TlogWriterOptions{}.maxBufferedBytes);
    EXPECT_LE(medianRecorderBuffered(samples, kWarmUpS), kMaxMedianRecorderBuffered);
    EXPECT_LE(summary.maxStatusTexts, 100u);
    EXPECT_LE(summary.maxSeriesSamples, 60000u * 24) << "24 series, each a ring of 60000";
    EXPECT_GT(last.rawImu + last.hostLost, 0u);
    EXPECT_GT(last.records, last.frames) << "received and sent frames are recorded";
    EXPECT_GT(summary.streamS, kRunS) << "--speed 0 runs faster than real time";
#endif
}

}  // namespace
