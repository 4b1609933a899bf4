#pragma once
// Single-precision sine and cosine for the Cortex-M images, which define newlib's sinf and cosf
// with them (libm_trig.cpp). newlib's versions reduce any float exactly (Payne-Hanek: 3.4 KB of
// tables and code on a 64 KB part) for arguments this firmware never passes: the filter's angles
// are rotation steps (|w| dt / 2, under 9 rad at gyroRange and maxDt) and headings. Here the
// argument is reduced by k pi/2 in three parts (Cody-Waite), exact enough for |x| up to
// kTrigLargestArgument, and the quadrant's polynomial is fdlibm's kernel on [-pi/4, pi/4].
// Beyond that bound (a corrupted value) the result is that of 0: finite, sin^2 + cos^2 = 1.
// NaN and infinity give NaN, as the standard's do.
#include <cstdint>

namespace imu::fw::cortexm {

// 2^15 pi/2: k pi/2's leading part (9 bits) times k stays exact up to k = 2^15.
inline constexpr float kTrigLargestArgument = 51471.0f;

namespace detail {

// |r| <= pi/4 (a little more where x * 2/pi rounds across a quadrant's edge).
inline float sinKernel(float r) {
    const float r2 = r * r;
    return r + r * r2 *
                   (-1.6666667163e-01f +
                    r2 * (8.3333337680e-03f + r2 * (-1.9841270114e-04f + r2 * 2.7557314297e-06f)));
}
inline float cosKernel(float r) {
    const float r2 = r * r;
    return 1.0f - 0.5f * r2 +
           r2 * r2 *
               (4.1666667908e-02f +
                r2 * (-1.3888889225e-03f + r2 * (2.4801587642e-05f + r2 * -2.7557314297e-07f)));
}

struct Reduced {
    float r;                 // x - k pi/2
    std::uint32_t quadrant;  // k mod 4
};

inline Reduced reduce(float x) {
    constexpr float kTwoOverPi = 6.36619772e-01f;
    constexpr float kPiOver2Part1 = 1.5703125f;       // 9 significant bits
    constexpr float kPiOver2Part2 = 4.83826792e-04f;  // pi/2 - part 1, rounded
    constexpr float kPiOver2Part3 = 2.56328292e-12f;  // what part 2 left out
    if (!(x <= kTrigLargestArgument && x >= -kTrigLargestArgument)) x = 0.0f;
    const float scaled = x * kTwoOverPi;
    const std::int32_t k = static_cast<std::int32_t>(scaled + (scaled < 0.0f ? -0.5f : 0.5f));
    const float kf = static_cast<float>(k);
    const float r = ((x - kf * kPiOver2Part1) - kf * kPiOver2Part2) - kf * kPiOver2Part3;
    return {r, static_cast<std::uint32_t>(k) & 3u};
}

// sin(r + q pi/2).
inline float sinOfQuadrant(float r, std::uint32_t q) {
    switch (q & 3u) {
        case 0:
            return sinKernel(r);
        case 1:
            return cosKernel(r);
        case 2:
            return -sinKernel(r);
        default:
            return -cosKernel(r);
    }
}

}  // namespace detail

// pi/4: no reduction needed (most of the filter's arguments: half rotation steps).
inline constexpr float kTrigKernelArgument = 0.785398163f;

inline float sinFloat(float x) {
    if (x <= kTrigKernelArgument && x >= -kTrigKernelArgument) return detail::sinKernel(x);
    if (x != x || x - x != 0.0f) return x - x;  // NaN or infinity: NaN
    const detail::Reduced d = detail::reduce(x);
    return detail::sinOfQuadrant(d.r, d.quadrant);
}

inline float cosFloat(float x) {
    if (x <= kTrigKernelArgument && x >= -kTrigKernelArgument) return detail::cosKernel(x);
    if (x != x || x - x != 0.0f) return x - x;
    const detail::Reduced d = detail::reduce(x);
    return detail::sinOfQuadrant(d.r, d.quadrant + 1u);  // cos x = sin(x + pi/2)
}

}  // namespace imu::fw::cortexm
