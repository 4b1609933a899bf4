// WMM2025 against NOAA's 100 official test points (WMM2025_TEST_VALUES.txt, copied into data/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "geo/wmm.hpp"
#include "math/units.hpp"

namespace {

struct NoaaPoint {
    double year, heightKm, latDeg, lonDeg, dDeg, iDeg, h, x, y, z, f;
};

std::vector<NoaaPoint> readNoaaPoints() {
    std::ifstream in(IMU_GEO_TEST_DATA_DIR "/WMM2025_TEST_VALUES.txt");
    std::vector<NoaaPoint> points;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        NoaaPoint p{};
        fields >> p.year >> p.heightKm >> p.latDeg >> p.lonDeg >> p.dDeg >> p.iDeg >> p.h >> p.x >>
            p.y >> p.z >> p.f;
        if (fields) points.push_back(p);
    }
    return points;
}

TEST(WmmNoaa, AllHundredTestPointsMatch) {
    const auto& model = imu::geo::WorldMagneticModel::shared();
    ASSERT_TRUE(model.ok()) << model.error();
    const auto points = readNoaaPoints();
    ASSERT_EQ(points.size(), 100u);

    double maxD = 0, maxI = 0, maxComponent = 0;
    for (const auto& p : points) {
        const auto field =
            model->field(imu::geo::GeodeticPosition{p.latDeg, p.lonDeg, p.heightKm * 1000}, p.year);
        ASSERT_TRUE(field.ok()) << field.error();
        const double dErr = std::abs(imu::units::radToDeg(field->declinationRad) - p.dDeg);
        const double iErr = std::abs(imu::units::radToDeg(field->inclinationRad) - p.iDeg);
        const double comps[5][2] = {{field->horizontalNt, p.h},
                                    {field->northNt, p.x},
                                    {field->eastNt, p.y},
                                    {field->downNt, p.z},
                                    {field->totalNt, p.f}};
        const auto where = ::testing::Message() << "at " << p.year << " " << p.heightKm << " km "
                                                << p.latDeg << ", " << p.lonDeg;
        // The README: within 0.005 deg (NOAA prints angles to 2 decimals, so half of their last
        // digit is all the rounding allows) and 0.001 nT (NOAA prints 6 decimals).
        EXPECT_LE(dErr, 0.005) << where;
        EXPECT_LE(iErr, 0.005) << where;
        for (const auto& c : comps) {
            EXPECT_NEAR(c[0], c[1], 0.001) << where;
            maxComponent = std::max(maxComponent, std::abs(c[0] - c[1]));
        }
        maxD = std::max(maxD, dErr);
        maxI = std::max(maxI, iErr);

        // The NED vector in uT is the same field.
        const Eigen::Vector3d ned = field->nedUt();
        EXPECT_NEAR(ned.x(), p.x * 1e-3, 1e-6) << where;  // 0.001 nT in uT
        EXPECT_NEAR(ned.y(), p.y * 1e-3, 1e-6) << where;
        EXPECT_NEAR(ned.z(), p.z * 1e-3, 1e-6) << where;
    }
    std::printf(
        "NOAA WMM2025 test points: %zu; max |error| declination %.6f deg, inclination %.6f deg "
        "(NOAA prints 2 decimals), X/Y/Z/H/F %.6f nT\n",
        points.size(), maxD, maxI, maxComponent);
}

}  // namespace
