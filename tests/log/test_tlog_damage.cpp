// Truncated and corrupted logs still open, replay and export; skipped bytes are reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "link/replay_link.hpp"
#include "log/synthetic_tlog.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_reader.hpp"
#include "log_test_util.hpp"
#include "protocol/parser.hpp"

namespace {

using namespace imu::log;

struct DamagedLog {
    imu::test::TempDir dir;
    SyntheticTlogCounts counts;
    std::vector<std::uint8_t> clean;
    DamagedLog() {
        SyntheticTlogOptions o;
        o.seconds = 4;
        writeSyntheticTlog(dir.file("clean.tlog"), o, &counts);
        clean = imu::test::readBytes(dir.file("clean.tlog"));
    }
};

// Cuts the last n bytes (all of them when there are fewer). Not resize(size() - n): gcc 12 at -O1
// under -fsanitize warns about resize's growing branch (-Wstringop-overflow), as if n could be
// more than the size.
void dropTail(std::vector<std::uint8_t>& bytes, std::size_t n) {
    bytes.erase(bytes.end() - static_cast<std::ptrdiff_t>(std::min(n, bytes.size())), bytes.end());
}

TEST(TlogDamage, TruncatedLastRecordIsReportedAsTail) {
    DamagedLog log;
    auto bytes = log.clean;
    dropTail(bytes, 17);
    imu::test::writeBytes(log.dir.file("cut.tlog"), bytes);
    std::string error;
    const auto file = TlogFile::open(log.dir.file("cut.tlog"), error);
    ASSERT_TRUE(file) << error;
    EXPECT_EQ(file->size(), log.counts.records - 1);
    EXPECT_GT(file->report().truncatedTailBytes, 0u);
    EXPECT_EQ(file->report().bytesSkipped, file->report().truncatedTailBytes);
    std::printf("truncated: %s\n", file->report().summary().c_str());
}

TEST(TlogDamage, CorruptedMiddleIsSkippedAndCounted) {
    DamagedLog log;
    auto bytes = log.clean;
    std::mt19937 rng(7);
    const std::size_t regions[] = {bytes.size() / 3, bytes.size() / 2, 2 * bytes.size() / 3};
    for (std::size_t at : regions) {
        for (std::size_t i = 0; i < 300; ++i) bytes[at + i] = static_cast<std::uint8_t>(rng());
        bytes[at + 301] = 0xFD;  // a false start byte right after the damage
    }
    // A single flipped bit inside one frame (a frame start follows its timestamp 0x0006...).
    // A flipped timestamp bit in an intact frame cannot be told from a real time and is kept.
    std::size_t p = bytes.size() / 5;
    while (!(bytes[p] == 0xFD && bytes[p - 8] == 0x00 && bytes[p - 7] == 0x06)) ++p;
    bytes[p + 12] ^= 0x10;
    dropTail(bytes, 5);
    imu::test::writeBytes(log.dir.file("bad.tlog"), bytes);
    std::string error;
    const auto file = TlogFile::open(log.dir.file("bad.tlog"), error);
    ASSERT_TRUE(file) << error;
    const auto& r = file->report();
    EXPECT_FALSE(r.clean());
    EXPECT_GE(r.damagedRegions, 4u);
    EXPECT_GE(r.bytesSkipped, 900u);
    EXPECT_LT(r.bytesSkipped, 900u + 4 * 400u);
    // About 300 bytes are ~7 records per region; everything else is kept.
    EXPECT_GT(file->size(), log.counts.records - 40);
    EXPECT_LT(file->size(), log.counts.records);
    for (std::size_t i = 1; i < file->size(); ++i) ASSERT_GE(file->timeUs(i), file->timeUs(i - 1));
    std::printf("corrupted: %zu of %llu records kept, %s\n", file->size(),
                static_cast<unsigned long long>(log.counts.records), r.summary().c_str());
    for (const auto& m : r.messages) std::printf("  %s\n", m.c_str());

    // Replays: every delivered byte belongs to a good frame.
    imu::link::ReplayLink link(file);
    ASSERT_TRUE(link.open());
    link.setSpeed(imu::link::ReplayLink::kAsFastAsPossible);
    imu::mavlink::Parser parser;
    std::uint8_t buf[4096];
    std::size_t frames = 0;
    while (!link.atEnd()) {
        const auto n = link.read(buf, std::chrono::milliseconds(10));
        ASSERT_GE(n, 0);
        parser.feed(std::span<const std::uint8_t>(buf, std::size_t(n)),
                    [&](const imu::mavlink::Frame&) { ++frames; });
    }
    EXPECT_EQ(frames, file->size());
    EXPECT_EQ(parser.stats().badChecksums, 0u);
    EXPECT_EQ(parser.stats().bytesDiscarded, 0u);

    // Exports what is readable.
    const auto csv = exportCsv(*file, log.dir.file("csv"));
    EXPECT_TRUE(csv.ok()) << csv.error;
    EXPECT_EQ(csv.rows, file->size());
    const auto gpx = exportGpx(*file, log.dir.file("bad.gpx"));
    EXPECT_TRUE(gpx.ok()) << gpx.error;
    EXPECT_GT(gpx.points, 15u);
}

TEST(TlogDamage, GarbageAndEmptyFilesOpenWithNothingInThem) {
    imu::test::TempDir dir;
    std::vector<std::uint8_t> junk(5000);
    std::mt19937 rng(3);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    imu::test::writeBytes(dir.file("junk.tlog"), junk);
    imu::test::writeBytes(dir.file("empty.tlog"), {});
    std::string error;
    const auto j = TlogFile::open(dir.file("junk.tlog"), error);
    ASSERT_TRUE(j) << error;
    EXPECT_EQ(j->size(), 0u);
    EXPECT_EQ(j->report().bytesSkipped, 5000u);
    const auto e = TlogFile::open(dir.file("empty.tlog"), error);
    ASSERT_TRUE(e) << error;
    EXPECT_EQ(e->size(), 0u);
    EXPECT_TRUE(e->report().clean());
    EXPECT_FALSE(TlogFile::open(dir.file("missing.tlog"), error));
    EXPECT_NE(error.find("missing.tlog"), std::string::npos);
    EXPECT_FALSE(TlogFile::open(dir.path(), error));  // a folder
}

}  // namespace
