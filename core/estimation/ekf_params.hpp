#pragma once
// Tuning of the 10-state attitude EKF. Every field: meaning, unit, default.
// Defaults are tuned on the simulated GY-85 at 100 Hz (ITG-3205, ADXL345, calibrated HMC5883L).
#include <cmath>

namespace imu {

template <typename T>
struct EkfParams {
    // --- Measurement noise (standard deviation of one sample) ---
    // Gyroscope white noise, rad/s per sample. ITG-3205 at 100 Hz: about 0.2 deg/s.
    T gyroNoise{T(0.0035)};
    // Accelerometer white noise plus unmodelled vibration, m/s^2 per axis per sample. ADXL345:
    // 0.02.
    T accelNoise{T(0.05)};
    // Magnetometer white noise plus residual calibration error, uT per axis per sample.
    // HMC5883L: about 0.2 uT (2 mG).
    T magNoise{T(0.4)};

    // --- Process noise (continuous-time densities) ---
    // Body rate random walk (angular acceleration noise), rad/s per sqrt(s). Larger follows
    // manoeuvres faster, smaller filters the gyro more.
    T rateRandomWalk{T(2.0)};
    // Gyro bias random walk, rad/s per sqrt(s).
    T biasRandomWalk{T(2e-5)};
    // Attitude random walk (model error on the quaternion kinematics), rad per sqrt(s).
    T attitudeRandomWalk{T(1e-4)};

    // --- Initial uncertainty (standard deviations) ---
    // Quaternion components after the accel + mag initialisation, unitless (0.05 ~ 6 deg).
    T initialAttitudeSigma{T(0.05)};
    // Body rate, rad/s.
    T initialRateSigma{T(0.5)};
    // Gyro bias, rad/s (0.1 ~ 5.7 deg/s; the ITG-3205 turn-on offset can reach 40 deg/s, so
    // raise this when the gyro is not zeroed at start).
    T initialBiasSigma{T(0.1)};

    // --- Accelerometer de-weighting under linear acceleration ---
    // The accel variance is multiplied by 1 + (e / accelDeweightScale)^2, e = | |a| - g |, m/s^2.
    T accelDeweightScale{T(0.15)};
    // Above this e (m/s^2) the accelerometer is skipped altogether.
    T accelRejectThreshold{T(4.0)};
    // Local gravity magnitude, m/s^2.
    T gravity{T(9.80665)};

    // --- Magnetometer rejection (nearby iron) ---
    // Skip the magnetometer when | |m| / |m_ref| - 1 | exceeds this, unitless.
    T magNormTolerance{T(0.1)};
    // Skip the magnetometer when the angle between m and the estimated down direction departs
    // from the reference by more than this, rad (0.087 ~ 5 deg).
    T magDipTolerance{T(0.087)};
    // Without an external reference, number of magnetometer samples averaged (in the earth frame)
    // to fix the reference dip and strength after initialisation.
    int magReferenceSamples{200};

    // --- Innovation de-weighting and gating ---
    // Soft: when the normalised innovation d^2 = y^T S^-1 y (3 degrees of freedom, mean 3)
    // exceeds this, the sensor's variance is multiplied by d^2 / threshold, bounding the pull
    // of an outlier (linear acceleration the norm test cannot see, a rotated field). A large P
    // (unknown attitude) keeps d^2 small, so convergence is not slowed. 0 disables.
    T accelInnovationThreshold{T(16)};
    T magInnovationThreshold{T(16)};
    // Hard: chi-square threshold above which the sensor is skipped; 0 disables.
    T innovationGate{T(0)};
    // Recovery (after xioTechnologies/Fusion): when the accelerometer (or magnetometer) has been
    // rejected or de-weighted below half weight for this long, s, the attitude and bias
    // uncertainty are raised back to their initial sigmas so a filter that went wrong (e.g. a
    // wrong bias learned during an accelerating start) listens to the sensors again. 0 disables.
    T accelRecoveryS{T(5)};
    T magRecoveryS{T(10)};

    // --- Time step handling ---
    // Largest dt integrated in one prediction, s. Longer gaps are counted and clamped.
    T maxDt{T(0.5)};
};

}  // namespace imu
