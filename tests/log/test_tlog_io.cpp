// Writing a .tlog from synthetic frames and reading it back; writer errors.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <thread>

#include "log/synthetic_tlog.hpp"
#include "log/tlog_reader.hpp"
#include "log/tlog_recorder.hpp"
#include "log/tlog_writer.hpp"
#include "log_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_sensor.hpp"

namespace {

using namespace imu::log;
namespace mav = imu::mavlink;

TEST(TlogWriter, RecordsReadBackWithCountsTimesAndValues) {
    imu::test::TempDir dir;
    const std::string path = dir.file("a.tlog");
    TlogWriter writer;
    ASSERT_TRUE(writer.open(path)) << writer.lastError();
    SyntheticTlogOptions o;
    o.seconds = 5;
    std::vector<std::uint64_t> times;
    const auto counts = generateSyntheticTlog(o, [&](std::uint64_t t, auto frame) {
        writer.write(t, frame);
        times.push_back(t);
    });
    writer.close();
    EXPECT_EQ(writer.stats().records, counts.records);
    EXPECT_EQ(writer.stats().recordsDropped, 0u);
    EXPECT_EQ(writer.stats().bytesWritten, counts.bytes);

    std::string error;
    const auto file = TlogFile::open(path, error);
    ASSERT_TRUE(file) << error;
    EXPECT_TRUE(file->report().clean()) << file->report().summary();
    ASSERT_EQ(file->size(), counts.records);
    std::map<std::uint32_t, std::uint64_t> byId;
    mav::Frame f;
    std::size_t rawSeen = 0;
    for (std::size_t i = 0; i < file->size(); ++i) {
        ASSERT_EQ(file->timeUs(i), times[i]);
        ASSERT_TRUE(file->frame(i, f));
        ++byId[f.msgid];
        if (auto raw = f.as<mav::msg::RawImu>(); raw && rawSeen++ == 100) {
            EXPECT_EQ(raw->timeUsec, 1'000'000u + 100u * 10000u);
            EXPECT_EQ(raw->zacc, -256);
            EXPECT_EQ(raw->zgyro, 144);  // 10 deg/s * 14.375
        }
    }
    EXPECT_EQ(byId, counts.framesById);
    EXPECT_EQ(byId[mav::msg::RawImu::id], 500u);
    EXPECT_EQ(byId[mav::msg::GpsRawInt::id], 25u);
    EXPECT_NEAR(file->durationS(), 5.0, 0.02);
    // Seeking by time.
    const std::size_t at = file->lowerBound(file->startUs() + 2'500'000);
    EXPECT_GE(file->timeUs(at), file->startUs() + 2'500'000);
    EXPECT_LT(file->timeUs(at - 1), file->startUs() + 2'500'000);
    std::printf("wrote and read %zu records, %.1f kB, indexed in %.4f s\n", file->size(),
                double(counts.bytes) / 1e3, file->indexSeconds());
}

TEST(TlogWriter, FileNameFollowsTheDatePattern) {
    const std::string name = tlogFileName(std::chrono::system_clock::now());
    // YYYY-MM-DD_hh-mm-ss.tlog, '9' standing for any digit. (No std::regex: gcc 12's <regex>
    // trips -Wmaybe-uninitialized under -fsanitize, which scripts/sanitize builds with -Werror.)
    const std::string pattern = "9999-99-99_99-99-99.tlog";
    bool matches = name.size() == pattern.size();
    for (std::size_t i = 0; matches && i < name.size(); ++i) {
        matches = pattern[i] == '9' ? std::isdigit(static_cast<unsigned char>(name[i])) != 0
                                    : name[i] == pattern[i];
    }
    EXPECT_TRUE(matches) << name;
    imu::test::TempDir dir;
    TlogWriter a, b;
    const auto now = std::chrono::system_clock::now();
    ASSERT_TRUE(a.openInFolder(dir.path() + "/sub/folder", now)) << a.lastError();
    ASSERT_TRUE(b.openInFolder(dir.path() + "/sub/folder", now)) << b.lastError();
    EXPECT_NE(a.path(), b.path());
    EXPECT_TRUE(std::filesystem::exists(a.path()));
    EXPECT_NE(b.path().find("_2.tlog"), std::string::npos) << b.path();
}

TEST(TlogWriter, UnwritableFolderIsReportedNotThrown) {
    imu::test::TempDir dir;
    imu::test::writeBytes(dir.file("plain"), {1, 2, 3});
    TlogWriter w;
    EXPECT_FALSE(w.openInFolder(dir.file("plain") + "/logs"));
    EXPECT_NE(w.lastError().find("cannot create folder"), std::string::npos) << w.lastError();
    EXPECT_FALSE(w.open(dir.file("plain") + "/x.tlog"));
    EXPECT_NE(w.lastError().find("cannot create"), std::string::npos) << w.lastError();
    EXPECT_EQ(w.stats().writeErrors, 2u);
    const std::uint8_t frame[12] = {0xFD};
    w.write(1, frame);  // not open: dropped and counted
    EXPECT_EQ(w.stats().recordsDropped, 1u);
    std::printf("unwritable: %s\n", w.lastError().c_str());
}

TEST(TlogWriter, CreateOnFirstRecordLeavesNoFileWithoutOne) {
    imu::test::TempDir dir;
    TlogWriterOptions options;
    options.createOnFirstRecord = true;
    TlogWriter quiet(options);
    ASSERT_TRUE(quiet.open(dir.file("quiet.tlog"))) << quiet.lastError();
    EXPECT_TRUE(quiet.isOpen());
    quiet.flush();
    EXPECT_FALSE(quiet.created());
    quiet.close();
    EXPECT_FALSE(std::filesystem::exists(dir.file("quiet.tlog"))) << "nothing came: no file";

    TlogWriter w(options);
    ASSERT_TRUE(w.open(dir.file("a.tlog")));
    const std::uint8_t frame[12] = {0xFD, 2};
    w.write(7, frame);
    w.flush();
    EXPECT_TRUE(w.created());
    EXPECT_TRUE(std::filesystem::exists(dir.file("a.tlog")));
    w.close();
    EXPECT_EQ(std::filesystem::file_size(dir.file("a.tlog")), 8u + sizeof frame);
    EXPECT_EQ(w.stats().recordsDropped, 0u);

    // The folder is still checked at open().
    TlogWriter nowhere(options);
    EXPECT_FALSE(nowhere.open(dir.file("missing") + "/x.tlog"));
    EXPECT_NE(nowhere.lastError().find("cannot create"), std::string::npos);
}

TEST(TlogWriter, DiskFullIsCountedNotACrash) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    TlogWriter w(TlogWriterOptions{std::chrono::milliseconds(20), 1 << 20, true});
    ASSERT_TRUE(w.open("/dev/full")) << w.lastError();
    const std::uint8_t frame[40] = {0xFD};
    for (int i = 0; i < 100; ++i) w.write(1'700'000'000'000'000ull + i, frame);
    w.flush();
    for (int i = 0; i < 100; ++i) w.write(1'700'000'000'000'000ull + i, frame);
    w.close();
    const auto s = w.stats();
    EXPECT_GE(s.writeErrors, 1u);
    EXPECT_EQ(s.recordsDropped, 200u);
    EXPECT_NE(s.lastError.find("No space"), std::string::npos) << s.lastError;
    std::printf("disk full: %llu write errors, %llu records dropped: %s\n",
                static_cast<unsigned long long>(s.writeErrors),
                static_cast<unsigned long long>(s.recordsDropped), s.lastError.c_str());
}

TEST(TlogWriter, FullBufferDropsAndCounts) {
    TlogWriter w(TlogWriterOptions{std::chrono::milliseconds(10000), 100, false});
    imu::test::TempDir dir;
    ASSERT_TRUE(w.open(dir.file("small.tlog")));
    const std::uint8_t frame[40] = {0xFD};
    w.write(1, frame);  // 48 bytes
    w.write(2, frame);  // 96
    w.write(3, frame);  // would be 144 > 100: dropped
    EXPECT_EQ(w.stats().recordsDropped, 1u);
    w.close();
    EXPECT_EQ(w.stats().bytesWritten, 96u);
}

TEST(TlogRecorder, SplitsBothDirectionsIntoFramesInArrivalOrder) {
    imu::test::TempDir dir;
    TlogWriter writer;
    ASSERT_TRUE(writer.open(dir.file("r.tlog")));
    TlogRecorder recorder(writer);
    mav::Encoder vehicle(1, 1), gcs(255, 190);
    std::uint8_t a[mav::kMaxFrameLength], b[mav::kMaxFrameLength];
    mav::msg::RawImu raw;
    raw.xacc = 7;
    const std::size_t na = vehicle.encode(raw, a);
    const std::size_t nb = gcs.encode(mav::msg::ParamRequestList{}, b);
    const std::uint64_t t0 = 1'700'000'000'000'000ull;
    recorder.received({a, 5}, t0);  // a frame split over two reads
    recorder.sent({b, nb}, t0 + 10);
    recorder.received({a + 5, na - 5}, t0 + 20);
    writer.close();
    const auto c = recorder.counts();
    EXPECT_EQ(c.framesReceived, 1u);
    EXPECT_EQ(c.framesSent, 1u);
    std::string error;
    const auto file = TlogFile::open(dir.file("r.tlog"), error);
    ASSERT_TRUE(file) << error;
    ASSERT_EQ(file->size(), 2u);
    mav::Frame f;
    file->frame(0, f);
    EXPECT_EQ(f.sysid, 255);
    EXPECT_EQ(file->timeUs(0), t0 + 10);
    file->frame(1, f);
    EXPECT_EQ(f.as<mav::msg::RawImu>()->xacc, 7);
    EXPECT_EQ(file->timeUs(1), t0 + 20);
}

// A reconnect between the two halves: the first half is dropped, only whole frames of the new
// connection are recorded, and the log is clean.
TEST(TlogRecorder, NewConnectionDropsThePartialFrameOfTheOldOne) {
    imu::test::TempDir dir;
    TlogWriter writer;
    ASSERT_TRUE(writer.open(dir.file("r.tlog")));
    TlogRecorder recorder(writer);
    mav::Encoder vehicle(1, 1);
    std::uint8_t a[mav::kMaxFrameLength];
    mav::msg::RawImu raw;
    std::vector<std::uint8_t> fresh;
    for (int i = 0; i < 3; ++i) {
        raw.xacc = static_cast<std::int16_t>(i);
        const std::size_t n = vehicle.encode(raw, a);
        if (i == 0) recorder.received({a, 6});  // the old connection ends after 6 bytes
        if (i > 0) fresh.insert(fresh.end(), a, a + n);
    }
    recorder.newConnection();
    recorder.received(fresh);
    writer.close();
    std::string error;
    const auto file = TlogFile::open(dir.file("r.tlog"), error);
    ASSERT_TRUE(file) << error;
    EXPECT_EQ(file->size(), 2u);
    EXPECT_TRUE(file->report().clean()) << file->report().summary();
    mav::Frame f;
    ASSERT_TRUE(file->frame(0, f));
    EXPECT_EQ(f.as<mav::msg::RawImu>()->xacc, 1);
}

}  // namespace
