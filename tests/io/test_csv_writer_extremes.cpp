// The CSV writers with values of any size: the fuzzing trial's row (accepted by the reader) made
// ImuCsvWriter's offset pass its 320-byte buffer (n += snprintf(buf + n, sizeof buf - n, ...));
// every writer now writes the whole row, which reads back to the same numbers.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "io/imu_csv.hpp"
#include "io/sim_csv.hpp"
#include "io/text_format.hpp"

using namespace imu;
using namespace imu::io;

namespace {

TEST(CsvWriterExtremes, FuzzedRowRoundTripsWhole) {
    std::istringstream in(
        "1e300,-1.23456789e+300,-1.23456789e+300,-1.23456789e+300,0,0,-9.8,20,0,45\n");
    const ImuCsvData d = readImuCsv(in);
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_EQ(d.samples.size(), 1u);
    std::ostringstream out;
    ImuCsvWriter writer(out);
    writer.write(d.samples[0]);
    const std::string text = out.str();
    EXPECT_GT(text.size(), 320u);  // "%.6f" of 1e300 is 301 digits and 6 decimals
    std::istringstream back(text);
    const ImuCsvData again = readImuCsv(back);
    ASSERT_TRUE(again.ok()) << again.error();
    ASSERT_EQ(again.samples.size(), 1u);
    const auto& s = again.samples[0];
    EXPECT_DOUBLE_EQ(s.t, 1e300);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(s.gyro[i], -1.23456789e+300);
    EXPECT_DOUBLE_EQ(s.accel[2], -9.8);
    EXPECT_DOUBLE_EQ(s.mag[2], 45);
}

TEST(CsvWriterExtremes, LargestDoublesInEveryColumnAreWrittenWhole) {
    ImuSample<double> s;
    s.t = -1.7976931348623157e308;
    s.gyro = quat::Vec3<double>::Constant(-1.7976931348623157e308);
    s.accel = quat::Vec3<double>::Constant(1.7976931348623157e308);
    s.mag = quat::Vec3<double>::Constant(-1.7976931348623157e308);
    s.gyroValid = s.accelValid = s.magValid = true;
    std::ostringstream out;
    ImuCsvWriter(out, false).write(s);
    std::istringstream back(out.str());
    const ImuCsvData d = readImuCsv(back);
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_EQ(d.samples.size(), 1u);
    EXPECT_DOUBLE_EQ(d.samples[0].t, s.t);  // "%.6f": every digit
    // "%.9g": 9 significant digits (half a unit of the 9th: at most 5e-9 relative).
    EXPECT_NEAR(d.samples[0].accel[1] / 1.7976931348623157e308, 1.0, 5e-9);
    EXPECT_NEAR(d.samples[0].gyro[0] / -1.7976931348623157e308, 1.0, 5e-9);
}

TEST(CsvWriterExtremes, AttitudeTruthAndSimWritersKeepHugeTimes) {
    const double t = 1e300;
    std::ostringstream att, truth, counts, gps;
    AttitudeCsvWriter(att, EarthFrame::Ned, false).write(t, quat::identity<double>());
    TruthCsvWriter(truth, EarthFrame::Ned, false).write(t, quat::identity<double>());
    CountsCsvWriter(counts, false).write(t, sim::RawCounts{});
    sim::GpsFix fix;
    fix.t = t;
    GpsCsvWriter(gps, false).write(fix);
    for (const std::string& row : {att.str(), truth.str(), counts.str(), gps.str()}) {
        ASSERT_GT(row.size(), 308u) << row;
        EXPECT_EQ(row.substr(0, 4), "1000") << row;
        EXPECT_EQ(row.find(".000000,"), 301u) << row;
        EXPECT_EQ(row.back(), '\n');
    }
    std::istringstream back(att.str());
    const AttitudeCsvData d = readAttitudeCsv(back);
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_EQ(d.rows.size(), 1u);
    EXPECT_DOUBLE_EQ(d.rows[0].t, t);
}

TEST(TextFormat, AppendsShortAndLongTextWhole) {
    std::string out = "x";
    appendFormatted(out, ",%d", 42);
    EXPECT_EQ(out, "x,42");
    appendFormatted(out, ",%s", std::string(1000, 'a').c_str());
    EXPECT_EQ(out.size(), 1005u);
    EXPECT_EQ(out.back(), 'a');
    appendFormatted(out, "%s", "");
    EXPECT_EQ(out.size(), 1005u);
}

}  // namespace
