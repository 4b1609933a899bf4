#pragma once
// The paper's magnetometer calibration (Hue et al., section II), header-only and allocation-free:
//   eq. 1  M_hc = S * M_do + B              (per axis)
//   eq. 2  S_x = MAX(1, (ymax-ymin)/(xmax-xmin), (ymax-ymin)/(zmax-zmin))
//          S_y = MAX(1, (xmax-xmin)/(ymax-ymin), (zmax-zmin)/(ymax-ymin))
//          S_z = MAX(1, (xmax-xmin)/(zmax-zmin), (ymax-ymin)/(zmax-zmin))
//   eq. 3  B_i = ((i_max - i_min)/2 - i_max) * S_i
// Eq. 2's S_x is printed with (ymax-ymin)/(zmax-zmin) where the pattern of S_y and S_z asks for
// (zmax-zmin)/(xmax-xmin); PaperScaleForm::Symmetric is that corrected form, which scales every
// axis to the largest range. AsPrinted is what the paper prints.
#include <cmath>
#include <optional>

#include "calibration/scale_bias.hpp"
#include "math/quaternion.hpp"

namespace imu::calibration {

template <typename T>
struct AxisExtremes {
    quat::Vec3<T> max{quat::Vec3<T>::Constant(-INFINITY)};
    quat::Vec3<T> min{quat::Vec3<T>::Constant(INFINITY)};

    quat::Vec3<T> range() const { return max - min; }  // as in eq. 2: max - min
    quat::Vec3<T> center() const { return (max + min) / T(2); }
    // Every range finite and non-zero (Table I's ranges are negative: max < min as printed).
    bool usable() const {
        const quat::Vec3<T> r = range();
        return r.allFinite() && r[0] != T(0) && r[1] != T(0) && r[2] != T(0);
    }
};

enum class PaperScaleForm { AsPrinted, Symmetric };

// Eq. 2.
template <typename T>
quat::Vec3<T> paperScale(const AxisExtremes<T>& e,
                         PaperScaleForm form = PaperScaleForm::AsPrinted) {
    const quat::Vec3<T> r = e.range();
    const T sx = form == PaperScaleForm::AsPrinted
                     ? std::fmax(T(1), std::fmax(r[1] / r[0], r[1] / r[2]))
                     : std::fmax(T(1), std::fmax(r[1] / r[0], r[2] / r[0]));
    const T sy = std::fmax(T(1), std::fmax(r[0] / r[1], r[2] / r[1]));
    const T sz = std::fmax(T(1), std::fmax(r[0] / r[2], r[1] / r[2]));
    return quat::Vec3<T>(sx, sy, sz);
}

// Eq. 3.
template <typename T>
quat::Vec3<T> paperOffset(const AxisExtremes<T>& e, const quat::Vec3<T>& scale) {
    const quat::Vec3<T> r = e.range();
    return (r / T(2) - e.max).cwiseProduct(scale);
}

// S (eq. 2) and B (eq. 3); empty when the extremes cannot be used.
template <typename T>
std::optional<BasicScaleBias<T>> paperCalibration(const AxisExtremes<T>& e,
                                                  PaperScaleForm form = PaperScaleForm::AsPrinted) {
    if (!e.usable()) return std::nullopt;
    BasicScaleBias<T> c;
    c.scale = paperScale(e, form);
    c.offset = paperOffset(e, c.scale);
    if (!(c.scale.allFinite() && c.offset.allFinite())) return std::nullopt;
    return c;
}

// Streaming per-axis min/max that a single outlier cannot move: an extreme only counts when
// `Agree` consecutive samples all reach it (the max is raised to the smallest of the last Agree
// values, the min lowered to the largest). Feed it screened samples (SpikeFilter).
template <typename T, int Agree = 3>
class MinMaxCollector {
    static_assert(Agree >= 1 && Agree <= 16, "Agree: 1..16 neighbouring samples");

  public:
    void add(const quat::Vec3<T>& m) {
        if (!m.allFinite()) return;
        window_[next_] = m;
        next_ = (next_ + 1) % Agree;
        if (filled_ < Agree) ++filled_;
        ++samples_;
        if (filled_ < Agree) return;
        quat::Vec3<T> lowestOfWindow = window_[0], highestOfWindow = window_[0];
        for (int i = 1; i < Agree; ++i) {
            lowestOfWindow = lowestOfWindow.cwiseMin(window_[i]);
            highestOfWindow = highestOfWindow.cwiseMax(window_[i]);
        }
        extremes_.max = extremes_.max.cwiseMax(lowestOfWindow);
        extremes_.min = extremes_.min.cwiseMin(highestOfWindow);
    }

    // Breaks the neighbour chain (a gap in the data: an overflow, a lost sample).
    void breakChain() { filled_ = 0; }
    void reset() { *this = MinMaxCollector{}; }

    const AxisExtremes<T>& extremes() const { return extremes_; }
    std::size_t samples() const { return samples_; }
    bool ready() const { return extremes_.usable(); }

  private:
    quat::Vec3<T> window_[Agree];
    int next_ = 0;
    int filled_ = 0;
    std::size_t samples_ = 0;
    AxisExtremes<T> extremes_{};
};

}  // namespace imu::calibration
