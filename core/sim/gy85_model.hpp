#pragma once
// GY-85 sensor model: ITG-3205 gyro, ADXL345 accelerometer, HMC5883L magnetometer. Turns a true
// state into the integer register counts the chips would give, then into SI units (scale only,
// no calibration). Datasheet figures are in sensors/gy85.hpp.
#include <array>
#include <cstdint>
#include <vector>

#include "estimation/imu_sample.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"
#include "sim/mag_disturbance.hpp"
#include "sim/rng.hpp"
#include "sim/truth_state.hpp"

namespace imu::sim {

// Raw counts per sample, body axes X, Y, Z (FRD) in that order for every chip. Register byte
// order (HMC5883L X,Z,Y big-endian; ADXL345 little-endian; ITG-3205 big-endian) is left to
// whoever writes the bytes.
struct RawCounts {
    std::array<std::int16_t, 3> gyro{};   // ITG-3205 GYRO_X/Y/Z_OUT
    std::int16_t gyroTemperature = 0;     // ITG-3205 TEMP_OUT
    std::array<std::int16_t, 3> accel{};  // ADXL345 DATAX/Y/Z, full resolution
    std::array<std::int16_t, 3> mag{};    // HMC5883L, -4096 on an overflowing axis
    bool magNew = true;                   // a new magnetometer reading in this sample
    bool magOverflow() const {
        return mag[0] == gy85::hmc5883l::kOverflow || mag[1] == gy85::hmc5883l::kOverflow ||
               mag[2] == gy85::hmc5883l::kOverflow;
    }
};

// What to draw at turn-on. Each random error is uniform in [-max, +max] per element.
struct Gy85Config {
    // ITG-3205
    double gyroBiasMaxRadS = 3.0 * units::kRadPerDeg;       // datasheet allows up to 40 deg/s
    double gyroBiasRandomWalk = 0.002 * units::kRadPerDeg;  // rad/s per sqrt(s)
    double gyroNoiseDensity =
        gy85::itg3205::kNoiseDensityRadSPerRtHz;  // white noise, rad/s/sqrt(Hz)
    double gyroScaleErrorMax = 0.0;               // datasheet +-0.06
    double gyroCrossAxisMax = 0.0;                // datasheet 0.02
    double temperatureC = 25.0;

    // ADXL345 (full resolution, +-16 g)
    double accelOffsetMaxXY = 0.0;                        // m/s^2; datasheet +-150 mg
    double accelOffsetMaxZ = 0.0;                         // m/s^2; datasheet +-250 mg
    double accelNoiseLsbXY = gy85::adxl345::kNoiseLsbXY;  // rms at 100 Hz
    double accelNoiseLsbZ = gy85::adxl345::kNoiseLsbZ;
    double accelScaleErrorMax = 0.0;

    // HMC5883L (gain GN1): measured = A (R^T m_earth) + b + noise
    double magHardIronMaxUt = 15.0;
    double magSoftIronDiagMax = 0.05;                      // A(i,i) in 1 +- this
    double magSoftIronOffDiagMax = 0.03;                   // A(i,j) = A(j,i) in +- this
    double magNoiseUt = gy85::hmc5883l::kNoiseMicroTesla;  // rms per axis
    int magEvery = 1;                                      // a new reading every N samples
    std::vector<MagDisturbance> magDisturbances;           // earth frame, see mag_disturbance.hpp

    // All errors and noise off: counts are the quantised truth (for tests).
    static Gy85Config ideal();
    // The datasheet's limits (+-40 deg/s bias, +-6% scale, 2% cross-axis, full zero-g offsets).
    static Gy85Config datasheetWorstCase();
};

// The errors drawn at turn-on (exposed for --truth-json and tests).
struct Gy85Distortion {
    quat::Vec3<double> gyroBiasRadS = quat::Vec3<double>::Zero();          // at t = 0
    quat::Mat3<double> gyroMisalignment = quat::Mat3<double>::Identity();  // (I + scale + cross)
    quat::Vec3<double> accelOffset = quat::Vec3<double>::Zero();           // m/s^2
    quat::Mat3<double> accelMisalignment = quat::Mat3<double>::Identity();
    quat::Vec3<double> magHardIronUt = quat::Vec3<double>::Zero();    // b
    quat::Mat3<double> magSoftIron = quat::Mat3<double>::Identity();  // A, symmetric
};

class Gy85Model {
  public:
    // earthFieldNedUt: the geomagnetic field at the site (from the WMM or the user), uT, NED.
    Gy85Model(const Gy85Config& config, const quat::Vec3<double>& earthFieldNedUt,
              std::uint64_t seed);

    // Advances the sensor by dt (bias random walk) and samples it at truth.t.
    RawCounts sample(const TruthState& truth, double dt);

    // Counts to SI (scale only). magValid is false without a new reading or on overflow.
    static ImuSample<double> toSi(double t, const RawCounts& counts);
    // Removes the true hard and soft iron: A^-1 (m - b).
    quat::Vec3<double> removeIron(const quat::Vec3<double>& magUt) const;

    const Gy85Distortion& distortion() const { return distortion_; }
    const quat::Vec3<double>& currentGyroBias() const { return gyroBias_; }
    const quat::Vec3<double>& earthFieldNedUt() const { return earthField_; }
    const Gy85Config& config() const { return config_; }
    // The magnetometer's field before quantisation (uT, body), at the last sample.
    const quat::Vec3<double>& lastMagTrueUt() const { return lastMagTrue_; }

  private:
    Gy85Config config_;
    quat::Vec3<double> earthField_;
    Gy85Distortion distortion_;
    quat::Mat3<double> softIronInverse_;
    quat::Vec3<double> gyroBias_;
    quat::Vec3<double> lastMagTrue_ = quat::Vec3<double>::Zero();
    std::array<std::int16_t, 3> lastMag_{};
    Rng gyroRng_, accelRng_, magRng_;
    long sampleIndex_ = 0;
};

}  // namespace imu::sim
