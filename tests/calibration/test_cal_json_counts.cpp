// Counts in a calibration JSON are whole numbers within their type, checked before the cast:
// "gain":1e300 and "total":1e20 were cast to size_t (undefined behaviour) by the fuzzing trial.
#include <gtest/gtest.h>

#include <string>

#include "calibration/cal_json.hpp"

namespace imu::calibration {
namespace {

std::string fileWith(const std::string& from, const std::string& to) {
    CalibrationFile f;
    f.magGain = 1;
    f.result.totalSamples = 12;
    f.result.coverageCells = 34;
    std::string s = writeCalibrationJson(f);
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

TEST(CalJsonCounts, UnchangedFileReadsBack) {
    const auto r = readCalibrationJson(fileWith("\"gain\":1", "\"gain\":1"));
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->magGain, 1);
    EXPECT_EQ(r->result.totalSamples, 12u);
    EXPECT_EQ(r->result.coverageCells, 34);
}

TEST(CalJsonCounts, OutOfRangeCountsAreRefusedWithThePath) {
    struct Case {
        std::string from, to, path;
    };
    const Case cases[] = {
        {"\"gain\":1", "\"gain\":1e300", "$.gain: expected a whole number from 0 to 7"},
        {"\"gain\":1", "\"gain\":8", "$.gain: expected a whole number from 0 to 7"},
        {"\"gain\":1", "\"gain\":-1", "$.gain"},
        {"\"gain\":1", "\"gain\":1.5", "$.gain"},
        {"\"total\":12", "\"total\":1e20", "$.result.samples.total: expected a whole number"},
        {"\"total\":12", "\"total\":1e300", "$.result.samples.total"},
        {"\"cells\":34", "\"cells\":3e9", "$.result.coverage.cells"},
    };
    for (const Case& c : cases) {
        const auto r = readCalibrationJson(fileWith(c.from, c.to));
        ASSERT_FALSE(r.ok()) << c.to;
        EXPECT_NE(r.error().find(c.path), std::string::npos) << c.to << ": " << r.error();
    }
}

TEST(CalJsonCounts, LargestCountsAreKept) {
    const auto r = readCalibrationJson(
        fileWith("\"total\":12", "\"total\":9007199254740992"));  // 2^53, exact in a double
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->result.totalSamples, 9007199254740992u);
    const auto g = readCalibrationJson(fileWith("\"gain\":1", "\"gain\":7"));
    ASSERT_TRUE(g.ok()) << g.error();
    EXPECT_EQ(g->magGain, 7);
}

}  // namespace
}  // namespace imu::calibration
