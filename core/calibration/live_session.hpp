#pragma once
// The guided calibration's collector (host side, Qt-free): takes RAW_IMU counts as they arrive,
// keeps per-axis min/max, the coverage of field directions, a rate, warnings and a progress
// figure, and hands over to calibrateMagnetometer() at the end.
//
// Progress: up to 95 from coverage, axis spread and sample count (cheap, per sample). When those
// gates are met the real fit runs (then again every `refitEverySamples` while it is not good);
// progress is 100 only with a Good fit, otherwise it holds at 95 and the hint says why. So good
// data always completes and bad data always says what is wrong.
//
// Cost per sample: the spike screen, the min/max collector and one cell lookup; the coverage is
// re-binned only when the centre estimate moves (rare once the extremes settle).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibration/mag_calibration.hpp"
#include "sensors/gy85.hpp"

namespace imu::calibration {

struct LiveSessionSettings {
    int magGain = gy85::hmc5883l::kDefaultGain;  // HMC5883L CRB gain GN0..GN7 of the RAW_IMU counts
    double accelLsbPerG = gy85::adxl345::kLsbPerG;  // ADXL345 full resolution
    std::size_t targetSamples = 600;                // sample part of the progress is full here
    std::size_t refitEverySamples = 200;            // fit again after this many new samples
    int nearSaturationCounts = 1900;                // |count| above this warns (range -2048..2047)
    double spikeWarnFraction = 0.01;                // spikes / samples above this warns
    double rebinCenterShiftRelative = 0.02;  // re-bin when the centre moves this share of |field|
    MagCalMethod method = MagCalMethod::Both;
    MagQualitySettings quality{};
    EllipsoidFitSettings fit{};
    std::optional<ExpectedField> expected;  // WMM at the location, when known
};

enum class LiveWarning : std::uint8_t {
    Saturation,      // overflow (-4096) samples
    NearSaturation,  // counts close to the range end
    Spikes,          // many samples rejected by the spike screen
    InvalidGain,     // counts arrived with an unknown gain
};
const char* toString(LiveWarning w);

struct LiveWarningText {
    LiveWarning warning;
    std::string text;  // what was seen and what to do
};

struct LiveAxis {
    double min = 0, max = 0, current = 0;  // uT; min > max until the axis has data
};

struct LiveStatus {
    std::size_t received = 0;  // samples handed in (not while paused)
    std::size_t accepted = 0;  // passed overflow and spike screens
    std::size_t overflow = 0;  // -4096 on an axis
    std::size_t spikes = 0;
    std::size_t ignoredWhilePaused = 0;
    double rateHz = 0;               // over the last second of sample time
    std::array<LiveAxis, 3> axes{};  // body x, y, z
    int cellCount = 0;
    int coveredCells = 0;
    double coveredFraction = 0;  // 0..1, of equal-area directions
    AxisSpread axisSpread{};
    std::vector<MissingFace> missing;  // faces with uncovered cells, worst first
    std::string hint;                  // the one next thing to do, in plain words
    std::string hintDetail;            // longer form (where to point what)
    std::vector<LiveWarningText> warnings;
    double progress = 0;  // 0..100, 100 only with a Good fit
    bool paused = false;
    bool fitRun = false;                    // a fit has been tried
    std::optional<MagVerdict> lastVerdict;  // of the last fit
};

// Why progress is not at 100 yet, named like the final verdict would name it. `verdict` is empty
// when nothing blocks (progress 100) or only the fit is still to run ("the fit is running.").
struct LiveBlocker {
    std::optional<MagVerdict> verdict;
    std::string why;  // e.g. "40 % of the field directions covered, 65 % needed."
};

class LiveCalibrationSession {
  public:
    explicit LiveCalibrationSession(LiveSessionSettings settings = {});

    // One RAW_IMU: HMC5883L counts (body x, y, z; -4096 = overflow) and ADXL345 counts.
    // t in seconds, any monotonic origin.
    void addRawImu(double t, const std::array<std::int16_t, 3>& magCounts,
                   const std::array<std::int16_t, 3>& accelCounts);
    // Already in SI (uT, m/s^2); accel may be absent.
    void addSample(double t, const Eigen::Vector3d& magUt, bool magValid,
                   const std::optional<Eigen::Vector3d>& accel = std::nullopt);

    // A dropped link: samples are ignored until resume(); nothing collected is lost.
    void pause();
    void resume();
    bool paused() const { return paused_; }
    // Starts over (same settings).
    void reset();

    LiveStatus status() const;
    LiveBlocker blocker(const LiveStatus& status) const;
    double progress() const { return progress_; }
    // The last fit, when one ran.
    const std::optional<MagCalReport>& lastFit() const { return lastFit_; }
    // Per equal-area cell sample counts (for a sphere view) and the cell geometry.
    const std::vector<int>& samplesPerCell() const { return cellSamples_; }
    const SphereCells& cells() const { return cells_; }
    // Every sample received (raw, unscreened) as calibrateMagnetometer takes them.
    const MagCalInput& samples() const { return input_; }
    const LiveSessionSettings& settings() const { return settings_; }

    // The full report on every sample collected: paper S/B and the ellipsoid side by side.
    MagCalReport finish() const;

  private:
    void add(double t, const Eigen::Vector3d& magUt, bool magValid,
             const std::optional<Eigen::Vector3d>& accel, bool overflow);
    void screen(const Eigen::Vector3d& magUt, bool valid);
    void updateCenter();
    void bin(const Eigen::Vector3d& magUt, int sign);
    void rebin();
    void updateProgress();
    void runFit();

    LiveSessionSettings settings_;
    SphereCells cells_;
    MagCalInput input_;
    std::vector<bool> accepted_;  // per sample of input_: passed the live screen
    SpikeFilter<double> spikeFilter_;
    MinMaxCollector<double> minMax_;
    std::size_t heldIndex_ = 0;  // the sample the spike filter holds
    bool holding_ = false;
    std::size_t spikesBefore_ = 0;  // spikes of earlier filters (reset on resume)
    std::size_t acceptedCount_ = 0;
    std::size_t overflow_ = 0;
    std::size_t nearSaturation_ = 0;
    std::size_t invalidGain_ = 0;
    std::size_t ignoredWhilePaused_ = 0;
    Eigen::Vector3d current_ = Eigen::Vector3d::Zero();
    bool paused_ = false;

    // Coverage against the binned centre.
    bool binning_ = false;
    Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
    double radius_ = 0;
    std::vector<int> cellSamples_;
    int coveredCells_ = 0;
    Eigen::Vector3d dirSum_ = Eigen::Vector3d::Zero(), dirSumSq_ = Eigen::Vector3d::Zero();
    std::size_t dirCount_ = 0;
    std::vector<int> cellFace_;
    std::array<int, 6> faceCells_{}, faceCovered_{};

    // Rate over a one-second window of sample time.
    double windowStart_ = 0;
    std::size_t windowCount_ = 0;
    bool windowStarted_ = false;
    double rateHz_ = 0;

    double progress_ = 0;
    std::optional<MagCalReport> lastFit_;
    std::size_t fitAtSamples_ = 0;
};

}  // namespace imu::calibration
