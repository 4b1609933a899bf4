// NMEA parser (firmware/gps) over arbitrary bytes with fuzzer-chosen receive times. Invariants:
// it returns (no endless loop: libFuzzer's -timeout catches a hang), every byte is accounted
// for in the counters, and whatever the fix holds fits what GPS_RAW_INT carries (finite,
// within range), so the firmware's float-to-integer conversions are defined.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "fuzz_check.hpp"
#include "gps/nmea.hpp"

using namespace imu::fw::gps;

namespace {

void checkFix(const GpsFix& f) {
    FUZZ_CHECK(std::isfinite(f.latDeg()) && std::fabs(f.latDeg()) <= 90.0);
    FUZZ_CHECK(std::isfinite(f.lonDeg()) && std::fabs(f.lonDeg()) <= 180.0);
    FUZZ_CHECK(f.latE7 >= -900000000 && f.latE7 <= 900000000);
    FUZZ_CHECK(f.lonE7 >= -1800000000 && f.lonE7 <= 1800000000);
    // alt and alt_ellipsoid are int32 millimetres; eph, epv, vel, cog 16-bit.
    FUZZ_CHECK(std::isfinite(f.altitudeMslM) && std::fabs(f.altitudeMslM) <= 1e5f);
    FUZZ_CHECK(std::isfinite(f.geoidSeparationM) && std::fabs(f.geoidSeparationM) <= 1e5f);
    FUZZ_CHECK(std::isfinite(f.speedMps) && f.speedMps >= 0 && f.speedMps < 1e6f);
    FUZZ_CHECK(std::isfinite(f.courseRad) && f.courseRad >= 0 && f.courseRad < 6.2832f);
    for (float dop : {f.hdop, f.vdop, f.pdop})
        FUZZ_CHECK(std::isfinite(dop) && dop >= 0 && dop < 100);
    FUZZ_CHECK(f.satellitesUsed <= 99);
    FUZZ_CHECK(f.ggaQuality <= 8);
    FUZZ_CHECK(f.time.hour <= 23 && f.time.minute <= 59 && f.time.second <= 60);
    FUZZ_CHECK(f.time.millisecond <= 999);
    if (f.dateValid) FUZZ_CHECK(f.date.month >= 1 && f.date.month <= 12 && f.date.day >= 1);
    FUZZ_CHECK(static_cast<int>(f.fixType) <= 3);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    NmeaParser parser;
    std::uint64_t now = 0;
    std::uint32_t updates = 0;
    for (std::size_t i = 0; i < size; ++i) {
        // A 0x01 byte (never valid inside a sentence) also steps the clock by the next byte.
        if (data[i] == 0x01 && i + 1 < size) now += std::uint64_t(data[i + 1]) * 100000;
        now += 1042;  // one byte at 9600 baud
        if (parser.feed(data[i], now)) ++updates;
    }
    const NmeaCounters& c = parser.counters();
    FUZZ_CHECK(c.good == updates);
    FUZZ_CHECK(std::uint64_t(c.good) + c.badChecksum + c.missingChecksum + c.unknown + c.malformed +
                   c.truncated + c.overlong + c.garbageBytes <=
               size);
    checkFix(parser.fix());
    (void)parser.fixTypeAt(now);
    FUZZ_CHECK(std::isfinite(parser.positionAgeSeconds(now)));
    return 0;
}
