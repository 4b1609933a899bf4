#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

#include "protocol/mavlink.hpp"

using namespace imu::mavlink;

TEST(Crc, CheckValueOf123456789) {
    EXPECT_EQ(crc16(std::string_view("123456789")), 0x6F91);
    static_assert(crc16(std::string_view("123456789")) == 0x6F91);
}

TEST(Crc, AccumulatingInPiecesEqualsOneRun) {
    std::uint16_t crc = crcAccumulate(std::string_view("1234"), kCrcInit);
    crc = crcAccumulate(std::string_view("56789"), crc);
    EXPECT_EQ(crc, 0x6F91);
}

struct Expected {
    std::uint32_t id;
    std::uint8_t crcExtra;
    std::uint8_t minLength;
    std::uint8_t maxLength;
};

// From the reference table (MAVLink common.xml / ardupilotmega.xml, cross-checked against the C
// library); the project's values are derived from its field lists, never typed in.
constexpr Expected kReference[] = {
    {0, 50, 9, 9},     {1, 124, 31, 43},  {20, 214, 20, 20}, {21, 159, 2, 2},   {22, 220, 25, 25},
    {23, 168, 23, 23}, {24, 24, 30, 52},  {26, 170, 22, 24}, {27, 144, 26, 29}, {30, 39, 28, 28},
    {31, 246, 32, 48}, {76, 152, 33, 33}, {77, 143, 3, 10},  {105, 93, 62, 63}, {111, 34, 16, 18},
    {191, 92, 27, 27}, {192, 36, 44, 54}, {252, 44, 18, 18}, {253, 83, 51, 54},
};

TEST(CrcExtra, DerivedFromFieldListsMatchesTheReference) {
    ASSERT_EQ(kMessageTable.size(), std::size(kReference));
    for (const Expected& e : kReference) {
        const MessageInfo* info = findMessage(e.id);
        ASSERT_NE(info, nullptr) << "message " << e.id;
        EXPECT_EQ(info->crcExtra, e.crcExtra) << info->name;
        EXPECT_EQ(info->minLength, e.minLength) << info->name;
        EXPECT_EQ(info->maxLength, e.maxLength) << info->name;
    }
}

TEST(CrcExtra, IsAvailableAtCompileTime) {
    static_assert(msg::Heartbeat::crcExtra == 50);
    static_assert(msg::Statustext::crcExtra == 83);
    static_assert(msg::MagCalProgress::crcExtra == 92);
    static_assert(findMessage(30)->crcExtra == 39);
    static_assert(findMessage(2) == nullptr);
    EXPECT_EQ(messageName(31), "ATTITUDE_QUATERNION");
    EXPECT_EQ(messageName(4242), "");
}

TEST(CrcExtra, DependsOnFieldNamesTypesAndArrayLengths) {
    // The recipe of the reference: "NAME " then "type name " per base field, array length byte.
    std::uint16_t crc = crcAccumulate(std::string_view("PARAM_REQUEST_LIST "), kCrcInit);
    crc = crcAccumulate(std::string_view("uint8_t target_system uint8_t target_component "), crc);
    EXPECT_EQ(static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8)), 159);

    crc = crcAccumulate(std::string_view("STATUSTEXT uint8_t severity char text "), kCrcInit);
    crc = crcAccumulate(std::uint8_t{50}, crc);
    EXPECT_EQ(static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8)), 83);
}
