#pragma once
// HMC5883L raw counts to microtesla (sensors.md): gain GN0..GN7 in LSB/gauss (the table is in
// sensors/gy85.hpp), 1 G = 100 uT, and -4096 on an axis marks an overflow (the whole sample must
// be rejected).
#include <cmath>
#include <cstdint>

#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"

namespace imu::calibration {

// True when any axis reads the overflow code (counts may come as floating values from a file).
template <typename T>
bool hmc5883lIsOverflow(const quat::Vec3<T>& counts) {
    for (int i = 0; i < 3; ++i) {
        if (std::lround(counts[i]) == gy85::hmc5883l::kOverflow) return true;
    }
    return false;
}

// Converts counts to uT. Returns false (and leaves out alone) on overflow, on an unknown gain
// or on a non-finite count.
template <typename T>
bool hmc5883lCountsToMicroTesla(const quat::Vec3<T>& counts, int gain, quat::Vec3<T>& out) {
    const int lsbPerGauss = gy85::hmc5883l::lsbPerGauss(gain);
    if (lsbPerGauss == 0 || !counts.allFinite() || hmc5883lIsOverflow(counts)) return false;
    out = counts * (T(units::kMicroTeslaPerGauss) / T(lsbPerGauss));
    return true;
}

}  // namespace imu::calibration
