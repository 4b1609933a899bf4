#pragma once
// The per-axis scale and offset of the paper's eq. 1 (Hue et al.): M_hc = S * M_do + B, the one
// form the firmware holds (MAG_SX..SZ, MAG_BX..BZ). The paper's min/max (eq. 2, 3) and the
// ellipsoid's diagonal fit deliver it; the calibration file, the GUI wizard, the write-back and
// the CLI carry it. Header-only, allocation-free.
#include "math/quaternion.hpp"

namespace imu::calibration {

template <typename T>
struct BasicScaleBias {
    quat::Vec3<T> scale{quat::Vec3<T>::Ones()};   // S, no unit
    quat::Vec3<T> offset{quat::Vec3<T>::Zero()};  // B, in the unit of the samples (uT on the host)

    // Eq. 1.
    quat::Vec3<T> apply(const quat::Vec3<T>& measured) const {
        return scale.cwiseProduct(measured) + offset;
    }
};

using ScaleBias = BasicScaleBias<double>;

}  // namespace imu::calibration
