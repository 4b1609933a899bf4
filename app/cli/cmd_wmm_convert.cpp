// imustation-cli wmm-convert: NOAA COF coefficients -> GeographicLib MagneticModel files.
#include <cstdio>

#include "args.hpp"
#include "command.hpp"
#include "geo/cof.hpp"

namespace {

const char* kUsage =
    "usage: imustation-cli wmm-convert --cof FILE --out DIR [--name NAME]\n"
    "Converts a NOAA World Magnetic Model coefficient file (e.g. WMM2025.COF) to the two files\n"
    "GeographicLib's MagneticModel reads: DIR/NAME.wmm (metadata) and DIR/NAME.wmm.cof\n"
    "(binary coefficients).\n"
    "  --cof FILE   NOAA COF file\n"
    "  --out DIR    output folder (created when missing)\n"
    "  --name NAME  model file name (default wmm2025)\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("wmm-convert", code, message);
}

int runWmmConvert(const std::vector<std::string>& argv) {
    using namespace imu::cli;
    Args args(argv, {"cof", "out", "name"}, {});
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (!args.positional().empty())
        return fail(kExitUsage, "unexpected argument '" + args.positional().front() + "'");
    if (!args.has("cof")) return fail(kExitUsage, "missing --cof FILE (see --help)");
    if (!args.has("out")) return fail(kExitUsage, "missing --out DIR (see --help)");

    const auto model = imu::geo::readCofFile(*args.value("cof"));
    if (!model) return fail(kExitInput, model.error());
    const auto written = imu::geo::writeGeographicLibModel(*model, *args.value("out"),
                                                           args.valueOr("name", "wmm2025"));
    if (!written) return fail(kExitFailure, written.error());
    std::printf("%s: degree %d, epoch %.1f\n", model->modelName.c_str(), model->maxDegree,
                model->epoch);
    for (const auto& path : *written) std::printf("wrote %s\n", path.c_str());
    return kExitOk;
}

const imu::cli::Registration reg{"wmm-convert", "convert a NOAA WMM .COF file for GeographicLib",
                                 kUsage, &runWmmConvert};

}  // namespace
