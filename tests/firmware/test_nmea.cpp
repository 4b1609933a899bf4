// The NMEA parser on u-blox style sentences (checksums computed for these samples), bad
// checksums, truncated and overlong lines, garbage, empty fields, no-fix, GN talker, NMEA 4.10.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>

#include "gps/nmea.hpp"
#include "math/units.hpp"

namespace {

using imu::fw::gps::FixType;
using imu::fw::gps::NmeaParser;

// A u-blox 5 epoch at 9600 baud, near Hanoi (21.0285 N, 105.8542 E).
const char* const kEpoch[] = {
    "$GPRMC,092725.00,A,2101.71000,N,10551.25200,E,0.004,77.52,150926,,,A*5E",
    "$GPVTG,77.52,T,,M,0.004,N,0.008,K,A*06",
    "$GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,1.01,10.2,M,-20.3,M,,*41",
    "$GPGSA,A,3,10,07,05,02,29,04,08,13,,,,,1.72,1.01,1.39*09",
    "$GPGSV,3,1,11,10,63,137,17,07,61,098,15,05,59,290,20,08,54,157,30*70",
    "$GPGSV,3,2,11,02,39,223,19,13,28,070,17,26,23,252,,04,14,186,14*79",
    "$GPGSV,3,3,11,29,09,301,24,16,09,020,,36,,,*76",
    "$GPGLL,2101.71000,N,10551.25200,E,092725.00,A,A*63",
};

std::string withChecksum(const std::string& body) {
    uint8_t sum = 0;
    for (char c : body) sum ^= static_cast<uint8_t>(c);
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02X", sum);
    return "$" + body + "*" + hex;
}

int feed(NmeaParser& parser, const std::string& text, uint64_t nowUs = 0) {
    int updates = 0;
    for (char c : text) updates += parser.feed(static_cast<uint8_t>(c), nowUs) ? 1 : 0;
    return updates;
}
int feedLine(NmeaParser& parser, const std::string& line, uint64_t nowUs = 0) {
    return feed(parser, line + "\r\n", nowUs);
}

TEST(NmeaChecksum, SamplesCarryCorrectChecksums) {
    EXPECT_EQ(withChecksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"),
              "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
    for (const char* line : kEpoch) {
        const std::string s(line);
        EXPECT_EQ(withChecksum(s.substr(1, s.size() - 4)), s);
    }
}

TEST(NmeaParser, UbloxEpochFillsTheFix) {
    NmeaParser parser;
    for (const char* line : kEpoch) EXPECT_EQ(feedLine(parser, line, 1000000), 1) << line;
    const auto& fix = parser.fix();
    const auto& counters = parser.counters();
    EXPECT_EQ(counters.good, 8u);
    EXPECT_EQ(counters.badChecksum + counters.malformed + counters.unknown + counters.truncated,
              0u);
    EXPECT_EQ(fix.latE7, 210285000);
    EXPECT_EQ(fix.lonE7, 1058542000);
    EXPECT_NEAR(fix.latDeg(), 21.0285, 1e-9);
    EXPECT_NEAR(fix.lonDeg(), 105.8542, 1e-9);
    EXPECT_TRUE(fix.positionValid);
    EXPECT_TRUE(fix.altitudeValid);
    EXPECT_FLOAT_EQ(fix.altitudeMslM, 10.2f);
    EXPECT_FLOAT_EQ(fix.geoidSeparationM, -20.3f);
    EXPECT_EQ(fix.fixType, FixType::Fix3D);
    EXPECT_EQ(parser.fixTypeAt(1500000), FixType::Fix3D);
    // Asked with a time just before the sentences arrived (the cycle's scheduled start on a
    // real board): still the fix, not "no GPS" from an unsigned wrap.
    EXPECT_EQ(parser.fixTypeAt(995000), FixType::Fix3D);
    EXPECT_EQ(parser.positionAgeSeconds(995000), 0.0f);
    EXPECT_EQ(fix.satellitesUsed, 8);
    EXPECT_EQ(fix.satellitesVisible, 11);
    EXPECT_FLOAT_EQ(fix.hdop, 1.01f);
    EXPECT_FLOAT_EQ(fix.pdop, 1.72f);
    EXPECT_FLOAT_EQ(fix.vdop, 1.39f);
    EXPECT_TRUE(fix.hdopValid && fix.pdopValid && fix.vdopValid);
    EXPECT_NEAR(fix.speedMps, 0.008 / 3.6, 1e-6);
    EXPECT_NEAR(fix.courseRad, imu::units::degToRad(77.52), 1e-6);
    EXPECT_TRUE(fix.timeValid && fix.dateValid);
    EXPECT_EQ(fix.time.hour, 9);
    EXPECT_EQ(fix.time.minute, 27);
    EXPECT_EQ(fix.time.second, 25);
    EXPECT_EQ(fix.date.year, 2026);
    EXPECT_EQ(fix.date.month, 9);
    EXPECT_EQ(fix.date.day, 15);
    EXPECT_EQ(fix.modeIndicator, 'A');
    EXPECT_EQ(fix.positionUpdates, 1u);  // RMC and GGA of one epoch: one update
    EXPECT_NEAR(parser.positionAgeSeconds(1250000), 0.25f, 1e-6);
}

// The type of the sentence feed() just completed (the firmware closes an epoch on GGA); a
// rejected sentence leaves the last good one's type.
TEST(NmeaParser, LastSentenceTellsTheType) {
    using imu::fw::gps::SentenceType;
    NmeaParser parser;
    EXPECT_EQ(parser.lastSentence(), SentenceType::None);
    const SentenceType types[] = {SentenceType::Rmc, SentenceType::Vtg,  SentenceType::Gga,
                                  SentenceType::Gsa, SentenceType::Gsv,  SentenceType::Gsv,
                                  SentenceType::Gsv, SentenceType::Other};
    for (std::size_t i = 0; i < std::size(kEpoch); ++i) {
        EXPECT_EQ(feedLine(parser, kEpoch[i]), 1);
        EXPECT_EQ(parser.lastSentence(), types[i]) << kEpoch[i];
    }
    EXPECT_EQ(feedLine(parser, withChecksum("GNGGA,092725.00,,,,,0,00,99.99,,,,,,")), 1);
    EXPECT_EQ(parser.lastSentence(), SentenceType::Gga);
    EXPECT_EQ(feedLine(parser, "$GPRMC,bad*00"), 0);            // bad checksum
    EXPECT_EQ(feedLine(parser, withChecksum("GPXYZ,1,2")), 0);  // unknown type
    EXPECT_EQ(feedLine(parser, withChecksum("GPGGA,1")), 0);    // malformed
    EXPECT_EQ(parser.lastSentence(), SentenceType::Gga);
}

TEST(NmeaParser, ClassicNmea20RmcAndSouthWestHemispheres) {
    NmeaParser parser;
    EXPECT_EQ(
        feedLine(parser, "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A"),
        1);
    EXPECT_EQ(parser.fix().latE7, 481173000);
    EXPECT_EQ(parser.fix().lonE7, 115166667);
    EXPECT_NEAR(parser.fix().speedMps, 22.4 * 0.514444, 1e-4);
    EXPECT_EQ(parser.fix().date.year, 1994);
    EXPECT_EQ(parser.fix().fixType, FixType::Fix2D);  // RMC only: no altitude known
    EXPECT_EQ(feedLine(parser,
                       "$GPGGA,120000.00,3351.12345,S,07037.54321,W,2,06,1.5,520.0,M,30.1,M,1.0,"
                       "0000*4C"),
              1);
    EXPECT_EQ(parser.fix().latE7, -338520575);
    EXPECT_EQ(parser.fix().lonE7, -706257202);
    EXPECT_EQ(parser.fix().ggaQuality, 2);
    EXPECT_EQ(parser.fix().fixType, FixType::Fix3D);
}

TEST(NmeaParser, NoFixSentences) {
    NmeaParser parser;
    for (const char* line : kEpoch) feedLine(parser, line);
    for (const char* line :
         {"$GPGGA,092726.00,,,,,0,00,99.99,,,,,,*6E", "$GPRMC,092726.00,V,,,,,,,150926,,,N*7C",
          "$GPGSA,A,1,,,,,,,,,,,,,99.99,99.99,99.99*30", "$GPVTG,,,,,,,,,N*30"})
        EXPECT_EQ(feedLine(parser, line, 2000000), 1) << line;
    const auto& fix = parser.fix();
    EXPECT_EQ(fix.fixType, FixType::NoFix);
    EXPECT_FALSE(fix.positionValid);
    EXPECT_FALSE(fix.altitudeValid);
    EXPECT_FALSE(fix.speedValid);
    EXPECT_FALSE(fix.courseValid);
    EXPECT_FALSE(fix.pdopValid);
    EXPECT_EQ(fix.satellitesUsed, 0);
    EXPECT_EQ(fix.time.second, 26);
    EXPECT_EQ(parser.counters().malformed, 0u);
    EXPECT_EQ(parser.fixTypeAt(3000000), FixType::NoFix);
    EXPECT_EQ(parser.fixTypeAt(4500000), FixType::NoGps);  // silent for over 2 s
}

TEST(NmeaParser, GnTalkerAndNmea410Fields) {
    NmeaParser parser;
    for (const char* line :
         {"$GNRMC,092727.00,A,2101.71000,N,10551.25200,E,1.944,90.00,150926,,,A,V*3A",
          "$GNGGA,092727.00,2101.71000,N,10551.25200,E,1,12,0.80,11.0,M,-20.3,M,,*5D",
          "$GNGSA,A,3,10,07,05,02,29,04,08,13,,,,,1.50,0.80,1.27,1*0D",
          "$GNGSA,A,3,65,66,72,,,,,,,,,,1.50,0.80,1.27,2*0C",
          "$GPGSV,2,1,07,10,63,137,17,07,61,098,15,05,59,290,20,08,54,157,30,1*6B",
          "$GPGSV,2,2,07,02,39,223,19,13,28,070,17,29,09,301,24,1*5F",
          "$GLGSV,1,1,03,65,40,100,30,66,30,200,25,72,10,300,,1*4F"})
        EXPECT_EQ(feedLine(parser, line), 1) << line;
    const auto& fix = parser.fix();
    EXPECT_EQ(fix.navStatus, 'V');
    EXPECT_EQ(fix.gsaSystemId, 2);
    EXPECT_EQ(fix.satellitesUsed, 12);
    EXPECT_EQ(fix.satellitesVisible, 10);  // 7 GPS + 3 GLONASS
    EXPECT_NEAR(fix.speedMps, 1.944 * 0.514444, 1e-5);
    EXPECT_NEAR(fix.courseRad, imu::units::degToRad(90.0), 1e-6);
    EXPECT_EQ(fix.fixType, FixType::Fix3D);
    EXPECT_EQ(parser.counters().good, 7u);
}

TEST(NmeaParser, EmptyFieldsAreNotErrors) {
    NmeaParser parser;
    EXPECT_EQ(feedLine(parser, "$GPGGA,120001.00,3351.12345,S,07037.54321,W,1,06,,,,,,,*7E"), 1);
    EXPECT_TRUE(parser.fix().positionValid);
    EXPECT_FALSE(parser.fix().altitudeValid);
    EXPECT_FALSE(parser.fix().hdopValid);
    EXPECT_EQ(parser.fix().fixType, FixType::Fix2D);
    EXPECT_EQ(parser.counters().malformed, 0u);
}

TEST(NmeaParser, BadAndMissingChecksumsAreRejected) {
    NmeaParser parser;
    std::string corrupt = kEpoch[2];
    corrupt[20] = '8';  // one digit of the latitude changed
    EXPECT_EQ(feedLine(parser, corrupt), 0);
    EXPECT_EQ(feedLine(parser, "$GPGGA,092725.00,2101.71000,N,10551.25200,E,1,08,1.01,10.2,M,,M,,"),
              0);
    EXPECT_EQ(feedLine(parser, "$GPVTG,77.52,T,,M,0.004,N,0.008,K,A*6"), 0);   // one hex digit
    EXPECT_EQ(feedLine(parser, "$GPVTG,77.52,T,,M,0.004,N,0.008,K,A*0G"), 0);  // not hex
    EXPECT_EQ(parser.counters().badChecksum, 3u);
    EXPECT_EQ(parser.counters().missingChecksum, 1u);
    EXPECT_EQ(parser.counters().good, 0u);
    EXPECT_FALSE(parser.fix().positionValid);
    EXPECT_EQ(parser.fixTypeAt(0), FixType::NoGps);
    EXPECT_EQ(feedLine(parser, "$GPVTG,77.52,T,,M,0.004,N,0.008,K,A*06"), 1);  // lower case too:
    EXPECT_EQ(
        feedLine(parser, "$GPRMC,235959.50,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*4d"),
        1);
}

TEST(NmeaParser, TruncatedLinesAndGarbageBetweenSentences) {
    NmeaParser parser;
    std::string stream = "\xB5\x62\x01\x07garbage";
    stream += std::string(kEpoch[0]).substr(0, 30);  // cut by the next '$'
    stream += std::string(kEpoch[2]) + "\r\n";
    stream += "noise $$ more\x00\xff noise\r\n";
    stream += std::string(kEpoch[3]).substr(0, 25) + "\r\n";  // cut before the checksum
    stream += std::string(kEpoch[1]) + "\r\n";
    uint32_t seed = 12345;
    for (int i = 0; i < 500; ++i) {
        seed = seed * 1103515245u + 12345u;
        const char c = static_cast<char>((seed >> 16) & 0xFF);
        stream += c == '$' ? '#' : c;  // no sentence starts inside the noise
    }
    stream += "\n";
    for (const char* line : kEpoch) stream += std::string(line) + "\r\n";
    EXPECT_EQ(feed(parser, stream), 10);
    const auto& counters = parser.counters();
    EXPECT_EQ(counters.good, 10u);
    EXPECT_GE(counters.truncated, 2u);
    EXPECT_GE(counters.missingChecksum, 1u);
    EXPECT_GT(counters.garbageBytes, 400u);
    EXPECT_EQ(parser.fix().latE7, 210285000);
    std::printf(
        "counters: good %u bad %u missing %u unknown %u malformed %u truncated %u "
        "overlong %u garbage bytes %u\n",
        counters.good, counters.badChecksum, counters.missingChecksum, counters.unknown,
        counters.malformed, counters.truncated, counters.overlong, counters.garbageBytes);
}

TEST(NmeaParser, LfOnlyAndBareCrLineEndings) {
    NmeaParser parser;
    EXPECT_EQ(feed(parser, std::string(kEpoch[0]) + "\n" + kEpoch[2] + "\r" + kEpoch[3] + "\n"), 3);
    EXPECT_EQ(parser.counters().garbageBytes, 0u);
}

TEST(NmeaParser, OverlongLinesAreCountedAndSkipped) {
    NmeaParser parser;
    const std::string longBody = "GPTXT,01,01,02," + std::string(130, 'x');
    EXPECT_EQ(feedLine(parser, withChecksum(longBody)), 0);
    EXPECT_EQ(parser.counters().overlong, 1u);
    // 100 characters: beyond the standard's 82, still accepted.
    const std::string body = "GPTXT,01,01,02," + std::string(100 - 19, 'y');
    EXPECT_EQ(withChecksum(body).size(), 100u);
    EXPECT_EQ(feedLine(parser, withChecksum(body)), 1);
    EXPECT_EQ(feedLine(parser, kEpoch[2]), 1);
}

TEST(NmeaParser, UnknownAndMalformedSentences) {
    NmeaParser parser;
    EXPECT_EQ(feedLine(parser, "$GPXYZ,1,2,3*50"), 0);
    EXPECT_EQ(feedLine(parser, "$PUBX,00,092725.00,2101.71000,N,10551.25200,E*00"), 0);
    EXPECT_EQ(feedLine(parser, "$BDGSV,1,1,01,01,40,100,30*5E"), 0);
    EXPECT_EQ(parser.counters().unknown, 3u);
    EXPECT_EQ(feedLine(parser,
                       "$GPGGA,120002.00,21x1.71000,N,10551.25200,E,1,08,1.01,10.2,M,-20.3,M,,*03"),
              0);
    EXPECT_EQ(feedLine(parser, "$GPGGA,120002.00,2101.71000,N,10551.25200,E,1,08*56"), 0);
    EXPECT_EQ(feedLine(parser, withChecksum("GPGSA,A,7,,,,,,,,,,,,,1.0,1.0,1.0")), 0);
    EXPECT_EQ(feedLine(parser, withChecksum("GPRMC,250000.00,A,2101.7,N,10551.2,E,,,150926,,,A")),
              0);  // hour 25
    EXPECT_EQ(feedLine(parser, withChecksum("GPRMC,120000.00,A,2161.7,N,10551.2,E,,,150926,,,A")),
              0);  // 61 minutes of latitude
    EXPECT_EQ(parser.counters().malformed, 5u);
    EXPECT_FALSE(parser.fix().positionValid);
    EXPECT_EQ(feedLine(parser, "$GPTXT,01,01,02,u-blox ag - www.u-blox.com*50"), 1);
}

}  // namespace
