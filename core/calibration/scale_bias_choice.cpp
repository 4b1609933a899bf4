#include "calibration/scale_bias_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibration/heading_error.hpp"
#include "math/units.hpp"

namespace imu::calibration {

namespace {
bool methodIssue(MagVerdict v) {
    // Issues that belong to the method's result, not to the data collected.
    return v == MagVerdict::ResidualTooHigh || v == MagVerdict::HeadingErrorTooHigh ||
           v == MagVerdict::FitNotConverged;
}
}  // namespace

const char* describe(ScaleBiasSource source) {
    switch (source) {
        case ScaleBiasSource::Paper:
            return "the paper's S/B";
        case ScaleBiasSource::PaperSymmetric:
            return "the paper's S/B with the symmetric S_x";
        case ScaleBiasSource::Diagonal:
            return "the ellipsoid's diagonal";
    }
    return "";
}

ScaleBiasChoice chooseByQuality(const MagCalReport& r, const MagQualitySettings& limits) {
    bool dataGatesPass = true;
    for (const auto& issue : r.issues)
        if (!methodIssue(issue.verdict)) dataGatesPass = false;
    const bool fitOk = r.ellipsoid.diagnostics.ok();
    const double incl = r.ellipsoidQuality.inclinationUsedRad;
    const double noiseScale = 1.0 / std::max(0.1, std::cos(incl));

    ScaleBiasChoice c;
    const ScaleBiasSource sources[3] = {ScaleBiasSource::Paper, ScaleBiasSource::PaperSymmetric,
                                        ScaleBiasSource::Diagonal};
    for (std::size_t i = 0; i < 3; ++i) {
        ScaleBiasOption& o = c.options[i];
        o.source = sources[i];
        const bool paperKind = o.source != ScaleBiasSource::Diagonal;
        const MagQuality& q = paperKind ? r.paperQuality : r.ellipsoidQuality;
        o.valid = paperKind ? r.paperValid : fitOk && r.diagonal.diagnostics.ok();
        if (fitOk) {
            const ScaleBias sb = chooseScaleBias(r, o.source);
            const auto model = levelTurnHeadingError(
                r.ellipsoid.model,
                [&](const Eigen::Vector3d& m) {
                    return Eigen::Vector3d(sb.scale.cwiseProduct(m) + sb.offset);
                },
                incl);
            o.headingErrorRmsRad = std::hypot(model.rmsRad, q.residualRmsRelative * noiseScale);
        } else {
            o.headingErrorRmsRad = q.predictedHeadingError.rmsRad;
        }
        o.passes = dataGatesPass && o.valid &&
                   o.headingErrorRmsRad <= limits.maxPredictedHeadingErrorRad &&
                   q.residualRmsRelative <= limits.maxResidualRelative;
    }

    const ScaleBiasOption* best = nullptr;
    for (const auto& o : c.options)
        if (o.passes && (!best || o.headingErrorRmsRad < best->headingErrorRmsRad)) best = &o;
    char buf[256];
    if (best) {
        c.preselected = best->source;
        std::snprintf(buf, sizeof buf,
                      "Preselected: %s, the lowest predicted heading error (%.2f deg RMS) of the "
                      "options that pass.",
                      describe(best->source), units::radToDeg(best->headingErrorRmsRad));
    } else {
        const ScaleBiasOption* lowest = &c.options[0];
        for (const auto& o : c.options)
            if (o.valid && o.headingErrorRmsRad < lowest->headingErrorRmsRad) lowest = &o;
        c.preselected = lowest->source;
        std::snprintf(buf, sizeof buf,
                      "No option passes; preselected %s, the lowest predicted heading error "
                      "(%.2f deg RMS). Collect again before writing.",
                      describe(lowest->source), units::radToDeg(lowest->headingErrorRmsRad));
    }
    c.why = buf;
    return c;
}

}  // namespace imu::calibration
