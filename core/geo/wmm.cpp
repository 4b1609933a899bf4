#include "geo/wmm.hpp"

#include <GeographicLib/MagneticModel.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numbers>
#include <system_error>
#include "math/units.hpp"

namespace imu::geo {

namespace fs = std::filesystem;

namespace {

fs::path executableDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

bool hasModelFiles(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    return fs::is_regular_file(dir / (name + ".wmm"), ec) &&
           fs::is_regular_file(dir / (name + ".wmm.cof"), ec);
}

std::string yearText(double y) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", y);
    return buf;
}

std::string numberText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

std::vector<std::string> WorldMagneticModel::searchPath() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv(kMagneticPathEnv); env && *env) dirs.emplace_back(env);
    if (const fs::path exe = executableDir(); !exe.empty()) {
        dirs.push_back((exe / IMU_RESOURCE_RELATIVE_DIR / "magnetic").lexically_normal());
        dirs.push_back((exe / "magnetic").lexically_normal());
        dirs.push_back((exe / ".." / "resources" / "magnetic").lexically_normal());
    }
#ifdef IMU_RESOURCE_BUILD_DIR
    dirs.push_back((fs::path(IMU_RESOURCE_BUILD_DIR) / "magnetic").string());
#endif
#ifdef IMU_RESOURCE_SOURCE_DIR
    dirs.push_back((fs::path(IMU_RESOURCE_SOURCE_DIR) / "magnetic").string());
#endif
#ifdef IMU_RESOURCE_INSTALL_DIR
    dirs.push_back((fs::path(IMU_RESOURCE_INSTALL_DIR) / "magnetic").string());
#endif
    return dirs;
}

WorldMagneticModel::WorldMagneticModel(std::shared_ptr<const GeographicLib::MagneticModel> model,
                                       std::string name, std::string directory)
    : model_(std::move(model)), name_(std::move(name)), directory_(std::move(directory)) {}

Result<WorldMagneticModel> WorldMagneticModel::load(const std::string& explicitDir,
                                                    const std::string& name) {
    using R = Result<WorldMagneticModel>;
    std::string dir;
    if (!explicitDir.empty()) {
        if (!hasModelFiles(explicitDir, name))
            return R::failure("magnetic model '" + name + "' not found in '" + explicitDir +
                              "' (need " + name + ".wmm and " + name + ".wmm.cof)");
        dir = explicitDir;
    } else {
        std::string tried;
        for (const auto& candidate : searchPath()) {
            if (hasModelFiles(candidate, name)) {
                dir = candidate;
                break;
            }
            tried += "\n  " + candidate;
        }
        if (dir.empty())
            return R::failure("magnetic model '" + name + "' (" + name + ".wmm, " + name +
                              ".wmm.cof) not found; set " + kMagneticPathEnv +
                              " to its folder. Tried:" + tried);
    }
    try {
        auto model = std::make_shared<const GeographicLib::MagneticModel>(name, dir);
        return R::success(WorldMagneticModel(std::move(model), name, dir));
    } catch (const std::exception& e) {
        return R::failure("cannot load magnetic model '" + name + "' from '" + dir +
                          "': " + e.what());
    }
}

const Result<WorldMagneticModel>& WorldMagneticModel::shared() {
    static const Result<WorldMagneticModel> model = load();
    return model;
}

std::string WorldMagneticModel::description() const {
    return model_->Description();
}
double WorldMagneticModel::minYear() const {
    return model_->MinTime();
}
double WorldMagneticModel::maxYear() const {
    return model_->MaxTime();
}
double WorldMagneticModel::minHeightM() const {
    return model_->MinHeight();
}
double WorldMagneticModel::maxHeightM() const {
    return model_->MaxHeight();
}

Result<MagneticField> WorldMagneticModel::field(const GeodeticPosition& where,
                                                double decimalYear) const {
    using R = Result<MagneticField>;
    if (!std::isfinite(where.latDeg) || !std::isfinite(where.lonDeg) ||
        !std::isfinite(where.heightM) || !std::isfinite(decimalYear))
        return R::failure("position and date must be finite numbers");
    if (std::abs(where.latDeg) > 90)
        return R::failure("latitude " + numberText(where.latDeg) + " deg is out of range -90..90");
    if (decimalYear < minYear() || decimalYear > maxYear())
        return R::failure("date " + yearText(decimalYear) + " is outside the validity of " + name_ +
                          " (" + yearText(minYear()) + " to " + yearText(maxYear()) + ")");
    if (where.heightM < minHeightM() || where.heightM > maxHeightM())
        return R::failure("height " + numberText(where.heightM) + " m is outside " + name_ +
                          "'s range (" + numberText(minHeightM()) + " to " +
                          numberText(maxHeightM()) + " m)");
    try {
        // GeographicLib returns east, north and up.
        double east = 0, north = 0, up = 0;
        (*model_)(decimalYear, where.latDeg, where.lonDeg, where.heightM, east, north, up);
        double h = 0, f = 0, dDeg = 0, iDeg = 0;
        GeographicLib::MagneticModel::FieldComponents(east, north, up, h, f, dDeg, iDeg);
        MagneticField out;
        out.declinationRad = units::degToRad(dDeg);
        out.inclinationRad = units::degToRad(iDeg);
        out.horizontalNt = h;
        out.northNt = north;
        out.eastNt = east;
        out.downNt = -up;
        out.totalNt = f;
        return R::success(out);
    } catch (const std::exception& e) {
        return R::failure(std::string("magnetic model evaluation failed: ") + e.what());
    }
}

Result<MagneticField> WorldMagneticModel::field(const GeodeticPosition& where,
                                                const CalendarDate& date) const {
    const auto year = decimalYear(date.year, date.month, date.day);
    if (!year) return Result<MagneticField>::failure(year.error());
    return field(where, *year);
}

Result<MagneticField> magneticField(const GeodeticPosition& where, double decimalYear) {
    const auto& model = WorldMagneticModel::shared();
    if (!model) return Result<MagneticField>::failure(model.error());
    return model->field(where, decimalYear);
}

Result<MagneticField> magneticField(const GeodeticPosition& where, const CalendarDate& date) {
    const auto& model = WorldMagneticModel::shared();
    if (!model) return Result<MagneticField>::failure(model.error());
    return model->field(where, date);
}

}  // namespace imu::geo
