#pragma once
// The firmware's streaming calibration: overflow and spike screen, then the robust min/max
// collector, then the paper's S and B (eq. 2, 3). Header-only, allocation-free.
#include <cstddef>

#include "calibration/paper_minmax.hpp"
#include "calibration/spike_filter.hpp"

namespace imu::calibration {

template <typename T, int Agree = 3>
class RobustMinMax {
  public:
    explicit RobustMinMax(const SpikeFilterSettings<T>& settings = {}) : filter_(settings) {}

    // valid=false for an HMC5883L overflow (-4096) or a sample the driver flagged.
    void add(const quat::Vec3<T>& m, bool valid = true) {
        quat::Vec3<T> released;
        const SpikeOutcome outcome = filter_.push(m, valid, released);
        if (outcome == SpikeOutcome::Accepted) collector_.add(released);
    }
    void finish() {
        quat::Vec3<T> released;
        if (filter_.flush(released)) collector_.add(released);
    }

    std::optional<BasicScaleBias<T>> calibration(
        PaperScaleForm form = PaperScaleForm::AsPrinted) const {
        return paperCalibration(collector_.extremes(), form);
    }
    const AxisExtremes<T>& extremes() const { return collector_.extremes(); }
    std::size_t acceptedSamples() const { return filter_.accepted(); }
    std::size_t rejectedSpikes() const { return filter_.spikes(); }
    std::size_t invalidSamples() const { return filter_.invalid(); }

  private:
    SpikeFilter<T> filter_;
    MinMaxCollector<T, Agree> collector_;
};

}  // namespace imu::calibration
