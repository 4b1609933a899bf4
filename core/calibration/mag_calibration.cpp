#include "calibration/mag_calibration.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "estimation/imu_sample.hpp"
#include "math/units.hpp"

namespace imu::calibration {
namespace {

using Eigen::Vector3d;

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

struct UsedSamples {
    std::vector<Vector3d> mag;
    std::vector<std::optional<Vector3d>> accel;
};

std::optional<DipCheck> dipCheck(const UsedSamples& used, const Correction& correct,
                                 const std::vector<bool>* inlier, const MagQualitySettings& s) {
    std::vector<double> dips;
    for (std::size_t i = 0; i < used.mag.size(); ++i) {
        if (!used.accel[i] || (inlier != nullptr && !(*inlier)[i])) continue;
        const Vector3d& a = *used.accel[i];
        const double g = a.norm();
        if (std::abs(g - kGravity<double>) > s.staticAccelTolerance * kGravity<double>) continue;
        const Vector3d down = -a / g;  // specific force points up at rest
        const Vector3d m = correct(used.mag[i]);
        const double n = m.norm();
        if (!(n > 0)) continue;
        dips.push_back(std::asin(std::clamp(m.dot(down) / n, -1.0, 1.0)));
    }
    if (dips.size() < s.minDipSamples) return std::nullopt;
    DipCheck dip;
    dip.samples = dips.size();
    dip.medianRad = median(dips);
    for (double& d : dips) d = std::abs(d - dip.medianRad);
    dip.spreadRad = 1.4826 * median(dips);
    return dip;
}

MagQuality evaluate(const UsedSamples& used, const Correction& correct,
                    const EllipsoidFitResult& fit, const MagCalInput& input,
                    const MagQualitySettings& s, double inclinationRad) {
    MagQuality q;
    const std::vector<bool>* inlier = fit.diagnostics.ok() ? &fit.diagnostics.inlier : nullptr;
    double sum = 0, sumSq = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < used.mag.size(); ++i) {
        if (inlier != nullptr && !(*inlier)[i]) continue;
        const double norm = correct(used.mag[i]).norm();
        sum += norm;
        sumSq += norm * norm;
        ++n;
    }
    if (n == 0) return q;
    q.fieldStrengthMicroTesla = sum / static_cast<double>(n);
    q.residualRmsMicroTesla =
        std::sqrt(std::max(0.0, sumSq / static_cast<double>(n) -
                                    q.fieldStrengthMicroTesla * q.fieldStrengthMicroTesla));
    q.residualRmsRelative = q.residualRmsMicroTesla / q.fieldStrengthMicroTesla;
    if (input.expected && input.expected->totalMicroTesla > 0)
        q.fieldDeviation = q.fieldStrengthMicroTesla / input.expected->totalMicroTesla - 1;
    q.dip = dipCheck(used, correct, inlier, s);
    q.inclinationUsedRad = inclinationRad;
    // Model error against the full fit (the best model of the truth we have), plus the part of
    // the residual that turns into heading: a relative error e across H = F cos(I) is e / cos(I).
    HeadingErrorStats model;
    if (fit.diagnostics.ok()) model = levelTurnHeadingError(fit.model, correct, inclinationRad);
    const double noise = q.residualRmsRelative / std::max(0.1, std::cos(inclinationRad));
    q.predictedHeadingError.meanRad = model.meanRad;
    q.predictedHeadingError.rmsRad = std::hypot(model.rmsRad, noise);
    q.predictedHeadingError.maxAbsRad = model.maxAbsRad + 3 * noise;
    return q;
}

std::string missingHint(const CoverageReport& c) {
    if (c.missing.empty())
        return "turn the board through more directions: all six faces up and down";
    std::string hint;
    for (std::size_t i = 0; i < c.missing.size() && i < 3; ++i) {
        if (!hint.empty()) hint += "; ";
        hint += c.missing[i].hint;
    }
    return hint;
}

const char* axisName(int axis) {
    return axis == 0 ? "x (nose)" : axis == 1 ? "y (right)" : "z (down)";
}
const char* axisHint(int axis) {
    switch (axis) {
        case 0:
            return "the board only rolled about its nose axis: also yaw it round and pitch the "
                   "nose up and down";
        case 1:
            return "the board only pitched about its right axis: also yaw it round and roll it "
                   "left and right";
        default:
            return "the board only turned flat (yaw about its down axis): also pitch the nose up "
                   "and down, roll left and right and turn it upside down";
    }
}

void judge(MagCalReport& r, const MagCalInput& input, const MagQualitySettings& s) {
    auto add = [&](MagVerdict v, std::string reason, std::string hint) {
        r.issues.push_back({v, std::move(reason), std::move(hint)});
    };
    const MagQuality& q = r.quality();
    if (r.usedSamples < s.minSamples)
        add(MagVerdict::TooFewSamples,
            format("%.0f usable samples, need %.0f", double(r.usedSamples), double(s.minSamples)),
            "record longer while turning the board slowly through every orientation");
    const double overflow =
        r.totalSamples ? double(r.overflowSamples) / double(r.totalSamples) : 0.0;
    if (overflow > s.maxOverflowFraction)
        add(MagVerdict::Saturation,
            format("the sensor saturated (overflow) in %.0f samples (%.1f %%, limit %.1f %%)",
                   double(r.overflowSamples), 100 * overflow, 100 * s.maxOverflowFraction),
            "choose a wider range (a higher HMC5883L gain number GN) or move away from magnets");
    if (r.method == MagCalMethod::MinMax && !r.paperValid)
        add(MagVerdict::InsufficientCoverage, "an axis never changed: min equals max",
            "turn the board so that every axis points up and down");
    if (r.coverage.coveredFraction < s.minCoverageFraction)
        add(MagVerdict::InsufficientCoverage,
            format("covered %.0f %% of %.0f equal-area directions, need %.0f %%",
                   100 * r.coverage.coveredFraction, double(r.coverage.cellCount),
                   100 * s.minCoverageFraction),
            missingHint(r.coverage));
    if (r.usedSamples > 0 && r.sampleThickness < s.minSampleThickness) {
        int axis = 0;
        r.thinnestDirection.cwiseAbs().maxCoeff(&axis);
        add(MagVerdict::InsufficientCoverage,
            std::string("the samples lie close to one plane (thickness ") +
                format("%.2f, need %.2f): the board turned about one axis only, about body ",
                       r.sampleThickness, s.minSampleThickness) +
                axisName(axis),
            axisHint(axis));
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (r.coverage.axisSpread.spread[axis] >= s.minAxisSpread) continue;
        add(MagVerdict::InsufficientCoverage,
            std::string("too little rotation away from body ") + axisName(axis) +
                format(": direction spread %.2f along it, need %.2f",
                       r.coverage.axisSpread.spread[axis], s.minAxisSpread),
            axisHint(axis));
    }
    if (r.method != MagCalMethod::MinMax && !r.ellipsoid.diagnostics.ok())
        add(MagVerdict::FitNotConverged,
            std::string("ellipsoid fit: ") + toString(r.ellipsoid.diagnostics.status) +
                (r.ellipsoid.diagnostics.message.empty() ? ""
                                                         : ": " + r.ellipsoid.diagnostics.message),
            "collect more samples over more directions and run the calibration again");
    const bool tooHigh = q.residualRmsRelative > s.maxResidualRelative ||
                         q.residualRmsMicroTesla > s.maxResidualMicroTesla;
    if (r.usedSamples > 0 && tooHigh)
        add(MagVerdict::ResidualTooHigh,
            format("calibrated field norm varies by %.2f uT RMS (%.1f %%), limits %.2f uT",
                   q.residualRmsMicroTesla, 100 * q.residualRmsRelative, s.maxResidualMicroTesla) +
                format(" and %.1f %%", 100 * s.maxResidualRelative),
            r.method == MagCalMethod::MinMax
                ? "the per-axis model cannot hold this distortion: use the ellipsoid method; keep "
                  "away from metal while turning"
                : "keep away from metal, magnets and cables while turning; fix anything magnetic "
                  "that moves with the sensor");
    if (q.fieldDeviation && std::abs(*q.fieldDeviation) > s.maxFieldDeviation)
        add(MagVerdict::FieldFarFromModel,
            format("measured field %.1f uT, the WMM expects %.1f uT here (%+.0f %%)",
                   q.fieldStrengthMicroTesla, input.expected->totalMicroTesla,
                   100 * *q.fieldDeviation),
            "move away from steel (desks, cars, reinforced floors) and electronics; check the "
            "location, the date and the sensor gain");
    if (q.dip) {
        if (q.dip->spreadRad > s.maxDipSpreadRad)
            add(MagVerdict::DipInconsistent,
                format(
                    "the dip angle against the accelerometer varies by %.1f deg (limit %.1f deg)",
                    units::radToDeg(q.dip->spreadRad), units::radToDeg(s.maxDipSpreadRad)),
                "the soft-iron distortion is not captured or the accelerometer is not aligned with "
                "the magnetometer; hold still between movements and avoid metal nearby");
        if (input.expected &&
            std::abs(q.dip->medianRad - input.expected->inclinationRad) > s.maxDipErrorRad)
            add(MagVerdict::DipInconsistent,
                format("measured dip %.1f deg, the WMM inclination is %.1f deg (limit %.1f deg)",
                       units::radToDeg(q.dip->medianRad),
                       units::radToDeg(input.expected->inclinationRad),
                       units::radToDeg(s.maxDipErrorRad)),
                "local disturbance (metal, magnets) or a wrong location; check the axis order "
                "and signs of magnetometer and accelerometer");
    }
    if (r.usedSamples > 0 && q.predictedHeadingError.rmsRad > s.maxPredictedHeadingErrorRad)
        add(MagVerdict::HeadingErrorTooHigh,
            format("predicted heading error %.2f deg RMS over a level turn (limit %.2f deg)",
                   units::radToDeg(q.predictedHeadingError.rmsRad),
                   units::radToDeg(s.maxPredictedHeadingErrorRad)),
            r.method == MagCalMethod::MinMax
                ? "use the ellipsoid calibration (full soft iron), or remove the magnetic parts "
                  "near the sensor"
                : "reduce the residual: keep away from metal and retry");
    r.verdict = r.issues.empty() ? MagVerdict::Good : r.issues.front().verdict;
}

}  // namespace

const char* toString(MagCalMethod method) {
    switch (method) {
        case MagCalMethod::MinMax:
            return "minmax";
        case MagCalMethod::Ellipsoid:
            return "ellipsoid";
        case MagCalMethod::Both:
            return "both";
    }
    return "?";
}

const char* toString(MagVerdict verdict) {
    switch (verdict) {
        case MagVerdict::Good:
            return "good";
        case MagVerdict::TooFewSamples:
            return "too few samples";
        case MagVerdict::Saturation:
            return "saturation";
        case MagVerdict::FitNotConverged:
            return "fit did not converge";
        case MagVerdict::InsufficientCoverage:
            return "insufficient coverage";
        case MagVerdict::ResidualTooHigh:
            return "residual too high";
        case MagVerdict::FieldFarFromModel:
            return "field far from the model";
        case MagVerdict::DipInconsistent:
            return "dip angle inconsistent";
        case MagVerdict::HeadingErrorTooHigh:
            return "heading error too high";
    }
    return "?";
}

MagCalReport calibrateMagnetometer(const MagCalInput& input, MagCalMethod method,
                                   const MagQualitySettings& s,
                                   const EllipsoidFitSettings& fitSettings) {
    MagCalReport r;
    r.method = method;
    r.totalSamples = input.mag.size();
    const bool haveAccel = input.accel.size() == input.mag.size();

    // Screening: the spike filter releases each sample one step late, so track its index.
    SpikeFilter<double> filter(s.spikes);
    MinMaxCollector<double> collector;
    UsedSamples used;
    std::size_t heldIndex = 0;
    auto take = [&](SpikeOutcome outcome, const Vector3d& released) {
        if (outcome != SpikeOutcome::Accepted) return;
        collector.add(released);
        used.mag.push_back(released);
        used.accel.push_back(haveAccel && input.accel[heldIndex].allFinite()
                                 ? std::optional<Vector3d>(input.accel[heldIndex])
                                 : std::nullopt);
    };
    for (std::size_t i = 0; i < input.mag.size(); ++i) {
        const bool flagged =
            !input.magValid.empty() && i < input.magValid.size() && !input.magValid[i];
        const bool finite = input.mag[i].allFinite();
        r.overflowSamples += flagged;
        r.nonFiniteSamples += !flagged && !finite;
        Vector3d released;
        const SpikeOutcome outcome = filter.push(input.mag[i], !flagged && finite, released);
        take(outcome, released);
        if (!flagged && finite) heldIndex = i;
    }
    Vector3d last;
    if (filter.flush(last)) take(SpikeOutcome::Accepted, last);
    r.spikeSamples = filter.spikes();
    r.usedSamples = used.mag.size();

    r.extremes = collector.extremes();
    // Extremes of fewer samples than the minimum are no calibration (3 samples give S = 6):
    // invalid, identity, like extremes that cannot be used.
    if (r.usedSamples >= s.minSamples) {
        const auto printed = paperCalibration(r.extremes, PaperScaleForm::AsPrinted);
        const auto symmetric = paperCalibration(r.extremes, PaperScaleForm::Symmetric);
        r.paperValid = printed && symmetric;
        if (r.paperValid) {
            r.paper = *printed;
            r.paperSymmetric = *symmetric;
        }
    }

    r.ellipsoid = fitEllipsoid(used.mag, fitSettings);
    const bool fitOk = r.ellipsoid.diagnostics.ok();
    r.diagonal = fitDiagonal(used.mag, fitSettings, fitOk ? &r.ellipsoid.model : nullptr);

    const Correction ellipsoidCorrection = [&](const Vector3d& m) {
        return r.ellipsoid.model.apply(m);
    };
    const Correction paperCorrection = [&](const Vector3d& m) { return r.paper.apply(m); };

    double inclination = s.defaultInclinationRad;
    if (input.expected) {
        inclination = input.expected->inclinationRad;
    } else if (fitOk) {
        if (auto dip = dipCheck(used, ellipsoidCorrection, &r.ellipsoid.diagnostics.inlier, s))
            inclination = dip->medianRad;
    }
    if (fitOk) {
        r.diagonalCost = levelTurnHeadingError(
            r.ellipsoid.model, [&](const Vector3d& m) { return r.diagonal.model.apply(m); },
            inclination);
    }
    r.paperQuality = evaluate(used, paperCorrection, r.ellipsoid, input, s, inclination);
    r.ellipsoidQuality = evaluate(used, ellipsoidCorrection, r.ellipsoid, input, s, inclination);

    // Coverage: directions of the best calibration available.
    std::vector<Vector3d> directions;
    directions.reserve(used.mag.size());
    Vector3d mean = Vector3d::Zero();
    for (const auto& m : used.mag) mean += m;
    if (!used.mag.empty()) mean /= static_cast<double>(used.mag.size());
    for (const auto& m : used.mag) {
        directions.push_back(fitOk                    ? r.ellipsoid.model.apply(m)
                             : r.paperValid ? r.paperSymmetric.apply(m)
                                                      : Vector3d(m - mean));
    }
    std::optional<double> knownDip;
    if (input.expected) knownDip = input.expected->inclinationRad;
    r.coverage = computeCoverage(directions, s.coverage, knownDip);

    if (used.mag.size() >= 3) {
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const auto& m : used.mag) cov += (m - mean) * (m - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(cov / static_cast<double>(used.mag.size()));
        const Vector3d ev = eig.eigenvalues().cwiseMax(0.0);  // ascending
        r.sampleThickness = ev[2] > 0 ? std::sqrt(ev[0] / ev[2]) : 0.0;
        r.thinnestDirection = eig.eigenvectors().col(0);
    }

    judge(r, input, s);
    return r;
}

}  // namespace imu::calibration
