#include <gtest/gtest.h>

#include <cstdio>

#include "vehicle/param_file.hpp"

using namespace imu::vehicle;

TEST(ParamFile, SaveThenLoadRoundTrips) {
    const std::string path = ::testing::TempDir() + "/params.txt";
    std::string error;
    ASSERT_TRUE(saveParameterFile(path, {{"MAG_DEC", 0.0209f, 9}, {"GPS_BAUD", 9600, 6}}, error))
        << error;
    const auto r = loadParameterFile(path);
    ASSERT_TRUE(r.errors.empty());
    ASSERT_EQ(r.entries.size(), 2u);
    EXPECT_EQ(r.entries[0].name, "MAG_DEC");
    EXPECT_FLOAT_EQ(r.entries[0].value, 0.0209f);
    EXPECT_EQ(r.entries[1].type, 6);
    std::remove(path.c_str());
}

TEST(ParamFile, BadLinesAreNamedAndSkipped) {
    const auto r = parseParameterText("MAG_DEC 0.1\nGARBAGE\nX nan\n1 1 Y 2 99\n# c\n", "p.txt");
    ASSERT_EQ(r.entries.size(), 1u);
    ASSERT_EQ(r.errors.size(), 3u);
    EXPECT_NE(r.errors[0].find("p.txt:2"), std::string::npos);
    EXPECT_NE(r.errors[2].find("type"), std::string::npos);
}

TEST(ParamFile, MissingFileSaysSo) {
    const auto r = loadParameterFile("/nonexistent/params.txt");
    EXPECT_FALSE(r.opened);
    ASSERT_EQ(r.errors.size(), 1u);
}
