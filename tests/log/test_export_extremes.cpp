// Export of values at the ends of their types: 64-bit integers come out exactly (they used to go
// through a double, and 0xFFFFFFFFFFFFFFFF became 0 by an undefined cast), and a time range far
// beyond the log (--from 1e300) selects nothing instead of overflowing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "log/tlog_export.hpp"
#include "log/tlog_writer.hpp"
#include "log_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"

namespace {

using namespace imu::log;
namespace mav = imu::mavlink;

template <typename M>
void writeFrame(TlogWriter& writer, std::uint64_t timeUs, const M& msg) {
    std::array<std::uint8_t, mav::kMaxFrameLength> frame{};
    const std::size_t n = mav::encodeFrame(msg, {}, frame);
    ASSERT_GT(n, 0u);
    writer.write(timeUs, std::span<const std::uint8_t>(frame.data(), n));
}

std::string secondLine(const std::string& text) {
    const auto a = text.find('\n');
    const auto b = text.find('\n', a + 1);
    return text.substr(a + 1, b - a - 1);
}

struct ExtremesFixture : ::testing::Test {
    imu::test::TempDir dir;
    std::shared_ptr<const TlogFile> file;
    void SetUp() override {
        TlogWriter writer;
        ASSERT_TRUE(writer.open(dir.file("x.tlog"))) << writer.lastError();
        mav::msg::RawImu imu;
        imu.timeUsec = std::numeric_limits<std::uint64_t>::max();
        imu.xacc = -32768;
        writeFrame(writer, 1700000000000000, imu);
        mav::msg::Timesync sync;
        sync.tc1 = std::numeric_limits<std::int64_t>::min();
        sync.ts1 = std::numeric_limits<std::int64_t>::max();
        writeFrame(writer, 1700000000100000, sync);
        writer.close();
        std::string error;
        file = TlogFile::open(dir.file("x.tlog"), error);
        ASSERT_TRUE(file) << error;
    }
};

TEST_F(ExtremesFixture, SixtyFourBitIntegersAreExportedExactly) {
    const auto r = exportCsv(*file, dir.file("csv"));
    ASSERT_TRUE(r.ok()) << r.error;
    const std::string imuRow = secondLine(imu::test::readText(dir.file("csv/RAW_IMU.csv")));
    EXPECT_NE(imuRow.find(",18446744073709551615,-32768,"), std::string::npos) << imuRow;
    const std::string syncRow = secondLine(imu::test::readText(dir.file("csv/TIMESYNC.csv")));
    EXPECT_NE(syncRow.find(",-9223372036854775808,9223372036854775807"), std::string::npos)
        << syncRow;
}

TEST_F(ExtremesFixture, RangesFarBeyondTheLogAreSaturatedNotOverflowed) {
    const auto all = recordsInRange(*file, {0.0, 1e300});
    EXPECT_EQ(all.first, 0u);
    EXPECT_EQ(all.second, 2u);
    const auto none = recordsInRange(*file, {1e300, std::nullopt});
    EXPECT_EQ(none.first, none.second);
    const auto infinite = recordsInRange(*file, {-INFINITY, INFINITY});
    EXPECT_EQ(infinite.second - infinite.first, 2u);
    const auto nan = recordsInRange(*file, {NAN, NAN});
    EXPECT_LE(nan.first, nan.second);
    const auto r = exportCsv(*file, dir.file("late"), {1e300, std::nullopt});
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.rows, 0u);
}

}  // namespace
