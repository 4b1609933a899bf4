#pragma once
// Calendar dates for the magnetic model: "YYYY-MM-DD" parsing and decimal years.
#include <string_view>

#include "geo/result.hpp"

namespace imu::geo {

struct CalendarDate {
    int year = 0;
    int month = 0;  // 1..12
    int day = 0;    // 1..days in month
};

bool isLeapYear(int year);
int daysInMonth(int year, int month);  // 0 when month is out of range

// Validates the date (month 1..12, day within the month, year 1..9999).
Result<CalendarDate> makeDate(int year, int month, int day);
// Strict "YYYY-MM-DD" (also accepts one-digit month/day: "2026-1-5").
Result<CalendarDate> parseIsoDate(std::string_view text);

// NOAA's convention (WMM software): year + (day of year - 1) / days in year. 2025-01-01 -> 2025.0.
double decimalYear(const CalendarDate& date);
Result<double> decimalYear(int year, int month, int day);

}  // namespace imu::geo
