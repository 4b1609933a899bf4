#pragma once
// Local tangent plane about an origin (GeographicLib::LocalCartesian, WGS84): geodetic <-> ENU/NED
// metres, for GPS tracks.
#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>

#include "geo/wmm.hpp"

namespace imu::geo {

class LocalTangentFrame {
  public:
    explicit LocalTangentFrame(const GeodeticPosition& origin);

    const GeodeticPosition& origin() const { return origin_; }

    Eigen::Vector3d toEnu(const GeodeticPosition& p) const;  // east, north, up (m)
    Eigen::Vector3d toNed(const GeodeticPosition& p) const;  // north, east, down (m)
    GeodeticPosition fromEnu(const Eigen::Vector3d& enu) const;
    GeodeticPosition fromNed(const Eigen::Vector3d& ned) const;

  private:
    GeodeticPosition origin_;
    GeographicLib::LocalCartesian frame_;
};

}  // namespace imu::geo
