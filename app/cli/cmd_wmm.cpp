// imustation-cli wmm: the World Magnetic Model field at a place and date.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "geo/wmm.hpp"
#include "math/units.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli wmm --lat DEG --lon DEG [--alt M] --date YYYY-MM-DD\n"
    "                          [--model-dir DIR] [--json]\n"
    "World Magnetic Model (WMM2025, valid 2025-01-01 to 2030-01-01) at a geodetic position.\n"
    "  --lat DEG        geodetic latitude, -90..90 (north positive)\n"
    "  --lon DEG        longitude (east positive)\n"
    "  --alt M          height above the WGS84 ellipsoid in metres (default 0)\n"
    "  --date DATE      YYYY-MM-DD\n"
    "  --model-dir DIR  folder with wmm2025.wmm and wmm2025.wmm.cof (default: searched;\n"
    "                   also $IMUSTATION_MAGNETIC_PATH)\n"
    "  --json           one JSON object (the same figures, and \"compass\" and \"warning\")\n"
    "Prints one 'name value unit' per line: declination, inclination (deg, east/down\n"
    "positive), horizontal H, north X, east Y, down Z, total F (nT). Where H is weak a\n"
    "magnetic compass cannot be trusted (NOAA: unreliable below 2000 nT, caution below\n"
    "6000 nT): a warning on stderr, and in the JSON.\n";

// NOAA's blackout and caution zones of the WMM: the horizontal field a compass needs.
constexpr double kUnreliableBelowNt = 2000;
constexpr double kCautionBelowNt = 6000;

int fail(int code, const std::string& message) {
    return imu::cli::fail("wmm", code, message);
}

int runWmm(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"lat", "lon", "alt", "date", "model-dir"}, {"json"});
    for (const char* required : {"lat", "lon", "date"})
        if (args.ok() && !args.has(required))
            return fail(kExitUsage, std::string("missing --") + required + " (see --help)");
    const double lat = args.number("lat", 0);
    const double lon = args.number("lon", 0);
    const double alt = args.number("alt", 0);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (lat < -90 || lat > 90)
        return fail(kExitUsage, "--lat " + *args.value("lat") + " is out of range -90..90");
    if (lon < -360 || lon > 360)
        return fail(kExitUsage, "--lon " + *args.value("lon") + " is out of range -360..360");
    const auto date = imu::geo::parseIsoDate(*args.value("date"));
    if (!date) return fail(kExitUsage, "--date: " + date.error());

    const auto model = imu::geo::WorldMagneticModel::load(args.valueOr("model-dir", ""));
    if (!model) return fail(kExitInput, model.error());
    const double year = imu::geo::decimalYear(*date);
    if (year < model->minYear() || year > model->maxYear()) {
        char range[96];
        std::snprintf(range, sizeof range, " (%.3f) is outside %s's validity %.1f to %.1f", year,
                      model->name().c_str(), model->minYear(), model->maxYear());
        return fail(kExitUsage, "--date " + *args.value("date") + range);
    }
    const auto field = model->field(imu::geo::GeodeticPosition{lat, lon, alt}, year);
    if (!field) return fail(kExitUsage, field.error());

    const double h = field->horizontalNt;
    const char* compass = h < kUnreliableBelowNt ? "unreliable"
                          : h < kCautionBelowNt  ? "caution"
                                                 : "ok";
    std::string warning;
    if (h < kCautionBelowNt) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "horizontal field H = %.0f nT is below %.0f nT: a magnetic compass is %s "
                      "here (NOAA)",
                      h, h < kUnreliableBelowNt ? kUnreliableBelowNt : kCautionBelowNt,
                      h < kUnreliableBelowNt ? "unreliable" : "to be used with caution");
        warning = buf;
        std::fprintf(stderr, "imustation-cli wmm: warning: %s\n", warning.c_str());
    }
    if (args.has("json")) {
        // Rounded to the decimals the text shows; nlohmann prints the shortest form of that.
        auto fixed = [](double v, double decimals) {
            const double f = std::pow(10.0, decimals);
            return std::round(v * f) / f;
        };
        nlohmann::ordered_json j = {
            {"declination_deg", fixed(imu::units::radToDeg(field->declinationRad), 4)},
            {"inclination_deg", fixed(imu::units::radToDeg(field->inclinationRad), 4)},
            {"horizontal_nt", fixed(h, 1)},
            {"north_nt", fixed(field->northNt, 1)},
            {"east_nt", fixed(field->eastNt, 1)},
            {"down_nt", fixed(field->downNt, 1)},
            {"total_nt", fixed(field->totalNt, 1)},
            {"compass", compass},
            {"warning",
             warning.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(warning)}};
        std::printf("%s\n", j.dump().c_str());
        return kExitOk;
    }
    std::printf("declination %.2f deg\n", imu::units::radToDeg(field->declinationRad));
    std::printf("inclination %.2f deg\n", imu::units::radToDeg(field->inclinationRad));
    std::printf("horizontal %.1f nT\n", field->horizontalNt);
    std::printf("north %.1f nT\n", field->northNt);
    std::printf("east %.1f nT\n", field->eastNt);
    std::printf("down %.1f nT\n", field->downNt);
    std::printf("total %.1f nT\n", field->totalNt);
    return kExitOk;
}

const imu::cli::Registration reg{"wmm", "World Magnetic Model field at a place and date", kUsage,
                                 &runWmm};

}  // namespace
