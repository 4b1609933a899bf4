#pragma once
// The one home of unit conversions: degrees and radians, standard gravity, milli-g, gauss,
// microtesla and nanotesla. Header-only and constexpr (the firmware uses it too). Each name says
// which way it converts, so `x * kDegPerRad` turns radians into degrees and cannot be misread:
//
//   units::radToDeg(q.yaw)          rad -> deg (also for float: radToDeg(1.0f) is float)
//   units::degToRad(30.0)           deg -> rad
//   x * units::kRadPerDeg           the same factors, for code that multiplies or divides itself
//   units::radPerDeg<float>         the factor computed in float (pi_v<float> / 180.0f), as the
//                                   firmware's float parameter path does
//   units::kStandardGravity         9.80665 m/s^2 (CGPM 1901), the "g" of the accelerometers
//
// The variable templates compute in T, so a float constant equals what float code wrote by hand
// (3.14159265f / 180.0f), and a double one equals the double expression (M_PI / 180.0).
#include <concepts>
#include <numbers>

namespace imu::units {

// Angles.
template <std::floating_point T>
inline constexpr T radPerDeg = std::numbers::pi_v<T> / T(180);
template <std::floating_point T>
inline constexpr T degPerRad = T(180) / std::numbers::pi_v<T>;
inline constexpr double kRadPerDeg = radPerDeg<double>;
inline constexpr double kDegPerRad = degPerRad<double>;
// Centidegrees (MAVLink course over ground): 18000 / pi, computed in T.
template <std::floating_point T>
inline constexpr T centidegPerRad = T(18000) / std::numbers::pi_v<T>;

template <std::floating_point T>
constexpr T degToRad(T deg) {
    return deg * radPerDeg<T>;
}
template <std::floating_point T>
constexpr T radToDeg(T rad) {
    return rad * degPerRad<T>;
}
// Whole degrees (degToRad(90)) convert in double.
constexpr double degToRad(std::integral auto deg) {
    return double(deg) * kRadPerDeg;
}
constexpr double radToDeg(std::integral auto rad) {
    return double(rad) * kDegPerRad;
}

// Gravity: standard gravity in m/s^2; milli-g (MAVLink SCALED_IMU) in m/s^2.
inline constexpr double kStandardGravity = 9.80665;
template <std::floating_point T>
inline constexpr T standardGravity = T(kStandardGravity);
inline constexpr double kMilliGPerG = 1000.0;
inline constexpr double kMetresPerSecond2PerMilliG = kStandardGravity / kMilliGPerG;

// Magnetic field: SI inside is the microtesla; the HMC5883L counts in gauss, the WMM in nT.
inline constexpr double kMicroTeslaPerGauss = 100.0;
inline constexpr double kNanoTeslaPerMicroTesla = 1000.0;
inline constexpr double kMicroTeslaPerNanoTesla = 1e-3;
// MAVLink SCALED_IMU counts the field in milligauss: 1 uT = 10 mG.
inline constexpr double kMilliGaussPerMicroTesla = 10.0;

}  // namespace imu::units
