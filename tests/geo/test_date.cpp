#include <gtest/gtest.h>

#include "geo/date.hpp"

using namespace imu::geo;

TEST(Date, ParsesIsoDates) {
    const auto d = parseIsoDate("2026-12-13");
    ASSERT_TRUE(d.ok()) << d.error();
    EXPECT_EQ(d->year, 2026);
    EXPECT_EQ(d->month, 12);
    EXPECT_EQ(d->day, 13);
    EXPECT_TRUE(parseIsoDate("2028-2-29").ok());
}

TEST(Date, RejectsMalformedAndImpossibleDates) {
    for (const char* bad : {"", "2026", "2026-12", "2026/12/13", "26-12-13", "2026-12-13x",
                            "2026-013-01", " 2026-12-13", "2026--1-01", "2026-00-10", "2026-13-01",
                            "2026-02-29", "2026-04-31", "2026-01-00"}) {
        const auto d = parseIsoDate(bad);
        EXPECT_FALSE(d.ok()) << "'" << bad << "' accepted";
        if (!d.ok()) {
            EXPECT_NE(d.error().find(bad), std::string::npos) << d.error();
        }
    }
    EXPECT_NE(parseIsoDate("2026-02-29").error().find("out of range 1..28"), std::string::npos);
}

TEST(Date, DecimalYearFollowsNoaa) {
    EXPECT_DOUBLE_EQ(*decimalYear(2025, 1, 1), 2025.0);
    EXPECT_DOUBLE_EQ(*decimalYear(2025, 7, 2), 2025.0 + 182.0 / 365.0);
    EXPECT_DOUBLE_EQ(*decimalYear(2028, 12, 31), 2028.0 + 365.0 / 366.0);
    EXPECT_DOUBLE_EQ(*decimalYear(2026, 12, 13), 2026.0 + 346.0 / 365.0);
    EXPECT_FALSE(decimalYear(2026, 2, 29).ok());
    EXPECT_TRUE(isLeapYear(2000));
    EXPECT_FALSE(isLeapYear(2100));
    EXPECT_EQ(daysInMonth(2028, 2), 29);
    EXPECT_EQ(daysInMonth(2028, 13), 0);
}
