// CSV readers and writers: formats, robustness, error messages naming line and column.
#include <gtest/gtest.h>

#include <sstream>

#include "io/imu_csv.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"

using namespace imu;
using namespace imu::io;

namespace {

ImuCsvData parse(const std::string& text) {
    std::istringstream in(text);
    return readImuCsv(in);
}

const char* kHeader = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";

TEST(ImuCsv, ReadsWithAndWithoutHeader) {
    const std::string row = "0.01,0.1,0.2,0.3,0,0,-9.8,30,1,25\n";
    for (const std::string& text : {std::string(kHeader) + row, row}) {
        const ImuCsvData d = parse(text);
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_EQ(d.samples.size(), 1u);
        EXPECT_EQ(d.layout, ImuCsvLayout::Full);
        EXPECT_DOUBLE_EQ(d.samples[0].t, 0.01);
        EXPECT_DOUBLE_EQ(d.samples[0].gyro[2], 0.3);
        EXPECT_DOUBLE_EQ(d.samples[0].accel[2], -9.8);
        EXPECT_DOUBLE_EQ(d.samples[0].mag[0], 30);
        EXPECT_TRUE(d.samples[0].gyroValid && d.samples[0].accelValid && d.samples[0].magValid);
    }
}

TEST(ImuCsv, HeaderColumnsMatchedByName) {
    const ImuCsvData d = parse("mx,my,mz,t\n1,2,3,0.5\n");
    ASSERT_TRUE(d.ok()) << d.error();
    EXPECT_EQ(d.layout, ImuCsvLayout::MagOnly);
    EXPECT_DOUBLE_EQ(d.samples[0].t, 0.5);
    EXPECT_DOUBLE_EQ(d.samples[0].mag[2], 3);
    EXPECT_FALSE(d.samples[0].gyroValid);
    EXPECT_TRUE(d.samples[0].magValid);
}

TEST(ImuCsv, MagnetometerOnlyLayout) {
    const ImuCsvData d = parse("0,10,20,30\n0.1,11,21,31\n");
    ASSERT_TRUE(d.ok()) << d.error();
    EXPECT_EQ(d.layout, ImuCsvLayout::MagOnly);
    ASSERT_EQ(d.samples.size(), 2u);
    EXPECT_DOUBLE_EQ(d.samples[1].mag[1], 21);
}

TEST(ImuCsv, ToleratesCrlfBlankLinesCommentsAndTrailingCommas) {
    const ImuCsvData d = parse(
        "t,gx,gy,gz,ax,ay,az,mx,my,mz,\r\n\r\n# comment\n0,1,2,3,4,5,6,7,8,9,\r\n   \n"
        "0.01, 1 ,2,3,4,5,6,7,8,9\r\n");
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_EQ(d.samples.size(), 2u);
    EXPECT_DOUBLE_EQ(d.samples[1].gyro[0], 1);
    EXPECT_DOUBLE_EQ(d.samples[1].mag[2], 9);
}

TEST(ImuCsv, NotANumberNamesLineAndColumn) {
    const ImuCsvData d =
        parse(std::string(kHeader) + "0,0,0,0,0,0,-9.8,1,2,3\n0.01,0,0,0,0,abc,-9.8,1,2,3\n");
    EXPECT_FALSE(d.ok());
    EXPECT_EQ(d.diagnostics.errorCount, 1u);
    EXPECT_EQ(d.error(), "line 3: column 'ay': 'abc' is not a number");
    EXPECT_EQ(d.samples.size(), 1u);  // the good row is kept, the bad one skipped
}

TEST(ImuCsv, NanAndInfinityAreRejected) {
    const ImuCsvData d = parse("0,nan,0,0,0,0,-9.8,1,2,3\n0.01,0,0,0,0,0,inf,1,2,3\n");
    EXPECT_EQ(d.diagnostics.errorCount, 2u);
    EXPECT_EQ(d.diagnostics.messages[0], "line 1: column 'gx': 'nan' is not a finite number");
    EXPECT_EQ(d.diagnostics.messages[1], "line 2: column 'az': 'inf' is not a finite number");
    EXPECT_TRUE(d.samples.empty());
}

TEST(ImuCsv, TruncatedLastLineIsReported) {
    const ImuCsvData d = parse(std::string(kHeader) + "0,0,0,0,0,0,-9.8,1,2,3\n0.01,0,0,0,0,0");
    EXPECT_EQ(d.samples.size(), 1u);
    EXPECT_EQ(d.error(), "line 3: truncated last line (6 of 10 fields)");
    // A complete last line without newline is fine.
    EXPECT_TRUE(parse("0,0,0,0,0,0,-9.8,1,2,3").ok());
    // A last line cut inside a number.
    const ImuCsvData cut = parse("0,0,0,0,0,0,-9.8,1,2,3\n0.01,0,0,0,0,0,-9.8,1,2,3e");
    EXPECT_EQ(cut.error(), "line 2: column 'mz': '3e' is not a number (truncated last line?)");
}

TEST(ImuCsv, WrongFieldCountAndUnknownHeader) {
    EXPECT_EQ(parse("0,1,2,3,4\n").error(),
              "line 1: expected t,gx,gy,gz,ax,ay,az,mx,my,mz or t,mx,my,mz but found 5 fields");
    EXPECT_EQ(parse(std::string(kHeader) + "0,1,2\n").error(),
              "line 2: expected 10 fields, found 3");
    const ImuCsvData bad = parse("t,gx,gy,gz,ax,ay,az,mx,my,speed\n0,1,2,3,4,5,6,7,8,9\n");
    EXPECT_EQ(
        bad.error(),
        "line 1: unknown column 'speed' (expected t,gx,gy,gz,ax,ay,az,mx,my,mz or t,mx,my,mz)");
    EXPECT_TRUE(bad.samples.empty());
}

TEST(ImuCsv, EmptySensorGroupMeansNoReading) {
    const ImuCsvData d = parse("0,0.1,0.2,0.3,0,0,-9.8,,,\n0.01,0.1,0.2,0.3,0,0,-9.8,1,,3\n");
    ASSERT_EQ(d.samples.size(), 1u);
    EXPECT_FALSE(d.samples[0].magValid);
    EXPECT_TRUE(d.samples[0].gyroValid);
    EXPECT_EQ(d.error(), "line 2: column 'my' is empty while the other axes are not");
}

TEST(ImuCsv, ErrorsAreCountedBeyondTheKeptMessages) {
    std::string text;
    for (int i = 0; i < 50; ++i) text += "x0,0,0,0,0,0,0,0,0,0\n";
    const ImuCsvData d = parse("0,0,0,0,0,0,0,0,0,0\n" + text);
    EXPECT_EQ(d.diagnostics.errorCount, 50u);
    EXPECT_EQ(d.diagnostics.messages.size(), CsvDiagnostics::kMaxMessages);
}

TEST(ImuCsv, WriterRoundTrip) {
    std::ostringstream out;
    ImuCsvWriter w(out);
    ImuSample<double> s;
    s.t = 1.25;
    s.gyro = quat::Vec3<double>(0.0123456789, -1, 2);
    s.accel = quat::Vec3<double>(0.1, 0.2, -units::kStandardGravity);
    s.mag = quat::Vec3<double>(38.77, -1.18, 24.15);
    w.write(s);
    s.t = 1.26;
    s.magValid = false;
    w.write(s);
    const ImuCsvData d = parse(out.str());
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_EQ(d.samples.size(), 2u);
    EXPECT_NEAR(d.samples[0].gyro[0], 0.0123456789, 1e-12);
    EXPECT_NEAR(d.samples[0].accel[2], -units::kStandardGravity, 1e-9);
    EXPECT_TRUE(d.samples[0].magValid);
    EXPECT_FALSE(d.samples[1].magValid);
}

TEST(ImuCsv, MissingFileIsAnError) {
    const ImuCsvData d = readImuCsvFile("/nonexistent/imu.csv");
    EXPECT_FALSE(d.ok());
    EXPECT_EQ(d.error(), "cannot open '/nonexistent/imu.csv'");
}

TEST(AttitudeCsv, WriteAndReadBackInNedAndEnu) {
    const quat::Quat<double> q = quat::fromEuler(0.1, -0.4, 2.0);
    for (EarthFrame frame : {EarthFrame::Ned, EarthFrame::Enu}) {
        std::ostringstream att, truth;
        AttitudeCsvWriter(att, frame).write(0.5, q);
        TruthCsvWriter(truth, frame).write(0.5, q);
        std::istringstream ain(att.str()), tin(truth.str());
        const AttitudeCsvData a = readAttitudeCsv(ain), t = readAttitudeCsv(tin);
        ASSERT_TRUE(a.ok()) << a.error();
        ASSERT_TRUE(t.ok()) << t.error();
        const quat::Quat<double> expected = frames::toFrame(q, frame);
        EXPECT_LT(quat::angleBetween(a.rows[0].q, expected), 1e-7);
        EXPECT_LT(quat::angleBetween(t.rows[0].q, expected), 1e-7);
        const Euler<double> e = quat::toEuler(expected);
        EXPECT_NEAR(a.rows[0].yaw, e.yaw, 1e-8);
        EXPECT_NEAR(t.rows[0].roll, e.roll, 1e-8);
    }
    std::ostringstream att;
    AttitudeCsvWriter(att, EarthFrame::Ned).write(0, q);
    EXPECT_EQ(att.str().substr(0, att.str().find('\n')), "t,qw,qx,qy,qz,roll,pitch,yaw");
}

TEST(AttitudeCsv, BadQuaternionIsReported) {
    std::istringstream in("t,qw,qx,qy,qz\n0,1,0,0,0\n0.1,0,0,0,0\n0.2,1,0,x,0\n");
    const AttitudeCsvData d = readAttitudeCsv(in);
    EXPECT_EQ(d.rows.size(), 1u);
    EXPECT_EQ(d.diagnostics.errorCount, 2u);
    EXPECT_EQ(d.diagnostics.messages[0].rfind("line 3: quaternion norm", 0), 0u);
    EXPECT_EQ(d.diagnostics.messages[1], "line 4: column 'qy': 'x' is not a number");
}

}  // namespace
