#include "geo/local_frame.hpp"

namespace imu::geo {

LocalTangentFrame::LocalTangentFrame(const GeodeticPosition& origin)
    : origin_(origin), frame_(origin.latDeg, origin.lonDeg, origin.heightM) {}

Eigen::Vector3d LocalTangentFrame::toEnu(const GeodeticPosition& p) const {
    double east = 0, north = 0, up = 0;
    frame_.Forward(p.latDeg, p.lonDeg, p.heightM, east, north, up);
    return {east, north, up};
}

Eigen::Vector3d LocalTangentFrame::toNed(const GeodeticPosition& p) const {
    const Eigen::Vector3d enu = toEnu(p);
    return {enu.y(), enu.x(), -enu.z()};
}

GeodeticPosition LocalTangentFrame::fromEnu(const Eigen::Vector3d& enu) const {
    GeodeticPosition p;
    frame_.Reverse(enu.x(), enu.y(), enu.z(), p.latDeg, p.lonDeg, p.heightM);
    return p;
}

GeodeticPosition LocalTangentFrame::fromNed(const Eigen::Vector3d& ned) const {
    return fromEnu(Eigen::Vector3d(ned.y(), ned.x(), -ned.z()));
}

}  // namespace imu::geo
