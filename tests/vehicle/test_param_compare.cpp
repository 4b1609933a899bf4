// compareParameters: a file against the device's values (the GUI editor's Load, CLI load/diff).
#include <gtest/gtest.h>

#include "vehicle/param_compare.hpp"

namespace {

using namespace imu::vehicle;

TEST(ParamCompare, SameDifferUnknownAndNotInFile) {
    std::map<std::string, ParameterEntry> device;
    device["MAG_SX"] = {1.0f, 9, 0, 1.0};
    device["MAG_BX"] = {12.5f, 9, 3, 1.0};
    device["SR_GPS"] = {1.0f, 4, 20, 1.0};  // another MAV_PARAM_TYPE
    const std::vector<ParameterFileEntry> file = {
        {"MAG_BX", 0.0f, 9}, {"MAG_SX", 1.0f, 9}, {"MAG_QQ", 2.0f, 9}, {"SR_GPS", 0.0f, 9}};
    const auto c = compareParameters(file, device);
    EXPECT_EQ(c.same, std::vector<std::string>{"MAG_SX"});
    ASSERT_EQ(c.differ.size(), 2u);
    EXPECT_EQ(c.differ[0].name, "MAG_BX");  // file order
    EXPECT_FLOAT_EQ(c.differ[0].device, 12.5f);
    EXPECT_FLOAT_EQ(c.differ[0].file, 0.0f);
    EXPECT_EQ(c.differ[1].name, "SR_GPS");
    EXPECT_EQ(c.differ[1].type, 4);  // a set carries the device's type, not the file's
    EXPECT_EQ(c.unknown, std::vector<std::string>{"MAG_QQ"});
    EXPECT_TRUE(c.notInFile.empty());

    const auto partial = compareParameters({{"MAG_SX", 1.0f, 9}}, device);
    EXPECT_EQ(partial.notInFile, (std::vector<std::string>{"MAG_BX", "SR_GPS"}));
}

}  // namespace
