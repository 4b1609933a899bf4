// CSV export (headers, units, values, time range) and GPX (well-formed, points).
#include <gtest/gtest.h>

#include <sstream>

#include "log/synthetic_tlog.hpp"
#include "log/tlog_export.hpp"
#include "log_test_util.hpp"
#include "protocol/msg_sensor.hpp"

namespace {

using namespace imu::log;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string c; std::getline(in, c, ',');) out.push_back(c);
    return out;
}

struct ExportFixture : ::testing::Test {
    imu::test::TempDir dir;
    SyntheticTlogCounts counts;
    std::shared_ptr<const TlogFile> file;
    void SetUp() override {
        SyntheticTlogOptions o;
        o.seconds = 10;
        ASSERT_TRUE(writeSyntheticTlog(dir.file("e.tlog"), o, &counts));
        std::string error;
        file = TlogFile::open(dir.file("e.tlog"), error);
        ASSERT_TRUE(file) << error;
    }
};

TEST_F(ExportFixture, OneCsvPerMessageWithUnitsAndExpandedArrays) {
    const auto r = exportCsv(*file, dir.file("csv"));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.files.size(), 8u);  // the 7 streamed messages and PARAM_VALUE
    EXPECT_EQ(r.rows, counts.records);
    EXPECT_EQ(r.rowsPerMessage.at("RAW_IMU"), 1000u);
    EXPECT_EQ(r.rowsPerMessage.at("GPS_RAW_INT"), 50u);

    const auto att = lines(imu::test::readText(dir.file("csv/ATTITUDE.csv")));
    ASSERT_EQ(att.size(), 1001u);
    EXPECT_EQ(att[0],
              "time [s],unix_time [s],sysid,compid,time_boot_ms [ms],roll [rad],pitch [rad],"
              "yaw [rad],rollspeed [rad/s],pitchspeed [rad/s],yawspeed [rad/s]");
    const auto aq = lines(imu::test::readText(dir.file("csv/ATTITUDE_QUATERNION.csv")));
    EXPECT_NE(aq[0].find(",q1,q2,q3,q4,rollspeed [rad/s],"), std::string::npos) << aq[0];
    EXPECT_NE(aq[0].find("repr_offset_q[0],repr_offset_q[1],repr_offset_q[2],repr_offset_q[3]"),
              std::string::npos)
        << aq[0];
    const auto gps = lines(imu::test::readText(dir.file("csv/GPS_RAW_INT.csv")));
    EXPECT_NE(gps[0].find("lat [degE7],lon [degE7],alt [mm]"), std::string::npos) << gps[0];

    // Values of the RAW_IMU row at cycle 100 (t = 1.0 s + 1 ms from the first record).
    const auto raw = lines(imu::test::readText(dir.file("csv/RAW_IMU.csv")));
    const auto head = cells(raw[0]);
    const auto row = cells(raw[101]);
    ASSERT_EQ(head.size(), row.size());
    auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < head.size(); ++i)
            if (head[i] == name) return row[i];
        return std::string("?");
    };
    EXPECT_EQ(col("time_usec [us]"), "2000000");
    EXPECT_EQ(col("zacc"), "-256");
    EXPECT_EQ(col("zgyro"), "144");
    EXPECT_EQ(col("temperature [cdegC]"), "2500");
    EXPECT_EQ(col("sysid"), "1");
    const double t = std::stod(col("time [s]"));
    const double unix = std::stod(col("unix_time [s]"));
    EXPECT_NEAR(t, 1.00108, 1e-6);  // cycle 100 starts 1 ms in; RAW_IMU is its 5th frame
    EXPECT_NEAR(unix - t, double(file->startUs()) * 1e-6, 1e-5);
    // PARAM_VALUE's text field is quoted.
    const auto pv = lines(imu::test::readText(dir.file("csv/PARAM_VALUE.csv")));
    EXPECT_NE(pv[1].find("\"MAG_SX\""), std::string::npos) << pv[1];
    std::printf("RAW_IMU.csv:\n%s\n%s\n", raw[0].c_str(), raw[101].c_str());
}

TEST_F(ExportFixture, TimeRangeSelectsRecordsInclusive) {
    ExportRange range{2.0, 4.0};
    const auto [first, last] = recordsInRange(*file, range);
    EXPECT_GE(file->timeUs(first), file->startUs() + 2'000'000);
    EXPECT_LE(file->timeUs(last - 1), file->startUs() + 4'000'000);
    const auto r = exportCsv(*file, dir.file("range"), range);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(double(r.rowsPerMessage.at("RAW_IMU")), 200.0, 1.0);
    const auto raw = lines(imu::test::readText(dir.file("range/RAW_IMU.csv")));
    EXPECT_GE(std::stod(cells(raw[1])[0]), 2.0);
    EXPECT_LE(std::stod(cells(raw.back())[0]), 4.0);
    const auto none = exportCsv(*file, dir.file("none"), ExportRange{100.0, 200.0});
    EXPECT_EQ(none.rows, 0u);
}

TEST_F(ExportFixture, GpxIsWellFormedWithOnePointPerFix) {
    const auto r = exportGpx(*file, dir.file("track.gpx"));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.points, 50u);
    const std::string gpx = imu::test::readText(dir.file("track.gpx"));
    EXPECT_EQ(gpx.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\"", 0), 0u);
    EXPECT_NE(gpx.find("xmlns=\"http://www.topografix.com/GPX/1/1\""), std::string::npos);
    // Tags balance (a minimal well-formedness check).
    std::vector<std::string> stack;
    for (std::size_t i = gpx.find('<'); i != std::string::npos; i = gpx.find('<', i + 1)) {
        const std::size_t end = gpx.find('>', i);
        ASSERT_NE(end, std::string::npos);
        std::string tag = gpx.substr(i + 1, end - i - 1);
        if (tag[0] == '?') continue;
        if (tag[0] == '/') {
            ASSERT_FALSE(stack.empty());
            ASSERT_EQ(stack.back(), tag.substr(1));
            stack.pop_back();
        } else if (tag.back() != '/') {
            stack.push_back(tag.substr(0, tag.find(' ')));
        }
    }
    EXPECT_TRUE(stack.empty());
    std::size_t points = 0;
    for (std::size_t i = gpx.find("<trkpt "); i != std::string::npos;
         i = gpx.find("<trkpt ", i + 1))
        ++points;
    EXPECT_EQ(points, 50u);
    EXPECT_NE(gpx.find("<trkpt lat=\"52.0000000\" lon=\"4.0000000\"><ele>12.345</ele>"
                       "<time>2024-05-01T14:00:00.001Z</time>"),
              std::string::npos)
        << gpx.substr(0, 400);
}

TEST(Export, UnwritableTargetsAreReported) {
    imu::test::TempDir dir;
    ASSERT_TRUE(writeSyntheticTlog(dir.file("x.tlog"), SyntheticTlogOptions{1.0}));
    std::string error;
    const auto file = TlogFile::open(dir.file("x.tlog"), error);
    ASSERT_TRUE(file);
    imu::test::writeBytes(dir.file("plain"), {1});
    EXPECT_FALSE(exportCsv(*file, dir.file("plain") + "/csv").ok());
    EXPECT_FALSE(exportGpx(*file, dir.file("plain") + "/t.gpx").ok());
    if (std::filesystem::exists("/dev/full")) {
        EXPECT_FALSE(exportGpx(*file, "/dev/full").ok());
    }
}

}  // namespace
