#include "calibration/live_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibration/hmc5883l_scale.hpp"
#include "estimation/imu_sample.hpp"

namespace imu::calibration {
namespace {

using Eigen::Vector3d;

constexpr std::size_t kMinSamplesToBin = 20;
constexpr double kMinRangeToBinMicroTesla = 10.0;
constexpr double kProgressBeforeFit = 95.0;

// The short form of faceHint(): what to do so the field shows along that face.
const char* shortFaceHint(BodyFace face) {
    switch (face) {
        case BodyFace::Nose:
            return "point the nose north and tilt it down";
        case BodyFace::Tail:
            return "face south and tilt the nose up";
        case BodyFace::Right:
            return "face west and roll onto the right side";
        case BodyFace::Left:
            return "face east and roll onto the left side";
        case BodyFace::Bottom:
            return "hold it level, right way up, and turn it round";
        case BodyFace::Top:
            return "turn it upside down and turn it round";
    }
    return "keep turning";
}

// Little spread of the field direction along a body axis: that component never changed, so the
// board needs turning about one of the other two axes.
const char* spreadHint(int axis) {
    switch (axis) {
        case 0:
            return "turn about Z: yaw it round, then stand it on its nose and tail";
        case 1:
            return "turn about X: roll it left and right, all the way round";
        default:
            return "turn about Y: tilt the nose down and up, all the way over";
    }
}

std::string percent(const char* fmt, double a, double b = 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, fmt, a, b);
    return buf;
}

}  // namespace

const char* toString(LiveWarning w) {
    switch (w) {
        case LiveWarning::Saturation:
            return "saturation";
        case LiveWarning::NearSaturation:
            return "near saturation";
        case LiveWarning::Spikes:
            return "spikes";
        case LiveWarning::InvalidGain:
            return "invalid gain";
    }
    return "?";
}

LiveCalibrationSession::LiveCalibrationSession(LiveSessionSettings settings)
    : settings_(std::move(settings)),
      cells_(settings_.quality.coverage.cells),
      spikeFilter_(settings_.quality.spikes) {
    input_.expected = settings_.expected;
    cellSamples_.assign(static_cast<std::size_t>(cells_.cellCount()), 0);
    cellFace_.resize(cellSamples_.size());
    for (int c = 0; c < cells_.cellCount(); ++c) {
        const Vector3d center = cells_.cellCenter(c);
        int best = 0;
        for (int f = 1; f < 6; ++f)
            if (center.dot(faceAxis(BodyFace(f))) > center.dot(faceAxis(BodyFace(best)))) best = f;
        cellFace_[static_cast<std::size_t>(c)] = best;
        ++faceCells_[static_cast<std::size_t>(best)];
    }
}

void LiveCalibrationSession::reset() {
    *this = LiveCalibrationSession(settings_);
}

void LiveCalibrationSession::addRawImu(double t, const std::array<std::int16_t, 3>& magCounts,
                                       const std::array<std::int16_t, 3>& accelCounts) {
    if (paused_) {
        ++ignoredWhilePaused_;
        return;
    }
    const Vector3d counts(magCounts[0], magCounts[1], magCounts[2]);
    Vector3d mag = Vector3d::Constant(NAN);
    bool valid = hmc5883lCountsToMicroTesla(counts, settings_.magGain, mag);
    if (!valid && !hmc5883lIsOverflow(counts) &&
        gy85::hmc5883l::lsbPerGauss(settings_.magGain) == 0)
        ++invalidGain_;
    if (!hmc5883lIsOverflow(counts)) {
        for (std::int16_t c : magCounts)
            if (std::abs(int(c)) > settings_.nearSaturationCounts) {
                ++nearSaturation_;
                break;
            }
    }
    const double perCount = kGravity<double> / settings_.accelLsbPerG;
    const Vector3d accel = Vector3d(accelCounts[0], accelCounts[1], accelCounts[2]) * perCount;
    if (!valid) mag = Vector3d::Constant(NAN);  // flagged invalid, counted
    add(t, mag, valid, accel, hmc5883lIsOverflow(counts));
}

void LiveCalibrationSession::addSample(double t, const Vector3d& magUt, bool magValid,
                                       const std::optional<Vector3d>& accel) {
    if (paused_) {
        ++ignoredWhilePaused_;
        return;
    }
    add(t, magUt, magValid, accel, !magValid);
}

void LiveCalibrationSession::add(double t, const Vector3d& magUt, bool magValid,
                                 const std::optional<Vector3d>& accel, bool overflow) {
    const bool valid = magValid && magUt.allFinite();
    input_.mag.push_back(magUt);
    input_.magValid.push_back(valid);
    input_.accel.push_back(accel && accel->allFinite() ? *accel : Vector3d::Constant(NAN));
    accepted_.push_back(false);
    if (overflow) ++overflow_;
    if (valid) current_ = magUt;

    if (!windowStarted_ || t < windowStart_ || t - windowStart_ > 2.0) {
        windowStarted_ = true;
        windowStart_ = t;
        windowCount_ = 0;
    } else {
        ++windowCount_;
        if (t - windowStart_ >= 1.0) {
            rateHz_ = double(windowCount_) / (t - windowStart_);
            windowStart_ = t;
            windowCount_ = 0;
        }
    }

    screen(magUt, valid);
    updateProgress();
}

void LiveCalibrationSession::screen(const Vector3d& magUt, bool valid) {
    Vector3d released;
    const SpikeOutcome outcome = spikeFilter_.push(magUt, valid, released);
    if (outcome == SpikeOutcome::Accepted) {
        accepted_[heldIndex_] = true;
        ++acceptedCount_;
        minMax_.add(released);
        updateCenter();
        if (binning_) bin(released, +1);
    }
    if (valid) {
        heldIndex_ = input_.mag.size() - 1;
        holding_ = true;
    }
}

void LiveCalibrationSession::updateCenter() {
    const AxisExtremes<double>& e = minMax_.extremes();
    if (!e.range().allFinite()) return;
    const Vector3d center = e.center();
    const double radius = e.range().maxCoeff() / 2;
    if (!binning_) {
        if (acceptedCount_ < kMinSamplesToBin || 2 * radius < kMinRangeToBinMicroTesla) return;
        binning_ = true;
    } else if ((center - center_).norm() <= settings_.rebinCenterShiftRelative * radius) {
        return;
    }
    center_ = center;
    radius_ = radius;
    rebin();
}

void LiveCalibrationSession::bin(const Vector3d& magUt, int sign) {
    const Vector3d d = magUt - center_;
    const double n = d.norm();
    if (!(n > 0)) return;
    const int cell = cells_.cellOf(d);
    int& count = cellSamples_[static_cast<std::size_t>(cell)];
    const int need = settings_.quality.coverage.minSamplesPerCell;
    const bool wasCovered = count >= need;
    count += sign;
    const bool isCovered = count >= need;
    if (wasCovered != isCovered) {
        const int delta = isCovered ? 1 : -1;
        coveredCells_ += delta;
        faceCovered_[static_cast<std::size_t>(cellFace_[static_cast<std::size_t>(cell)])] += delta;
    }
    const Vector3d u = d / n;
    dirSum_ += sign * u;
    dirSumSq_ += sign * u.cwiseProduct(u);
    dirCount_ = static_cast<std::size_t>(static_cast<long>(dirCount_) + sign);
}

void LiveCalibrationSession::rebin() {
    std::fill(cellSamples_.begin(), cellSamples_.end(), 0);
    faceCovered_.fill(0);
    coveredCells_ = 0;
    dirSum_.setZero();
    dirSumSq_.setZero();
    dirCount_ = 0;
    for (std::size_t i = 0; i < input_.mag.size(); ++i)
        if (accepted_[i]) bin(input_.mag[i], +1);
}

void LiveCalibrationSession::pause() {
    if (paused_) return;
    paused_ = true;
    // The samples either side of the gap are no neighbours: release the held one now.
    Vector3d released;
    if (spikeFilter_.flush(released) && holding_) {
        accepted_[heldIndex_] = true;
        ++acceptedCount_;
        minMax_.add(released);
        updateCenter();
        if (binning_) bin(released, +1);
    }
    holding_ = false;
    spikesBefore_ += spikeFilter_.spikes();
    spikeFilter_ = SpikeFilter<double>(settings_.quality.spikes);
    minMax_.breakChain();
    windowStarted_ = false;
    rateHz_ = 0;
}

void LiveCalibrationSession::resume() {
    paused_ = false;
}

void LiveCalibrationSession::updateProgress() {
    const MagQualitySettings& q = settings_.quality;
    const double covered = double(coveredCells_) / cells_.cellCount();
    const double coverageScore = std::min(1.0, covered / std::max(1e-9, q.minCoverageFraction));
    double spreadScore = 0;
    if (dirCount_ > 0) {
        spreadScore = 1;
        const Vector3d mean = dirSum_ / double(dirCount_);
        for (int i = 0; i < 3; ++i) {
            const double spread =
                std::sqrt(std::max(0.0, dirSumSq_[i] / double(dirCount_) - mean[i] * mean[i]));
            spreadScore = std::min(spreadScore, spread / std::max(1e-9, q.minAxisSpread));
        }
        spreadScore = std::min(1.0, spreadScore);
    }
    const std::size_t needSamples = std::max(q.minSamples, settings_.targetSamples);
    const double sampleScore = std::min(1.0, double(acceptedCount_) / double(needSamples));
    const double before =
        kProgressBeforeFit * (0.6 * coverageScore + 0.2 * spreadScore + 0.2 * sampleScore);
    progress_ = std::max(progress_, std::min(kProgressBeforeFit, before));

    const bool gates = coverageScore >= 1 && spreadScore >= 1 && sampleScore >= 1;
    if (!gates || (lastFit_ && lastFit_->good())) return;
    if (!lastFit_ || acceptedCount_ >= fitAtSamples_ + settings_.refitEverySamples) runFit();
}

void LiveCalibrationSession::runFit() {
    lastFit_ = finish();
    fitAtSamples_ = acceptedCount_;
    if (lastFit_->good()) progress_ = 100;
}

MagCalReport LiveCalibrationSession::finish() const {
    return calibrateMagnetometer(input_, settings_.method, settings_.quality, settings_.fit);
}

LiveStatus LiveCalibrationSession::status() const {
    LiveStatus s;
    s.received = input_.mag.size();
    s.accepted = acceptedCount_;
    s.overflow = overflow_;
    s.spikes = spikesBefore_ + spikeFilter_.spikes();
    s.ignoredWhilePaused = ignoredWhilePaused_;
    s.rateHz = rateHz_;
    const AxisExtremes<double>& e = minMax_.extremes();
    for (int i = 0; i < 3; ++i)
        s.axes[static_cast<std::size_t>(i)] = {e.min[i], e.max[i], current_[i]};
    s.cellCount = cells_.cellCount();
    s.coveredCells = coveredCells_;
    s.coveredFraction = double(coveredCells_) / cells_.cellCount();
    if (dirCount_ > 0) {
        const Vector3d mean = dirSum_ / double(dirCount_);
        for (int i = 0; i < 3; ++i)
            s.axisSpread.spread[i] =
                std::sqrt(std::max(0.0, dirSumSq_[i] / double(dirCount_) - mean[i] * mean[i]));
    }
    std::optional<double> dip;
    if (settings_.expected) dip = settings_.expected->inclinationRad;
    for (int f = 0; f < 6; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        const double missing =
            faceCells_[fi] > 0 ? 1.0 - double(faceCovered_[fi]) / faceCells_[fi] : 0.0;
        if (missing > settings_.quality.coverage.faceMissingFraction)
            s.missing.push_back({BodyFace(f), missing, faceHint(BodyFace(f), dip)});
    }
    std::sort(s.missing.begin(), s.missing.end(), [](const MissingFace& a, const MissingFace& b) {
        return a.missingFraction > b.missingFraction;
    });
    s.progress = progress_;
    s.paused = paused_;
    s.fitRun = lastFit_.has_value();
    if (lastFit_) s.lastVerdict = lastFit_->verdict;

    // The one next thing to do.
    int lowAxis = -1;
    for (int i = 0; i < 3; ++i)
        if (dirCount_ > 0 && s.axisSpread.spread[i] < settings_.quality.minAxisSpread &&
            (lowAxis < 0 || s.axisSpread.spread[i] < s.axisSpread.spread[lowAxis]))
            lowAxis = i;
    const std::size_t needSamples = std::max(settings_.quality.minSamples, settings_.targetSamples);
    if (paused_) {
        s.hint = "paused: waiting for the link";
    } else if (lastFit_ && lastFit_->good()) {
        s.hint = "done: the calibration is good";
    } else if (lastFit_ && !lastFit_->issues.empty() &&
               s.coveredFraction >= settings_.quality.minCoverageFraction) {
        s.hint = lastFit_->issues.front().hint;
        s.hintDetail = lastFit_->issues.front().reason;
    } else if (!binning_) {
        s.hint = "turn the board slowly through every orientation";
    } else if (lowAxis >= 0 && s.coveredFraction < 0.3) {
        s.hint = spreadHint(lowAxis);
    } else if (!s.missing.empty()) {
        s.hint = shortFaceHint(s.missing.front().face);
        s.hintDetail = s.missing.front().hint;
    } else if (lowAxis >= 0) {
        s.hint = spreadHint(lowAxis);
    } else if (s.coveredFraction < settings_.quality.minCoverageFraction) {
        s.hint = "keep turning into the directions not yet covered";
    } else if (acceptedCount_ < needSamples) {
        s.hint = "keep turning slowly: " + std::to_string(needSamples - acceptedCount_) +
                 " more samples";
    } else {
        s.hint = "keep turning slowly";
    }

    if (overflow_ > 0)
        s.warnings.push_back(
            {LiveWarning::Saturation,
             percent("the magnetometer saturated (overflow) in %.0f samples: choose a higher "
                     "gain (GN) or move away from magnets",
                     double(overflow_))});
    if (nearSaturation_ > 0)
        s.warnings.push_back(
            {LiveWarning::NearSaturation,
             percent("%.0f samples within %.0f counts of the range end: the field is close to "
                     "saturating; a higher gain (GN) gives more headroom",
                     double(nearSaturation_), double(2048 - settings_.nearSaturationCounts))});
    if (s.received > 0 && double(s.spikes) > settings_.spikeWarnFraction * double(s.received))
        s.warnings.push_back(
            {LiveWarning::Spikes,
             percent("%.0f spikes rejected (%.1f %% of the samples): check the wiring and keep "
                     "away from motors and switching electronics",
                     double(s.spikes), 100.0 * double(s.spikes) / double(s.received))});
    if (invalidGain_ > 0)
        s.warnings.push_back({LiveWarning::InvalidGain,
                              percent("gain GN%.0f is not an HMC5883L gain (0..7): %.0f samples "
                                      "could not be converted",
                                      settings_.magGain, double(invalidGain_))});
    return s;
}

namespace {
int firstNarrowAxis(const AxisSpread& spread, double minimum) {
    for (int a = 0; a < 3; ++a)
        if (spread.spread[a] < minimum) return a;
    return -1;
}
}  // namespace

LiveBlocker LiveCalibrationSession::blocker(const LiveStatus& st) const {
    LiveBlocker b;
    if (st.progress >= 100) return b;
    const MagQualitySettings& q = settings_.quality;
    char buf[160];
    if (lastFit_ && !lastFit_->good() && !lastFit_->issues.empty()) {
        b.verdict = lastFit_->verdict;
        b.why = lastFit_->issues.front().reason;
    } else if (st.coveredFraction < q.minCoverageFraction) {
        b.verdict = MagVerdict::InsufficientCoverage;
        std::snprintf(buf, sizeof buf, "%.0f %% of the field directions covered, %.0f %% needed.",
                      st.coveredFraction * 100, q.minCoverageFraction * 100);
        b.why = buf;
    } else if (const int a = firstNarrowAxis(st.axisSpread, q.minAxisSpread); a >= 0) {
        b.verdict = MagVerdict::InsufficientCoverage;
        std::snprintf(buf, sizeof buf,
                      "the field hardly moves along body %c (spread %.2f, %.2f needed).", "XYZ"[a],
                      st.axisSpread.spread[a], q.minAxisSpread);
        b.why = buf;
    } else if (const std::size_t need = std::max(q.minSamples, settings_.targetSamples);
               st.accepted < need) {
        b.verdict = MagVerdict::TooFewSamples;
        std::snprintf(buf, sizeof buf, "%zu of %zu samples.", st.accepted, need);
        b.why = buf;
    } else {
        b.why = "the fit is running.";
    }
    return b;
}

}  // namespace imu::calibration
