// The COF -> GeographicLib converter: byte-identical to the committed files, clear parse errors.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "geo/cof.hpp"

namespace {

const std::string kMagneticDir = IMU_RESOURCE_SOURCE_DIR "/magnetic";

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

imu::geo::Result<imu::geo::CofModel> parse(const std::string& text) {
    std::istringstream in(text);
    return imu::geo::parseCof(in, "test.cof");
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(CofConverter, ReproducesTheCommittedFilesByteForByte) {
    const auto model = imu::geo::readCofFile(kMagneticDir + "/WMM2025.COF");
    ASSERT_TRUE(model.ok()) << model.error();
    EXPECT_EQ(model->maxDegree, 12);
    EXPECT_DOUBLE_EQ(model->epoch, 2025.0);
    EXPECT_EQ(model->modelName, "WMM-2025");
    EXPECT_DOUBLE_EQ(model->g[model->index(1, 0)], -29351.8);
    EXPECT_DOUBLE_EQ(model->h[model->index(1, 1)], 4545.4);
    EXPECT_DOUBLE_EQ(model->hDot[model->index(12, 12)], -0.1);

    const auto files = imu::geo::toGeographicLib(*model, "wmm2025");
    ASSERT_TRUE(files.ok()) << files.error();
    EXPECT_EQ(files->coefficients.size(), 2728u);
    EXPECT_EQ(files->coefficients.substr(0, 8), "WMM2025A");
    const std::string committedMeta = readBytes(kMagneticDir + "/wmm2025.wmm");
    const std::string committedCof = readBytes(kMagneticDir + "/wmm2025.wmm.cof");
    EXPECT_EQ(committedCof.size(), 2728u);
    EXPECT_TRUE(files->metadata == committedMeta)
        << "wmm2025.wmm differs from the converter output";
    EXPECT_TRUE(files->coefficients == committedCof)
        << "wmm2025.wmm.cof differs from the converter output";
}

TEST(CofConverter, BinaryLayoutIsColumnMajorLittleEndian) {
    const auto model = parse(
        "2025.0 TEST-1 01/02/2025\n"
        " 1 0 -1.5 0 0.25 0\n"
        " 1 1 2 3 4 5\n"
        "9999999999\n");
    ASSERT_TRUE(model.ok()) << model.error();
    const auto files = imu::geo::toGeographicLib(*model, "t");
    ASSERT_TRUE(files.ok()) << files.error();
    // ID + 2 * (N, M, C00 C10 C11, S11).
    ASSERT_EQ(files->coefficients.size(), 8u + 2 * (8 + 4 * 8));
    EXPECT_EQ(files->coefficients.substr(0, 8), "TEST1AAA");
    const auto at = [&](size_t offset) {
        double v;
        std::memcpy(&v, files->coefficients.data() + offset, 8);
        return v;
    };
    EXPECT_EQ(files->coefficients[8], 1);  // N = 1 little-endian
    EXPECT_EQ(at(16), 0.0);                // C00
    EXPECT_EQ(at(24), -1.5);               // C10 = g(1,0)
    EXPECT_EQ(at(32), 2.0);                // C11 = g(1,1)
    EXPECT_EQ(at(40), 3.0);                // S11 = h(1,1)
    EXPECT_EQ(at(48 + 8 + 8), 0.25);       // secular C10
    EXPECT_EQ(at(48 + 8 + 24), 5.0);       // secular S11
    EXPECT_TRUE(contains(files->metadata, "ReleaseDate 2025-01-02\n"));
}

TEST(CofConverter, MalformedInputNamesTheLine) {
    const std::string header = "2025.0 WMM-2025 11/13/2024\n";
    const std::string end = "999999999999\n";
    struct Case {
        std::string text, expected;
    };
    const Case cases[] = {
        {"", "no header"},
        {"WMM 2025\n", "test.cof:1: expected the header"},
        {header + " 1 0 -29351.8 0.0 12.0\n" + end, "test.cof:2: expected 6 fields"},
        {header + " 1 0 -29351.8 0.0 12.0 abc\n" + end, "test.cof:2: hdot 'abc' is not a number"},
        {header + " 1 2 1 1 1 1\n" + end, "test.cof:2: degree n=1, order m=2 out of range"},
        {header + " 1.5 0 1 0 1 0\n" + end, "test.cof:2: degree/order"},
        {header + " 1 0 1 7 1 0\n" + end, "test.cof:2: h and hdot must be 0"},
        {header + " 1 0 1 0 1 0\n 1 0 1 0 1 0\n" + end, "test.cof:3: duplicate coefficient"},
        {header + " 1 0 1 0 1 0\n" + end, "missing coefficient n=1 m=1"},
        {header + " 1 0 1 0 1 0\n 1 1 1 1 1 1\n", "no end marker"},
        {header + end, "no coefficient rows"},
    };
    for (const auto& c : cases) {
        const auto model = parse(c.text);
        ASSERT_FALSE(model.ok()) << c.text;
        EXPECT_TRUE(contains(model.error(), c.expected))
            << "got '" << model.error() << "', expected '" << c.expected << "'";
    }
    const auto missing = imu::geo::readCofFile("/nonexistent/WMM.COF");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(contains(missing.error(), "/nonexistent/WMM.COF"));
}

TEST(CofConverter, RejectsBadModelNames) {
    const auto model = imu::geo::readCofFile(kMagneticDir + "/WMM2025.COF");
    ASSERT_TRUE(model.ok()) << model.error();
    EXPECT_FALSE(imu::geo::toGeographicLib(*model, "").ok());
    EXPECT_FALSE(imu::geo::toGeographicLib(*model, "a/b").ok());
}

}  // namespace
