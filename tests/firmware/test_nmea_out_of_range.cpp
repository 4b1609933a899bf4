// Values no receiver sends make a sentence malformed (counted), never hang or overflow: the
// fuzzing trial's VTG course of 9999999999 deg looped for ever in the course wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "gps/nmea.hpp"
#include "math/units.hpp"

namespace {

using imu::fw::gps::NmeaParser;

std::string withChecksum(const std::string& body) {
    uint8_t sum = 0;
    for (char c : body) sum ^= static_cast<uint8_t>(c);
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02X", sum);
    return "$" + body + "*" + hex + "\r\n";
}

bool feedText(NmeaParser& parser, const std::string& text) {
    bool updated = false;
    for (char c : text) updated = parser.feed(static_cast<uint8_t>(c), 1000000) || updated;
    return updated;
}

TEST(NmeaOutOfRange, HugeVtgCourseIsRefusedNotLoopedOver) {
    NmeaParser parser;
    // The sentence exactly as the fuzzer found it (its checksum is right).
    EXPECT_FALSE(feedText(parser, "$GPVTG,9999999999,T,,M,,N,1,K*7F\r\n"));
    EXPECT_EQ(parser.counters().malformed, 1u);
    EXPECT_EQ(parser.counters().good, 0u);
    EXPECT_FALSE(parser.fix().courseValid);
}

TEST(NmeaOutOfRange, CourseOutsideZeroTo360IsMalformed) {
    for (const char* body :
         {"GPVTG,-0.5,T,,M,1.0,N,1.9,K,A", "GPVTG,360.01,T,,M,1.0,N,1.9,K,A",
          "GPVTG,-99999999999,T,,M,1.0,N,1.9,K,A",
          "GPRMC,092725.00,A,2101.71000,N,10551.25200,E,1.0,9999999999,150926,,,A",
          "GPRMC,092725.00,A,2101.71000,N,10551.25200,E,1.0,-1,150926,,,A"}) {
        NmeaParser parser;
        EXPECT_FALSE(feedText(parser, withChecksum(body))) << body;
        EXPECT_EQ(parser.counters().malformed, 1u) << body;
    }
}

TEST(NmeaOutOfRange, Course360IsNorth) {
    NmeaParser parser;
    EXPECT_TRUE(feedText(parser, withChecksum("GPVTG,360.00,T,,M,1.0,N,1.852,K,A")));
    EXPECT_TRUE(parser.fix().courseValid);
    EXPECT_EQ(parser.fix().courseRad, 0.0f);
}

TEST(NmeaOutOfRange, SpeedAltitudeAndDopBeyondAnyReceiverAreMalformed) {
    for (const char* body : {
             "GPVTG,10.0,T,,M,-1.0,N,,K,A",
             "GPVTG,10.0,T,,M,,N,99999999999,K,A",
             "GPRMC,092725.00,A,2101.71000,N,10551.25200,E,99999999999,10.0,150926,,,A",
             "GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,1.01,99999999999,M,-20.3,M,,",
             "GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,1.01,10.2,M,-99999999999,M,,",
             "GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,-1.01,10.2,M,-20.3,M,,",
             "GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,100.5,10.2,M,-20.3,M,,",
             "GPGSA,A,3,10,07,05,02,29,04,08,13,,,,,99999999999,1.01,1.39",
             "GPGSA,A,3,10,07,05,02,29,04,08,13,,,,,1.72,-1.01,1.39",
             "GPGSA,A,3,10,07,05,02,29,04,08,13,,,,,1.72,1.01,123.4",
         }) {
        NmeaParser parser;
        EXPECT_FALSE(feedText(parser, withChecksum(body))) << body;
        EXPECT_EQ(parser.counters().malformed, 1u) << body;
    }
}

TEST(NmeaOutOfRange, LargestPlausibleValuesAreKept) {
    NmeaParser parser;
    EXPECT_TRUE(feedText(
        parser,
        withChecksum("GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,99.99,99999.9,M,-20.3,M,,")));
    EXPECT_FLOAT_EQ(parser.fix().altitudeMslM, 99999.9f);
    EXPECT_FLOAT_EQ(parser.fix().hdop, 99.99f);
    EXPECT_TRUE(feedText(parser, withChecksum("GPVTG,359.99,T,,M,1000.0,N,1852.0,K,A")));
    EXPECT_NEAR(parser.fix().speedMps, 514.444f, 0.01f);
    EXPECT_NEAR(parser.fix().courseRad, imu::units::degToRad(359.99), 1e-5);
}

}  // namespace
