#pragma once
// The GY-85 board as its three datasheets describe it: the one home of the scale factors, ranges,
// the HMC5883L gain table and the overflow code. Used by the firmware drivers, the simulated chips
// (firmware/port/host, port/qemu), the sensor model (core/sim), the host EKF, the synthetic
// source and the calibration. Header-only and constexpr (the firmware uses it too).
//
//   ITG-3205 (InvenSense)      gyroscope, FS_SEL = 3: +-2000 deg/s, 14.375 LSB per deg/s, 16 bits
//   ADXL345 (Analog Devices)   accelerometer, full resolution: 3.9 mg/LSB (256 LSB/g) at any range
//   HMC5883L (Honeywell)       magnetometer, gain GN0..GN7 (LSB per gauss), 12 bits, -4096 overflow
//
// Scales to SI for code in float or double: kRadPerSecondPerLsb<T>, kMetresPerSecond2PerLsb<T>,
// kMicroTeslaPerLsb<T>[gain]; each computed in double and rounded once to T, as the drivers do.
#include <concepts>
#include <cstdint>

#include "math/units.hpp"

namespace imu::gy85 {

namespace itg3205 {
inline constexpr double kLsbPerDegPerSecond = 14.375;  // FS_SEL = 3, the only valid setting
inline constexpr double kRangeDegPerSecond = 2000.0;
inline constexpr int kMinCount = -32768;
inline constexpr int kMaxCount = 32767;
template <std::floating_point T>
inline constexpr T kRadPerSecondPerLsb = T(units::kRadPerDeg / kLsbPerDegPerSecond);
inline constexpr double kLsbPerRadPerSecond = kLsbPerDegPerSecond * units::kDegPerRad;
// Temperature = 35 + (raw + 13200) / 280 deg C.
inline constexpr double kTempOffsetC = 35.0;
inline constexpr double kTempRawOffset = 13200.0;
inline constexpr double kTempLsbPerC = 280.0;
// Rate noise density 0.03 deg/s/sqrt(Hz) (typ.): about 0.2 deg/s per sample at 100 Hz.
inline constexpr double kNoiseDensityRadSPerRtHz = 0.03 * units::kRadPerDeg;
// Zero-rate offset up to +-40 deg/s; sensitivity +-6%; cross-axis 2%.
inline constexpr double kBiasMaxDegS = 40.0;
inline constexpr double kScaleTolerance = 0.06;
inline constexpr double kCrossAxis = 0.02;
}  // namespace itg3205

namespace adxl345 {
// Full resolution keeps 3.9 mg/LSB (256 LSB/g) at every range, with 10 + range bits; the fixed
// 10-bit mode halves the LSB per g with each range step. DATA_FORMAT range 0..3: +-2, 4, 8, 16 g.
inline constexpr double kLsbPerG = 256.0;
inline constexpr double kMilliGPerLsb = 3.9;  // the datasheet's rounded figure (1000 / 256)
inline constexpr int kRangeCount = 4;
inline constexpr int kRangeG[kRangeCount] = {2, 4, 8, 16};
inline constexpr int kFullResolutionRange = 3;  // +-16 g, the firmware's setting
constexpr double lsbPerG(int range, bool fullResolution) {
    return fullResolution ? kLsbPerG : kLsbPerG / double(1 << (range & 3));
}
constexpr int maxCount(int range, bool fullResolution) {
    return fullResolution ? (512 << (range & 3)) - 1 : 511;
}
constexpr int minCount(int range, bool fullResolution) {
    return -maxCount(range, fullResolution) - 1;
}
inline constexpr int kMinCount = minCount(kFullResolutionRange, true);  // -4096: -16 g
inline constexpr int kMaxCount = maxCount(kFullResolutionRange, true);  // 4095
template <std::floating_point T>
inline constexpr T kMetresPerSecond2PerLsb = T(units::kStandardGravity / kLsbPerG);
// Noise about 0.75 LSB rms X/Y at 100 Hz (typ.); Z from the density ratio 430/290.
inline constexpr double kNoiseLsbXY = 0.75;
inline constexpr double kNoiseLsbZ = 0.75 * 430.0 / 290.0;
// Zero-g offset up to 150 mg (X, Y) and 250 mg (Z).
inline constexpr double kOffsetMaxXYG = 0.150;
inline constexpr double kOffsetMaxZG = 0.250;
}  // namespace adxl345

namespace hmc5883l {
// CRB gain GN0..GN7: LSB per gauss and the field range (gauss) each one covers.
inline constexpr int kGainCount = 8;
inline constexpr int kLsbPerGauss[kGainCount] = {1370, 1090, 820, 660, 440, 390, 330, 230};
inline constexpr double kRangeGauss[kGainCount] = {0.88, 1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1};
inline constexpr int kDefaultGain = 1;  // GN1: +-1.3 Ga, 1090 LSB/Ga, the firmware's setting
// LSB per gauss for a gain; 0 for an unknown gain.
constexpr int lsbPerGauss(int gain) {
    return (gain >= 0 && gain < kGainCount) ? kLsbPerGauss[gain] : 0;
}
// Output -2048..2047; -4096 on an axis marks an overflow (the whole sample is invalid).
inline constexpr int kMinCount = -2048;
inline constexpr int kMaxCount = 2047;
inline constexpr std::int16_t kOverflow = -4096;
// uT per count for each gain, in double and rounded once to T.
template <std::floating_point T>
inline constexpr T kMicroTeslaPerLsb[kGainCount] = {
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[0]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[1]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[2]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[3]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[4]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[5]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[6]),
    T(units::kMicroTeslaPerGauss / kLsbPerGauss[7])};
// Counts per uT at the default gain GN1: 10.9.
inline constexpr double kLsbPerMicroTesla = kLsbPerGauss[kDefaultGain] / units::kMicroTeslaPerGauss;
// Noise about 2 mG (typ.) = 0.2 uT.
inline constexpr double kNoiseMicroTesla = 0.2;
}  // namespace hmc5883l

}  // namespace imu::gy85
