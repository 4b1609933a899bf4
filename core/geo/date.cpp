#include "geo/date.hpp"

#include <charconv>
#include <string>

namespace imu::geo {

bool isLeapYear(int year) {
    return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int daysInMonth(int year, int month) {
    static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12) return 0;
    return month == 2 && isLeapYear(year) ? 29 : kDays[month - 1];
}

Result<CalendarDate> makeDate(int year, int month, int day) {
    if (year < 1 || year > 9999)
        return Result<CalendarDate>::failure("year " + std::to_string(year) +
                                             " is out of range 1..9999");
    if (month < 1 || month > 12)
        return Result<CalendarDate>::failure("month " + std::to_string(month) +
                                             " is out of range 1..12");
    const int last = daysInMonth(year, month);
    if (day < 1 || day > last)
        return Result<CalendarDate>::failure("day " + std::to_string(day) + " is out of range 1.." +
                                             std::to_string(last) + " for " + std::to_string(year) +
                                             "-" + std::to_string(month));
    return Result<CalendarDate>::success(CalendarDate{year, month, day});
}

namespace {
// Parses [minDigits, maxDigits] decimal digits at text[pos...]; advances pos.
bool parseField(std::string_view text, size_t& pos, int minDigits, int maxDigits, int& out) {
    size_t end = pos;
    while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
    const int digits = static_cast<int>(end - pos);
    if (digits < minDigits || digits > maxDigits) return false;
    std::from_chars(text.data() + pos, text.data() + end, out);
    pos = end;
    return true;
}
}  // namespace

Result<CalendarDate> parseIsoDate(std::string_view text) {
    const auto bad = [&] {
        return Result<CalendarDate>::failure("date '" + std::string(text) +
                                             "' is not of the form YYYY-MM-DD");
    };
    int year = 0, month = 0, day = 0;
    size_t pos = 0;
    if (!parseField(text, pos, 4, 4, year)) return bad();
    if (pos >= text.size() || text[pos++] != '-') return bad();
    if (!parseField(text, pos, 1, 2, month)) return bad();
    if (pos >= text.size() || text[pos++] != '-') return bad();
    if (!parseField(text, pos, 1, 2, day)) return bad();
    if (pos != text.size()) return bad();
    auto date = makeDate(year, month, day);
    if (!date)
        return Result<CalendarDate>::failure("date '" + std::string(text) + "': " + date.error());
    return date;
}

double decimalYear(const CalendarDate& date) {
    int dayOfYear = date.day;
    for (int m = 1; m < date.month; ++m) dayOfYear += daysInMonth(date.year, m);
    const double daysInYear = isLeapYear(date.year) ? 366.0 : 365.0;
    return date.year + (dayOfYear - 1) / daysInYear;
}

Result<double> decimalYear(int year, int month, int day) {
    const auto date = makeDate(year, month, day);
    if (!date) return Result<double>::failure(date.error());
    return Result<double>::success(decimalYear(*date));
}

}  // namespace imu::geo
