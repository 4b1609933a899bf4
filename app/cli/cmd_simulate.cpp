// imustation-cli simulate: GY-85 data and truth from the simulator (core/sim), as CSV files.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "geo/wmm.hpp"
#include "io/imu_csv.hpp"
#include "io/sim_csv.hpp"
#include "math/units.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_json.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli simulate --profile static|ratetable|tumble|drive|oneaxis|\n"
    "         translation|fastrotation|magdisturbance|vibration\n"
    "         [--duration S] [--rate HZ] [--seed N] [--out FILE] [--truth FILE]\n"
    "         [--frame ned|enu] [--mag calibrated|raw] [--truth-json FILE] [--counts FILE]\n"
    "         [--gps FILE] [options below]\n"
    "Simulated GY-85 (ITG-3205, ADXL345, HMC5883L) samples with known truth. Reproducible:\n"
    "the same options and seed give the same bytes.\n"
    "  --profile P       static (any --roll/--pitch/--yaw), ratetable (yaw 0..60 deg, peak\n"
    "                    10 deg/s, level), tumble (calibration dance over all orientations),\n"
    "                    drive (a loop near Hanoi with GPS fixes, pulling away at 3 m/s^2),\n"
    "                    oneaxis (turns about one axis). Made to hurt the filter, like real\n"
    "                    hand-held recordings: translation (shaken and pushed at 0.5-3.4 g,\n"
    "                    attitude nearly constant), fastrotation (stick swings and twists up\n"
    "                    to 7 rad/s, 200-275 rad/s^2 stops), magdisturbance (iron brought\n"
    "                    close five times: field strength and direction change), vibration\n"
    "                    (20-45 Hz vibration at 0.5-2 g, then taps of 3-8 g)\n"
    "  --duration S      seconds (default 60)        --rate HZ   samples/s (default 100)\n"
    "  --seed N          random seed (default 1)\n"
    "  --out FILE        t,gx,gy,gz,ax,ay,az,mx,my,mz (s, rad/s, m/s^2, uT, body FRD); '-' or\n"
    "                    absent: stdout. Empty mx,my,mz: no magnetometer reading (overflow)\n"
    "  --truth FILE      t,qw,qx,qy,qz (true attitude, body-to-earth, in --frame)\n"
    "  --frame ned|enu   earth frame of the truth quaternion (default ned; enu = ENU/FLU)\n"
    "  --mag M           calibrated (default: hard/soft iron removed with the known truth, for\n"
    "                    the EKF) or raw (distorted magnetometer in uT, for magcal)\n"
    "  --truth-json FILE seed, field, gyro bias, scale errors, hard iron (uT), soft iron matrix\n"
    "  --counts FILE     raw register counts per sample (mag -4096 = overflow)\n"
    "  --gps FILE        GPS fixes t,lat_deg,lon_deg,alt_m,speed_mps,course_deg,fix_type,...\n"
    "  --gps-rate HZ     1..5 (default 1)            --outages A-B[,C-D]|none (default 40-55)\n"
    "  --roll/--pitch/--yaw DEG   orientation of static, start of oneaxis (default 0)\n"
    "  --axis x|y|z      oneaxis rotation axis (default z)  --axis-rate DEG/S (default 30)\n"
    "  --lat/--lon DEG, --alt M   site (default 21.0285 105.8542 10, Hanoi)\n"
    "  --date YYYY-MM-DD date for the World Magnetic Model (default 2026-12-01)\n"
    "  --field-north/--field-east/--field-down UT  earth field; overrides the WMM. Without the\n"
    "                    WMM files and without these: 38.77 -1.18 24.15 uT (WMM2025, Hanoi, 2026)\n"
    "  --gyro-bias DEG/S turn-on bias, uniform per axis within +-this (default 3; datasheet 40)\n"
    "  --hard-iron UT    hard iron per axis within +-this (default 15)\n"
    "  --soft-iron F     soft iron diagonal 1+-F (default 0.05), off-diagonal +-F*0.6\n"
    "  --mag-noise UT    rms per axis (default 0.2)  --mag-every N  new mag reading every N\n"
    "  --disturbance T0,T1,N,E,D[,RAMP]  extra field (uT, NED) during [T0, T1) s, faded in\n"
    "                    and out over RAMP s (default 0: a step)\n"
    "  --ideal           no noise, bias or distortion (quantisation only)\n"
    "  --worst-case      the datasheet limits: bias 40 deg/s, scale 6%, cross-axis 2%, offsets\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("simulate", code, message);
}

// "a,b,c" -> numbers; false on a malformed item.
bool parseList(const std::string& text, std::vector<double>& out, char sep = ',') {
    out.clear();
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, sep)) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v)) return false;
        out.push_back(v);
    }
    return true;
}

bool parseOutages(const std::string& text, std::vector<imu::sim::GpsOutage>& out) {
    out.clear();
    if (text == "none") return true;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        std::vector<double> ab;
        const auto dash = item.find('-', 1);
        if (dash == std::string::npos) return false;
        item[dash] = ':';
        if (!parseList(item, ab, ':') || ab.size() != 2 || ab[1] < ab[0]) return false;
        out.push_back({ab[0], ab[1]});
    }
    return true;
}

// An output file, or stdout for "-".
struct Output {
    std::ofstream file;
    std::ostream* stream = nullptr;
    bool open(const std::string& path) {
        if (path == "-") {
            stream = &std::cout;
            return true;
        }
        file.open(path, std::ios::binary);
        stream = &file;
        return static_cast<bool>(file);
    }
};

int runSimulate(const std::vector<std::string>& argv) {
    using namespace imu;
    using namespace imu::cli;
    Args args(argv,
              {"profile",    "duration",  "rate",       "seed",      "out",         "truth",
               "frame",      "mag",       "truth-json", "counts",    "gps",         "gps-rate",
               "outages",    "roll",      "pitch",      "yaw",       "axis",        "axis-rate",
               "lat",        "lon",       "alt",        "date",      "field-north", "field-east",
               "field-down", "gyro-bias", "hard-iron",  "soft-iron", "mag-noise",   "mag-every",
               "disturbance"},
              {"ideal", "worst-case"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (!args.has("profile")) return fail(kExitUsage, "missing --profile (see --help)");
    const auto profile = sim::parseProfileKind(*args.value("profile"));
    if (!profile)
        return fail(kExitUsage, "--profile '" + *args.value("profile") +
                                    "' is not one of static, ratetable, tumble, drive, oneaxis, "
                                    "translation, fastrotation, magdisturbance, vibration");

    sim::SimConfig cfg;
    if (args.has("ideal")) cfg.sensor = sim::Gy85Config::ideal();
    if (args.has("worst-case")) cfg.sensor = sim::Gy85Config::datasheetWorstCase();
    cfg.durationS = args.number("duration", 60);
    cfg.rateHz = args.number("rate", 100);
    const long seed = args.integer("seed", 1);
    auto& p = cfg.profile;
    p.rollRad = units::degToRad(args.number("roll", 0));
    p.pitchRad = units::degToRad(args.number("pitch", 0));
    p.yawRad = units::degToRad(args.number("yaw", 0));
    p.oneAxisRateRadS = units::degToRad(args.number("axis-rate", 30));
    p.site.latDeg = args.number("lat", p.site.latDeg);
    p.site.lonDeg = args.number("lon", p.site.lonDeg);
    p.site.altM = args.number("alt", p.site.altM);
    cfg.gps.rateHz = args.number("gps-rate", 1);
    auto& s = cfg.sensor;
    s.gyroBiasMaxRadS =
        units::degToRad(args.number("gyro-bias", s.gyroBiasMaxRadS / units::kRadPerDeg));
    s.magHardIronMaxUt = args.number("hard-iron", s.magHardIronMaxUt);
    if (args.has("soft-iron")) {
        s.magSoftIronDiagMax = args.number("soft-iron", 0.05);
        s.magSoftIronOffDiagMax = 0.6 * s.magSoftIronDiagMax;
    }
    s.magNoiseUt = args.number("mag-noise", s.magNoiseUt);
    s.magEvery = static_cast<int>(args.integer("mag-every", 1));
    if (!args.ok()) return fail(kExitUsage, args.error());

    if (!(cfg.durationS > 0) || cfg.durationS > 1e6)
        return fail(kExitUsage, "--duration must be in (0, 1e6] s");
    if (!(cfg.rateHz >= 1) || cfg.rateHz > 10000)
        return fail(kExitUsage, "--rate must be in [1, 10000] Hz");
    if (seed < 0) return fail(kExitUsage, "--seed must not be negative");
    if (cfg.gps.rateHz < 1 || cfg.gps.rateHz > 5)
        return fail(kExitUsage, "--gps-rate must be 1..5 Hz");
    if (s.magEvery < 1) return fail(kExitUsage, "--mag-every must be at least 1");
    if (s.gyroBiasMaxRadS < 0 || s.magHardIronMaxUt < 0 || s.magNoiseUt < 0 ||
        s.magSoftIronDiagMax < 0 || s.magSoftIronDiagMax >= 0.5)
        return fail(kExitUsage,
                    "--gyro-bias, --hard-iron, --mag-noise must be >= 0, --soft-iron in [0, 0.5)");
    if (p.site.latDeg < -90 || p.site.latDeg > 90)
        return fail(kExitUsage, "--lat is out of range -90..90");
    const std::string axis = args.valueOr("axis", "z");
    if (axis != "x" && axis != "y" && axis != "z")
        return fail(kExitUsage, "--axis must be x, y or z");
    p.oneAxisIndex = axis[0] - 'x';
    const std::string frameName = args.valueOr("frame", "ned");
    if (frameName != "ned" && frameName != "enu")
        return fail(kExitUsage, "--frame must be ned or enu");
    const EarthFrame frame = frameName == "ned" ? EarthFrame::Ned : EarthFrame::Enu;
    const std::string magMode = args.valueOr("mag", "calibrated");
    if (magMode != "calibrated" && magMode != "raw")
        return fail(kExitUsage, "--mag must be calibrated or raw");
    if (args.has("outages") && !parseOutages(*args.value("outages"), cfg.gps.outages))
        return fail(kExitUsage, "--outages '" + *args.value("outages") +
                                    "': expected START-END[,START-END...] in s, or none");
    if (args.has("disturbance")) {
        std::vector<double> d;
        if (!parseList(*args.value("disturbance"), d) || d.size() < 5 || d.size() > 6 ||
            d[1] < d[0] || (d.size() == 6 && d[5] < 0))
            return fail(kExitUsage,
                        "--disturbance: expected T0,T1,N,E,D[,RAMP] (s, s, uT, uT, uT, s)");
        s.magDisturbances.push_back(
            {d[0], d[1], quat::Vec3<double>(d[2], d[3], d[4]), d.size() == 6 ? d[5] : 0.0});
    }

    // Earth field: explicit options, else the WMM at the site, else the documented default.
    std::string fieldSource;
    const bool explicitField =
        args.has("field-north") || args.has("field-east") || args.has("field-down");
    if (explicitField) {
        cfg.earthFieldNedUt =
            quat::Vec3<double>(args.number("field-north", 0), args.number("field-east", 0),
                               args.number("field-down", 0));
        if (!args.ok()) return fail(kExitUsage, args.error());
        fieldSource = "from the options";
    } else {
        const auto date = geo::parseIsoDate(args.valueOr("date", "2026-12-01"));
        if (!date) return fail(kExitUsage, "--date: " + date.error());
        const auto field = geo::magneticField(
            geo::GeodeticPosition{p.site.latDeg, p.site.lonDeg, p.site.altM}, *date);
        if (field) {
            cfg.earthFieldNedUt = field->nedUt();
            fieldSource = "WMM at the site";
        } else {
            std::fprintf(stderr, "imustation-cli simulate: warning: %s; using the default field\n",
                         field.error().c_str());
            fieldSource = "built-in default";
        }
    }

    Output imuOut, truthOut, countsOut, gpsOut;
    const std::string outPath = args.valueOr("out", "-");
    if (!imuOut.open(outPath)) return fail(kExitFailure, "cannot write '" + outPath + "'");
    for (auto [name, out] : {std::pair{"truth", &truthOut}, std::pair{"counts", &countsOut},
                             std::pair{"gps", &gpsOut}}) {
        if (!args.has(name)) continue;
        if (*args.value(name) == "-")
            return fail(kExitUsage, std::string("--") + name + " cannot be '-'");
        if (!out->open(*args.value(name)))
            return fail(kExitFailure, "cannot write '" + *args.value(name) + "'");
    }

    sim::Simulator simulator(*profile, cfg, static_cast<std::uint64_t>(seed));
    io::ImuCsvWriter imuWriter(*imuOut.stream);
    std::unique_ptr<io::TruthCsvWriter> truthWriter;
    std::unique_ptr<io::CountsCsvWriter> countsWriter;
    std::unique_ptr<io::GpsCsvWriter> gpsWriter;
    if (truthOut.stream)
        truthWriter = std::make_unique<io::TruthCsvWriter>(*truthOut.stream, frame);
    if (countsOut.stream) countsWriter = std::make_unique<io::CountsCsvWriter>(*countsOut.stream);
    if (gpsOut.stream) gpsWriter = std::make_unique<io::GpsCsvWriter>(*gpsOut.stream);

    const bool rawMag = magMode == "raw";
    sim::SimStep step;
    long samples = 0, overflows = 0, fixes = 0;
    while (simulator.next(step)) {
        imuWriter.write(rawMag ? step.imu : step.imuMagCalibrated);
        if (truthWriter) truthWriter->write(step.truth.t, step.truth.attitude);
        if (countsWriter) countsWriter->write(step.truth.t, step.counts);
        if (gpsWriter && step.gps) gpsWriter->write(*step.gps);
        fixes += step.gps.has_value();
        overflows += step.counts.magNew && step.counts.magOverflow();
        ++samples;
    }
    imuOut.stream->flush();
    for (Output* o : {&imuOut, &truthOut, &countsOut, &gpsOut})
        if (o->stream && !*o->stream) return fail(kExitFailure, "write error");

    if (args.has("truth-json")) {
        std::ofstream json(*args.value("truth-json"), std::ios::binary);
        json << sim::truthJson(simulator);
        if (!json) return fail(kExitFailure, "cannot write '" + *args.value("truth-json") + "'");
    }
    const auto& f = cfg.earthFieldNedUt;
    std::fprintf(stderr,
                 "simulate: %s, %ld samples at %g Hz, seed %ld, field %.2f %.2f %.2f uT NED (%s), "
                 "magnetometer %s, %ld overflow, %ld GPS fixes\n",
                 sim::profileName(*profile), samples, cfg.rateHz, seed, f[0], f[1], f[2],
                 fieldSource.c_str(), magMode.c_str(), overflows, fixes);
    return kExitOk;
}

const imu::cli::Registration reg{"simulate", "simulated GY-85 data and truth (CSV)", kUsage,
                                 &runSimulate};

}  // namespace
