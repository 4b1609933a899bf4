#pragma once
// Field parsers for NMEA 0183 sentences: no strtod (newlib's allocates), no locale. Each returns
// Empty for an empty field (legal everywhere in NMEA), Bad for anything it cannot read.
#include <cstddef>
#include <cstdint>

namespace imu::fw::gps {

struct Field {
    const char* text{nullptr};
    uint8_t length{0};
    bool empty() const { return length == 0; }
    char first() const { return length > 0 ? text[0] : '\0'; }
};

enum class FieldResult : uint8_t { Ok, Empty, Bad };

// Unsigned decimal integer.
inline FieldResult parseUnsigned(const Field& f, uint32_t& out) {
    if (f.empty()) return FieldResult::Empty;
    uint32_t value = 0;
    for (uint8_t i = 0; i < f.length; ++i) {
        const char c = f.text[i];
        if (c < '0' || c > '9' || value > 429496728u) return FieldResult::Bad;
        value = value * 10 + static_cast<uint32_t>(c - '0');
    }
    out = value;
    return FieldResult::Ok;
}

// Signed decimal as mantissa * 10^-decimals (at most 9 decimals kept, the rest truncated).
inline FieldResult parseFixedPoint(const Field& f, int64_t& mantissa, int& decimals) {
    if (f.empty()) return FieldResult::Empty;
    uint8_t i = 0;
    bool negative = false;
    if (f.text[0] == '-' || f.text[0] == '+') {
        negative = f.text[0] == '-';
        i = 1;
    }
    int64_t value = 0;
    int places = 0;
    bool dot = false, digits = false;
    for (; i < f.length; ++i) {
        const char c = f.text[i];
        if (c == '.') {
            if (dot) return FieldResult::Bad;
            dot = true;
            continue;
        }
        if (c < '0' || c > '9') return FieldResult::Bad;
        digits = true;
        if (dot && places >= 9) continue;
        if (value > 99999999999LL) return FieldResult::Bad;
        value = value * 10 + (c - '0');
        if (dot) ++places;
    }
    if (!digits) return FieldResult::Bad;
    mantissa = negative ? -value : value;
    decimals = places;
    return FieldResult::Ok;
}

inline FieldResult parseReal(const Field& f, float& out) {
    int64_t mantissa = 0;
    int decimals = 0;
    const FieldResult r = parseFixedPoint(f, mantissa, decimals);
    if (r != FieldResult::Ok) return r;
    // Single precision throughout (no soft double on the MCU): 10^decimals (at most 10^9) is
    // exact in a float, so the value is rounded twice at most, once per operation.
    float scale = 1;
    for (int k = 0; k < decimals; ++k) scale *= 10;
    out = static_cast<float>(mantissa) / scale;
    return FieldResult::Ok;
}

// ddmm.mmmm (latitude, 2 degree digits) or dddmm.mmmm (longitude, 3) with its hemisphere
// letter, to degrees * 1e7 (exact to the field's resolution).
inline FieldResult parseCoordinate(const Field& value, const Field& hemisphere, int degreeDigits,
                                   int32_t& outE7) {
    if (value.empty() && hemisphere.empty()) return FieldResult::Empty;
    if (value.empty() || hemisphere.length != 1) return FieldResult::Bad;
    uint8_t integerDigits = 0;
    while (integerDigits < value.length && value.text[integerDigits] != '.') ++integerDigits;
    if (integerDigits != degreeDigits + 2) return FieldResult::Bad;
    int64_t degrees = 0, minutesE7 = 0;
    for (uint8_t i = 0; i < integerDigits; ++i) {
        const char c = value.text[i];
        if (c < '0' || c > '9') return FieldResult::Bad;
        if (i < degreeDigits)
            degrees = degrees * 10 + (c - '0');
        else
            minutesE7 = minutesE7 * 10 + (c - '0');
    }
    minutesE7 *= 10000000;
    int64_t scale = 1000000;
    for (uint8_t i = static_cast<uint8_t>(integerDigits + 1); i < value.length; ++i) {
        const char c = value.text[i];
        if (c < '0' || c > '9') return FieldResult::Bad;
        minutesE7 += (c - '0') * scale;
        scale /= 10;
    }
    if (minutesE7 >= 60LL * 10000000) return FieldResult::Bad;
    int64_t e7 = degrees * 10000000 + (minutesE7 + 30) / 60;
    const char h = hemisphere.text[0];
    const bool latitude = degreeDigits == 2;
    if (latitude ? (h != 'N' && h != 'S') : (h != 'E' && h != 'W')) return FieldResult::Bad;
    if (h == 'S' || h == 'W') e7 = -e7;
    const int64_t limit = latitude ? 900000000LL : 1800000000LL;
    if (e7 > limit || e7 < -limit) return FieldResult::Bad;
    outE7 = static_cast<int32_t>(e7);
    return FieldResult::Ok;
}

struct UtcTime {
    uint8_t hour{0}, minute{0}, second{0};
    uint16_t millisecond{0};
};

// hhmmss or hhmmss.sss
inline FieldResult parseTime(const Field& f, UtcTime& out) {
    if (f.empty()) return FieldResult::Empty;
    if (f.length < 6) return FieldResult::Bad;
    uint8_t d[6];
    for (int i = 0; i < 6; ++i) {
        if (f.text[i] < '0' || f.text[i] > '9') return FieldResult::Bad;
        d[i] = static_cast<uint8_t>(f.text[i] - '0');
    }
    UtcTime t;
    t.hour = static_cast<uint8_t>(d[0] * 10 + d[1]);
    t.minute = static_cast<uint8_t>(d[2] * 10 + d[3]);
    t.second = static_cast<uint8_t>(d[4] * 10 + d[5]);
    if (t.hour > 23 || t.minute > 59 || t.second > 60) return FieldResult::Bad;
    if (f.length > 6) {
        if (f.text[6] != '.') return FieldResult::Bad;
        uint32_t scale = 100;
        for (uint8_t i = 7; i < f.length; ++i) {
            if (f.text[i] < '0' || f.text[i] > '9') return FieldResult::Bad;
            t.millisecond = static_cast<uint16_t>(t.millisecond + (f.text[i] - '0') * scale);
            scale /= 10;
        }
    }
    out = t;
    return FieldResult::Ok;
}

struct UtcDate {
    uint16_t year{0};
    uint8_t month{0}, day{0};
};

// ddmmyy; two-digit years 80..99 are 1980..1999, the rest 2000..2079.
inline FieldResult parseDate(const Field& f, UtcDate& out) {
    if (f.empty()) return FieldResult::Empty;
    uint32_t value = 0;
    if (f.length != 6 || parseUnsigned(f, value) != FieldResult::Ok) return FieldResult::Bad;
    UtcDate date;
    date.day = static_cast<uint8_t>(value / 10000);
    date.month = static_cast<uint8_t>(value / 100 % 100);
    const uint16_t yy = static_cast<uint16_t>(value % 100);
    date.year = static_cast<uint16_t>(yy >= 80 ? 1900 + yy : 2000 + yy);
    if (date.day < 1 || date.day > 31 || date.month < 1 || date.month > 12) return FieldResult::Bad;
    out = date;
    return FieldResult::Ok;
}

}  // namespace imu::fw::gps
