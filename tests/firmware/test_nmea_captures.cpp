// The NMEA parser on the three receivers' captures (tests/firmware/data), byte by byte at 9600
// baud: every sentence is accepted (GST is the one type not read), and after each epoch's GGA the
// fix is 3D at that GGA's position.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "../support/nmea_capture.hpp"
#include "gps/nmea.hpp"

using imu::fw::gps::FixType;
using imu::fw::gps::NmeaParser;

TEST(NmeaCaptures, EveryEpochOfThreeReceiversParsesTo3DAtItsPosition) {
    for (const auto& name : imu::test::captureNames()) {
        SCOPED_TRACE(name);
        const std::string path = imu::test::capturePath(name);
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        const auto epochs = imu::test::captureEpochs(path);
        ASSERT_GE(epochs.size(), 10u);
        NmeaParser parser;
        std::size_t epoch = 0, lineStart = 0;
        std::uint64_t t = 0;
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            t += 1042;  // 10 bits at 9600 baud
            if (bytes[i] == '$') lineStart = i;
            const bool updated = parser.feed(static_cast<std::uint8_t>(bytes[i]), t);
            if (!updated || bytes.compare(lineStart + 3, 3, "GGA") != 0) continue;
            ASSERT_LT(epoch, epochs.size());
            EXPECT_EQ(parser.fixTypeAt(t), FixType::Fix3D) << "epoch " << epoch;
            EXPECT_TRUE(parser.fix().positionValid) << "epoch " << epoch;
            EXPECT_EQ(parser.fix().latE7, epochs[epoch].latE7) << "epoch " << epoch;
            EXPECT_EQ(parser.fix().lonE7, epochs[epoch].lonE7) << "epoch " << epoch;
            ++epoch;
        }
        EXPECT_EQ(epoch, epochs.size());
        const auto& c = parser.counters();
        EXPECT_EQ(c.badChecksum + c.missingChecksum + c.malformed + c.truncated + c.overlong +
                      c.garbageBytes,
                  0u);
        const bool sendsGst = name == "f9p_hp.nmea";
        EXPECT_EQ(c.unknown, sendsGst ? epochs.size() : 0u);
    }
}
