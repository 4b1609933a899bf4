#pragma once
// asin(s) computed as atan2(s, sqrt(1 - s^2)), s clamped to [-1, 1]. The firmware links atan2f
// anyway; asinf would add about 0.7 kB of flash that the STM32F103C8 image does not have. Equal
// to std::asin to rounding, and better conditioned near +-1.
#include <cmath>
#include <concepts>

namespace imu {

template <std::floating_point T>
T asinViaAtan2(T s) {
    s = s > T(1) ? T(1) : (s < T(-1) ? T(-1) : s);
    return std::atan2(s, std::sqrt((T(1) - s) * (T(1) + s)));
}

}  // namespace imu
