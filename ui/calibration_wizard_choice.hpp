#pragma once
// Which per-axis S/B the Result page preselects: by quality, not by habit. Each option's
// predicted heading error over a level turn is computed against the ellipsoid fit (the best model
// of the true distortion) with the residual noise added, like MagQuality does; an option passes
// when the collection passed every data gate, its own fit is valid and its heading error and
// residual are within the limits. The default is the passing option with the lowest heading
// error (normally the ellipsoid's diagonal); the paper's values stay selectable. Qt-free.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "calibration/cal_json.hpp"
#include "calibration/heading_error.hpp"
#include "calibration/mag_calibration.hpp"

namespace imu::ui {

struct ScaleBiasOption {
    calibration::ScaleBiasSource source = calibration::ScaleBiasSource::Paper;
    double headingErrorRmsRad = 0;
    bool valid = false;  // the fit behind it worked
    bool passes = false;
};

struct ScaleBiasChoice {
    std::array<ScaleBiasOption, 3> options{};  // Paper, PaperSymmetric, Diagonal
    calibration::ScaleBiasSource preselected = calibration::ScaleBiasSource::Paper;
    std::string why;  // one sentence for the user
};

namespace detail {
inline bool methodIssue(calibration::MagVerdict v) {
    // Issues that belong to the method's result, not to the data collected.
    return v == calibration::MagVerdict::ResidualTooHigh ||
           v == calibration::MagVerdict::HeadingErrorTooHigh ||
           v == calibration::MagVerdict::FitNotConverged;
}
inline const char* optionName(calibration::ScaleBiasSource s) {
    switch (s) {
        case calibration::ScaleBiasSource::Paper:
            return "the paper's S/B";
        case calibration::ScaleBiasSource::PaperSymmetric:
            return "the paper's S/B with the symmetric S_x";
        case calibration::ScaleBiasSource::Diagonal:
            return "the ellipsoid's diagonal";
    }
    return "";
}
}  // namespace detail

inline ScaleBiasChoice chooseByQuality(const calibration::MagCalReport& r,
                                       const calibration::MagQualitySettings& limits) {
    using calibration::ScaleBiasSource;
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    bool dataGatesPass = true;
    for (const auto& issue : r.issues)
        if (!detail::methodIssue(issue.verdict)) dataGatesPass = false;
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
        const calibration::MagQuality& q = paperKind ? r.paperQuality : r.ellipsoidQuality;
        o.valid = paperKind ? r.paper.valid : fitOk && r.diagonal.diagnostics.ok();
        if (fitOk) {
            const calibration::ScaleBias sb = calibration::chooseScaleBias(r, o.source);
            const auto model = calibration::levelTurnHeadingError(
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
                      detail::optionName(best->source), best->headingErrorRmsRad * kDeg);
    } else {
        const ScaleBiasOption* lowest = &c.options[0];
        for (const auto& o : c.options)
            if (o.valid && o.headingErrorRmsRad < lowest->headingErrorRmsRad) lowest = &o;
        c.preselected = lowest->source;
        std::snprintf(buf, sizeof buf,
                      "No option passes; preselected %s, the lowest predicted heading error "
                      "(%.2f deg RMS). Collect again before writing.",
                      detail::optionName(lowest->source), lowest->headingErrorRmsRad * kDeg);
    }
    c.why = buf;
    return c;
}

}  // namespace imu::ui
