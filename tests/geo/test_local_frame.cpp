#include <gtest/gtest.h>

#include "geo/local_frame.hpp"

using imu::geo::GeodeticPosition;
using imu::geo::LocalTangentFrame;

TEST(LocalTangentFrame, OriginIsZeroAndAxesPointTheRightWay) {
    const LocalTangentFrame frame(GeodeticPosition{21.0285, 105.8542, 10});
    EXPECT_LT(frame.toEnu(frame.origin()).norm(), 1e-9);
    // 0.001 deg of latitude is about 110.7 m north at 21 deg.
    const Eigen::Vector3d north = frame.toNed(GeodeticPosition{21.0295, 105.8542, 10});
    EXPECT_NEAR(north.x(), 110.7, 0.5);
    EXPECT_NEAR(north.y(), 0, 1e-6);
    EXPECT_NEAR(north.z(), 0, 0.01);  // the curvature drop over 110 m is about 1 mm
    const Eigen::Vector3d east = frame.toEnu(GeodeticPosition{21.0285, 105.8552, 10});
    EXPECT_NEAR(east.x(), 103.9, 0.5);
    const Eigen::Vector3d up = frame.toEnu(GeodeticPosition{21.0285, 105.8542, 25});
    EXPECT_NEAR(up.z(), 15, 1e-6);
}

TEST(LocalTangentFrame, RoundTrips) {
    const LocalTangentFrame frame(GeodeticPosition{-33.9, 151.2, 40});
    const Eigen::Vector3d ned(1234.5, -678.9, -12.3);
    const GeodeticPosition p = frame.fromNed(ned);
    EXPECT_LT((frame.toNed(p) - ned).norm(), 1e-6);
    const Eigen::Vector3d enu(ned.y(), ned.x(), -ned.z());
    const GeodeticPosition q = frame.fromEnu(enu);
    EXPECT_NEAR(q.latDeg, p.latDeg, 1e-12);
    EXPECT_NEAR(q.lonDeg, p.lonDeg, 1e-12);
    EXPECT_NEAR(q.heightM, p.heightM, 1e-9);
}
