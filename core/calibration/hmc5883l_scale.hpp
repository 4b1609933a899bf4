#pragma once
// HMC5883L raw counts to microtesla (sensors.md): gain GN0..GN7 in LSB/gauss, 1 G = 100 uT,
// and -4096 on an axis marks an overflow (the whole sample must be rejected).
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"

namespace imu::calibration {

inline constexpr int kHmc5883lOverflowCount = -4096;
inline constexpr int kHmc5883lGainCount = 8;
inline constexpr int kHmc5883lMinCount = -2048;
inline constexpr int kHmc5883lMaxCount = 2047;

// LSB per gauss for CRB gain GN0..GN7; 0 for an unknown gain.
constexpr int hmc5883lLsbPerGauss(int gain) {
    constexpr int kTable[kHmc5883lGainCount] = {1370, 1090, 820, 660, 440, 390, 330, 230};
    return (gain >= 0 && gain < kHmc5883lGainCount) ? kTable[gain] : 0;
}

template <typename T>
constexpr T kMicroTeslaPerGauss = T(100);

// True when any axis reads the overflow code (counts may come as floating values from a file).
template <typename T>
bool hmc5883lIsOverflow(const quat::Vec3<T>& counts) {
    for (int i = 0; i < 3; ++i) {
        if (std::lround(counts[i]) == kHmc5883lOverflowCount) return true;
    }
    return false;
}

// Converts counts to uT. Returns false (and leaves out alone) on overflow, on an unknown gain
// or on a non-finite count.
template <typename T>
bool hmc5883lCountsToMicroTesla(const quat::Vec3<T>& counts, int gain, quat::Vec3<T>& out) {
    const int lsbPerGauss = hmc5883lLsbPerGauss(gain);
    if (lsbPerGauss == 0 || !counts.allFinite() || hmc5883lIsOverflow(counts)) return false;
    out = counts * (kMicroTeslaPerGauss<T> / T(lsbPerGauss));
    return true;
}

}  // namespace imu::calibration
