// The text report of a magnetometer calibration (magcal, calibrate) and the WMM field at a
// location given on the command line.
#include "magcal_text.hpp"

#include <cstdio>
#include <numbers>

#include "geo/wmm.hpp"
#include "math/units.hpp"

namespace imu::cli {

namespace cal = imu::calibration;
using Eigen::Vector3d;

namespace {

std::string vec(const Vector3d& v, const char* fmt = "%.4f") {
    std::string out;
    char buf[64];
    for (int i = 0; i < 3; ++i) {
        std::snprintf(buf, sizeof buf, fmt, v[i]);
        out += (i ? " " : "") + std::string(buf);
    }
    return out;
}

void printQuality(const cal::MagQuality& q, const std::optional<cal::ExpectedField>& expected) {
    std::printf("  residual          %.3f uT RMS (%.2f %%) of the calibrated field norm\n",
                q.residualRmsMicroTesla, 100 * q.residualRmsRelative);
    std::printf("  field             %.2f uT", q.fieldStrengthMicroTesla);
    if (expected && q.fieldDeviation)
        std::printf(", WMM %.2f uT (%+.1f %%)", expected->totalMicroTesla, 100 * *q.fieldDeviation);
    std::printf("\n");
    if (q.dip) {
        std::printf("  dip               %.2f deg (spread %.2f deg over %zu static samples)",
                    units::radToDeg(q.dip->medianRad), units::radToDeg(q.dip->spreadRad),
                    q.dip->samples);
        if (expected) std::printf(", WMM %.2f deg", units::radToDeg(expected->inclinationRad));
        std::printf("\n");
    }
    std::printf(
        "  heading           predicted %.2f deg RMS, %.2f deg max over a level turn "
        "(dip %.1f deg)\n",
        units::radToDeg(q.predictedHeadingError.rmsRad),
        units::radToDeg(q.predictedHeadingError.maxAbsRad), units::radToDeg(q.inclinationUsedRad));
}

bool tooFewSamples(const cal::MagCalReport& r) {
    for (const auto& issue : r.issues)
        if (issue.verdict == cal::MagVerdict::TooFewSamples) return true;
    return false;
}

}  // namespace

void printMagCalReport(const cal::MagCalReport& r,
                       const std::optional<cal::ExpectedField>& expected, std::size_t badRows) {
    std::printf(
        "samples             %zu read, %zu used, %zu spikes rejected, %zu overflow, %zu "
        "non-finite, %zu bad rows\n",
        r.totalSamples, r.usedSamples, r.spikeSamples, r.overflowSamples, r.nonFiniteSamples,
        badRows);
    if (r.method != cal::MagCalMethod::Ellipsoid) {
        std::printf("paper min/max       (eq. 1: M_hc = S * M_do + B; eq. 2 as printed, eq. 3)\n");
        std::printf("  max               %s uT\n", vec(r.extremes.max, "%.3f").c_str());
        std::printf("  min               %s uT\n", vec(r.extremes.min, "%.3f").c_str());
        if (r.paperValid) {
            std::printf("  S                 %s\n", vec(r.paper.scale).c_str());
            std::printf("  B                 %s uT\n", vec(r.paper.offset, "%.3f").c_str());
            if (!r.paper.scale.isApprox(r.paperSymmetric.scale, 1e-9))
                std::printf("  S (symmetric S_x) %s   (eq. 2's S_x as printed differs here)\n",
                            vec(r.paperSymmetric.scale).c_str());
        } else {
            std::printf("  S, B              not computable: %s\n",
                        tooFewSamples(r) ? "too few samples" : "an axis has max == min");
        }
        printQuality(r.paperQuality, expected);
    }
    if (r.method != cal::MagCalMethod::MinMax) {
        const auto& d = r.ellipsoid.diagnostics;
        std::printf(
            "ellipsoid           calibrated = W (raw - b); %s, %d iterations, %zu inliers, "
            "%zu outliers%s%s\n",
            cal::toString(d.status), d.iterations, d.inliers, d.outliers,
            d.message.empty() ? "" : ": ", d.message.c_str());
        std::printf("  b                 %s uT\n", vec(r.ellipsoid.model.offset, "%.3f").c_str());
        const auto& w = r.ellipsoid.model.softIron;
        for (int i = 0; i < 3; ++i)
            std::printf("  W%s %s\n", i == 0 ? "                " : "                ",
                        vec(w.row(i).transpose(), "%+.5f").c_str());
        std::printf("  field             %.2f uT\n", r.ellipsoid.model.fieldStrength);
        printQuality(r.ellipsoidQuality, expected);
        std::printf("diagonal (eq. 1)    S %s, B %s uT\n", vec(r.diagonal.model.scale).c_str(),
                    vec(r.diagonal.model.offset, "%.3f").c_str());
        std::printf("  without W's off-diagonal terms: %.2f deg RMS, %.2f deg max heading error\n",
                    units::radToDeg(r.diagonalCost.rmsRad),
                    units::radToDeg(r.diagonalCost.maxAbsRad));
    }
    std::printf("coverage            %.0f %% of %d equal-area directions\n",
                100 * r.coverage.coveredFraction, r.coverage.cellCount);
    for (const auto& m : r.coverage.missing)
        std::printf("  missing %-16s %3.0f %%: %s\n", cal::toString(m.face),
                    100 * m.missingFraction, m.hint.c_str());
    std::printf("verdict             %s\n", cal::toString(r.verdict));
    for (const auto& issue : r.issues)
        std::printf("  %s: %s\n    what to do: %s\n", cal::toString(issue.verdict),
                    issue.reason.c_str(), issue.hint.c_str());
}

void printScaleBiasChoice(const cal::ScaleBiasChoice& choice) {
    std::printf("\noptions (predicted heading error over a level turn, as written):\n");
    for (const auto& o : choice.options)
        std::printf("  %-16s %.2f deg RMS  %s\n", cal::toString(o.source),
                    imu::units::radToDeg(o.headingErrorRmsRad),
                    o.passes ? "passes" : "does not pass");
    std::printf("%s\n", choice.why.c_str());
}

int expectedFieldFromArgs(Args& args, const std::optional<std::string>& defaultDate,
                          std::optional<cal::ExpectedField>& expected, std::string& error) {
    expected.reset();
    if (!args.has("lat") && !args.has("lon") && !args.has("date") && !args.has("alt"))
        return kExitOk;
    for (const char* required : {"lat", "lon", "date"}) {
        if (args.has(required) || (std::string(required) == "date" && defaultDate)) continue;
        error = std::string("the WMM check needs --lat, --lon") +
                (defaultDate ? "" : " and --date") + "; missing --" + required;
        return kExitUsage;
    }
    const double lat = args.number("lat", 0), lon = args.number("lon", 0);
    const double alt = args.number("alt", 0);
    if (!args.ok()) {
        error = args.error();
        return kExitUsage;
    }
    const auto date = imu::geo::parseIsoDate(args.valueOr("date", defaultDate.value_or("")));
    if (!date) {
        error = "--date: " + date.error();
        return kExitUsage;
    }
    const auto model = imu::geo::WorldMagneticModel::load(args.valueOr("model-dir", ""));
    if (!model) {
        error = model.error();
        return kExitInput;
    }
    const auto field = model->field(imu::geo::GeodeticPosition{lat, lon, alt}, *date);
    if (!field) {
        error = field.error();
        return kExitUsage;
    }
    expected =
        cal::ExpectedField{field->totalNt * units::kMicroTeslaPerNanoTesla, field->inclinationRad};
    return kExitOk;
}

}  // namespace imu::cli
