#pragma once
// Streaming spike and overflow screen for magnetometer samples (header-only, allocation-free).
// A sample is a spike when it lies far from the midpoint of its two valid neighbours while those
// neighbours agree with each other better than with it: a genuine rotation moves the field along
// a smooth path, so the middle sample stays near the midpoint however fast the board turns.
// The verdict on a sample needs the next one, so samples come out one step late.
#include <cmath>
#include <cstddef>

#include "math/quaternion.hpp"

namespace imu::calibration {

template <typename T>
struct SpikeFilterSettings {
    // Deviation from the neighbours' midpoint, as a fraction of the midpoint's norm, above
    // which a sample is a spike (0.15 = 15 % of the field).
    T relativeThreshold = T(0.15);
    // Absolute floor of that deviation, in the samples' unit (uT): noise never counts as a spike.
    T absoluteFloor = T(2);
};

enum class SpikeOutcome {
    None,      // nothing released yet (first sample, or the sample was invalid)
    Accepted,  // `released` holds the previous sample, good
    Spike,     // `released` holds the previous sample, rejected as a spike
};

template <typename T>
class SpikeFilter {
  public:
    using Vec3 = quat::Vec3<T>;

    explicit SpikeFilter(const SpikeFilterSettings<T>& settings = {}) : settings_(settings) {}

    // valid=false (overflow, sensor flag) or a non-finite value: counted, ignored, and it does
    // not break the neighbour chain.
    SpikeOutcome push(const Vec3& sample, bool valid, Vec3& released) {
        if (!valid || !sample.allFinite()) {
            ++invalid_;
            return SpikeOutcome::None;
        }
        SpikeOutcome outcome = SpikeOutcome::None;
        if (held_ > 0) {
            const bool spike = held_ >= 2 && isSpike(before_, current_, sample);
            released = current_;
            outcome = spike ? SpikeOutcome::Spike : SpikeOutcome::Accepted;
            if (spike) {
                ++spikes_;
            } else {
                ++accepted_;
                before_ = current_;  // a spike never serves as a neighbour
            }
        }
        if (outcome != SpikeOutcome::Spike && held_ < 2) ++held_;
        current_ = sample;
        return outcome;
    }

    // Releases the last held sample (no next neighbour: accepted unchecked).
    bool flush(Vec3& released) {
        if (held_ == 0) return false;
        released = current_;
        ++accepted_;
        held_ = 0;
        return true;
    }

    std::size_t accepted() const { return accepted_; }
    std::size_t spikes() const { return spikes_; }
    std::size_t invalid() const { return invalid_; }

  private:
    bool isSpike(const Vec3& before, const Vec3& middle, const Vec3& after) const {
        const Vec3 midpoint = (before + after) / T(2);
        const T deviation = (middle - midpoint).norm();
        const T threshold =
            std::fmax(settings_.relativeThreshold * midpoint.norm(), settings_.absoluteFloor);
        return deviation > threshold && deviation > (after - before).norm();
    }

    SpikeFilterSettings<T> settings_;
    Vec3 before_{Vec3::Zero()};
    Vec3 current_{Vec3::Zero()};
    int held_ = 0;  // valid samples available: 1 = current_, 2 = before_ and current_
    std::size_t accepted_ = 0;
    std::size_t spikes_ = 0;
    std::size_t invalid_ = 0;
};

}  // namespace imu::calibration
