#pragma once
// World Magnetic Model (WMM2025 shipped in resources/magnetic) through
// GeographicLib::MagneticModel. Host-side only. Nothing here throws: failures come back as Result
// with a message.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geo/date.hpp"
#include "geo/result.hpp"
#include "math/units.hpp"

namespace GeographicLib {
class MagneticModel;
}

namespace imu::geo {

inline constexpr const char* kDefaultMagneticModel = "wmm2025";
// Environment variable naming a folder that holds NAME.wmm and NAME.wmm.cof.
inline constexpr const char* kMagneticPathEnv = "IMUSTATION_MAGNETIC_PATH";

struct GeodeticPosition {
    double latDeg = 0;   // geodetic latitude, -90..90
    double lonDeg = 0;   // longitude, any value (wrapped)
    double heightM = 0;  // height above the WGS84 ellipsoid
};

// The field at one place and time. NOAA's names: X north, Y east, Z down (all nT).
struct MagneticField {
    double declinationRad = 0;  // D, east of true north positive
    double inclinationRad = 0;  // I, dip, down positive
    double horizontalNt = 0;    // H
    double northNt = 0;         // X
    double eastNt = 0;          // Y
    double downNt = 0;          // Z
    double totalNt = 0;         // F

    // The field vector in the NED earth frame, uT (the project's magnetometer unit).
    Eigen::Vector3d nedUt() const {
        return Eigen::Vector3d(northNt, eastNt, downNt) * units::kMicroTeslaPerNanoTesla;
    }
};

class WorldMagneticModel {
  public:
    // Folders searched, in order, when no explicit folder is given: $IMUSTATION_MAGNETIC_PATH,
    // <exe dir>/../share/imustation/magnetic (the installed layout, IMU_RESOURCE_RELATIVE_DIR),
    // <exe dir>/magnetic, <exe dir>/../resources/magnetic (build/bin/ next to build/resources/),
    // the build tree's resources/magnetic, the source tree's resources/magnetic, the install
    // prefix's share/imustation/magnetic. A folder counts when it holds NAME.wmm and NAME.wmm.cof.
    static std::vector<std::string> searchPath();

    // Loads NAME from explicitDir when non-empty (only there), otherwise from the first folder of
    // searchPath() that has the files. The error lists the folders tried.
    static Result<WorldMagneticModel> load(const std::string& explicitDir = "",
                                           const std::string& name = kDefaultMagneticModel);

    // The default model, loaded once per process (thread-safe) from searchPath().
    static const Result<WorldMagneticModel>& shared();

    // Fails (with a message) outside [minYear, maxYear], outside [minHeightM, maxHeightM], on
    // |lat| > 90 or on non-finite input.
    Result<MagneticField> field(const GeodeticPosition& where, double decimalYear) const;
    Result<MagneticField> field(const GeodeticPosition& where, const CalendarDate& date) const;
    Result<MagneticField> field(double latDeg, double lonDeg, double heightM,
                                double decimalYear) const {
        return field(GeodeticPosition{latDeg, lonDeg, heightM}, decimalYear);
    }

    const std::string& name() const { return name_; }
    const std::string& directory() const { return directory_; }
    std::string description() const;
    double minYear() const;
    double maxYear() const;
    double minHeightM() const;
    double maxHeightM() const;

  private:
    WorldMagneticModel(std::shared_ptr<const GeographicLib::MagneticModel> model, std::string name,
                       std::string directory);
    std::shared_ptr<const GeographicLib::MagneticModel> model_;
    std::string name_;
    std::string directory_;
};

// Convenience on WorldMagneticModel::shared(): the error says when the model could not be found.
Result<MagneticField> magneticField(const GeodeticPosition& where, double decimalYear);
Result<MagneticField> magneticField(const GeodeticPosition& where, const CalendarDate& date);

}  // namespace imu::geo
