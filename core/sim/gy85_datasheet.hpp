#pragma once
// GY-85 datasheet figures used by the sensor model (and by anyone converting counts).
#include <cstdint>

namespace imu::sim {

inline constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
inline constexpr double kStandardGravity = 9.80665;

// ITG-3205 (InvenSense): FS_SEL = 3, +-2000 deg/s, 14.375 LSB per deg/s.
inline constexpr double kItgLsbPerDegS = 14.375;
inline constexpr double kItgRangeDegS = 2000.0;
// Rate noise density 0.03 deg/s/sqrt(Hz) (typ.): about 0.2 deg/s per sample at 100 Hz.
inline constexpr double kItgNoiseDensityRadSPerRtHz = 0.03 * kDegToRad;
// Zero-rate offset up to +-40 deg/s; sensitivity +-6%; cross-axis 2%.
inline constexpr double kItgBiasMaxDegS = 40.0;
inline constexpr double kItgScaleTolerance = 0.06;
inline constexpr double kItgCrossAxis = 0.02;
// Temperature = 35 + (raw + 13200) / 280 deg C.
inline constexpr double kItgTempOffsetC = 35.0;
inline constexpr double kItgTempRawOffset = 13200.0;
inline constexpr double kItgTempLsbPerC = 280.0;

// ADXL345 (Analog Devices): full resolution, +-16 g, 3.9 mg/LSB (256 LSB/g); 13-bit output.
inline constexpr double kAdxlLsbPerG = 256.0;
inline constexpr int kAdxlMinCount = -4096;  // +-16 g at 256 LSB/g
inline constexpr int kAdxlMaxCount = 4095;
// Noise about 0.75 LSB rms X/Y at 100 Hz (typ.); Z from the density ratio 430/290.
inline constexpr double kAdxlNoiseLsbXY = 0.75;
inline constexpr double kAdxlNoiseLsbZ = 0.75 * 430.0 / 290.0;
inline constexpr double kAdxlOffsetMaxXYG = 0.150;
inline constexpr double kAdxlOffsetMaxZG = 0.250;

// HMC5883L (Honeywell): gain GN1, 1090 LSB/Ga = 10.9 LSB/uT; output -2048..2047, -4096 overflow.
inline constexpr double kHmcLsbPerUt = 10.9;
inline constexpr int kHmcMinCount = -2048;
inline constexpr int kHmcMaxCount = 2047;
inline constexpr std::int16_t kHmcOverflow = -4096;
// Noise about 2 mG (typ.) = 0.2 uT.
inline constexpr double kHmcNoiseUt = 0.2;

}  // namespace imu::sim
