#pragma once
// Tuning of the 10-state attitude EKF. Every field: meaning, unit, default.
// Defaults are tuned on the simulated GY-85 at 100 Hz (ITG-3205, ADXL345, calibrated HMC5883L).
#include <cmath>

#include "math/units.hpp"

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

    // --- Accelerometer: gravity through a low-pass filter in a strapdown frame ---
    // Time constant of the low-pass filter applied to the accelerometer in the gyro's strapdown
    // frame, s. Linear acceleration integrates to a bounded velocity change, so its average over
    // this window is small (dv / tau); gyro drift over the window is the price. 0 feeds the raw
    // accelerometer. 1 s: the simulator wants less, the real recordings refuse less (README).
    T accelTimeConstant{T(1)};
    // The window is shortened while the gyro bias is uncertain, so the strapdown frame's drift
    // over it (3 sigma of the bias times the window) stays below this angle, rad. Without it a
    // turn-on bias of tens of deg/s tilts the filtered vector with the attitude and hides itself.
    T accelFilterDriftLimit{T(0.01)};
    // The low-pass's lag from a gyro-bias error, modelled (Ekf::filteredAccel): 1 = in the
    // accelerometer's model, 0 = left out (the lag is then taken for a tilt). Unitless.
    T accelFilterBiasCoupling{T(1)};

    // --- Accelerometer de-weighting under linear acceleration ---
    // The accel variance is multiplied by 1 + (e / accelDeweightScale)^2, e = | |a| - g |, m/s^2
    // (the larger of the filtered vector's and the raw reading's). A second factor for the
    // window's RMS deviation was tried and removed: weighted that little, a shake's residue,
    // +-A / (w tau) at the readings that pass, locked the tilt onto one side (5-7 deg at 2-3 g,
    // 1 Hz), and every simulated and real data set scored better without it (README).
    T accelDeweightScale{T(0.15)};
    // Above this e (m/s^2) the accelerometer is skipped altogether.
    T accelRejectThreshold{T(4.0)};
    // Local gravity magnitude, m/s^2.
    T gravity{units::standardGravity<T>};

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
    // Hard: chi-square threshold (3 degrees of freedom) above which the accelerometer is
    // skipped; 0 disables. A sustained acceleration (2 m/s^2 for 10 s: 11 deg of apparent tilt)
    // is soft-weighted only by 16 / d^2 and still pulls the tilt 6 deg over 10 s; gated it
    // pulls 1.5 deg. The gate is open from the initialisation or a recovery until the
    // accelerometer first agrees (a wrong start converges as before), and for a raw reading of
    // gravity's magnitude (within accelRecoveryGravityTolerance) further off the estimated
    // vertical than any horizontal acceleration could tilt it: only a wrong attitude explains
    // that (a filter left 26 deg off by garbage stayed gated at rest). A filter that went wrong
    // by less comes back through accelRecoveryVelocity.
    T innovationGate{T(30)};
    // Recovery: while the filtered accelerometer disagrees with the attitude (innovation weight
    // below 1/2) and the raw readings have the magnitude of gravity alone (within
    // accelRecoveryGravityTolerance, m/s^2), the disagreement is integrated as the velocity it
    // would mean (raw specific force in the earth frame plus gravity). When that exceeds
    // accelRecoveryVelocity, m/s, it cannot be acceleration (no vehicle this board rides on
    // keeps accelerating that long; a car pulling away at 2 m/s^2 for 10 s reaches 20 m/s) and
    // the filter went wrong (e.g. a wrong bias learned during an accelerating start): the tilt
    // is set from the accelerometer (at rest, gravity alone) and the attitude and bias
    // uncertainty go back to their initial sigmas. A 30 deg error recovers after 5 s at rest,
    // 10 deg after 15 s, upside down after 1.3 s. A timer (the former accelRecoveryS, 5 s)
    // locked onto any acceleration held longer than it. 0 disables.
    T accelRecoveryVelocity{T(25)};
    T accelRecoveryGravityTolerance{T(0.3)};
    // The same recovery after accelRecoveryRestS, s, of such readings once the board has been at
    // rest for restTimeS, when the reading's magnitude rules out a horizontal acceleration as the
    // cause (that would tilt it by atan(h / g) and lengthen it to g / cos of that; a steady
    // 2 m/s^2 reads 10.01 m/s^2 and never counts). A confident filter left 21 deg off by garbage
    // (a fuzz finding) waited 11 s for the velocity; 1 s after rest is found now. 0 disables.
    T accelRecoveryRestS{T(1)};
    // A tilt error under 14 deg lengthens |a| by less than accelRecoveryGravityTolerance, so the
    // magnitude cannot tell it from a horizontal acceleration (a fuzz finding: 12.6 deg, level
    // only after 11.7 s by the velocity). The field is a second witness: at rest such readings
    // count too when the magnetometer's angle to the accelerometer's vertical matches the
    // reference's within accelRecoveryDipMargin, rad, and its angle to the estimated vertical is
    // off by more than twice that. A real acceleration leaves the estimate the one that matches.
    // Needs a fixed field reference (configured, or learned); 0 disables.
    T accelRecoveryDipMargin{T(0.0175)};
    // The heading update's gain on the tilt, unitless (1 = the optimal gain, 0 = none), while
    // the accelerometer is not used (this cycle's verdict not Used: gated, de-weighted out,
    // held). The correlations in P then carry the heading correction into a tilt nothing
    // checks: a confident filter with the accelerometer gated was tilted 2-3 deg over 6 s at
    // rest by heading updates alone (a fuzz finding), and a field turned by iron would do the
    // same under a sustained acceleration. With the accelerometer in use the full gain is kept
    // (the tumble profile's roll is 0.16 deg instead of 0.15 without it).
    T magTiltCoupling{T(0)};
    // When the heading update has been de-weighted (innovation test) for this long, s, the
    // heading uncertainty (only the rotation about the vertical) is raised to
    // initialAttitudeSigma, so a long-wrong heading turns to the field again. Disturbances
    // shorter than this cannot turn it. 0 disables.
    T magRecoveryS{T(60)};
    // A reference learned from the data (no external one) that has refused every magnetometer
    // reading by strength or dip for magRelearnS, s, no longer fits: the board left the iron it
    // was started next to, was carried into another room, or its magnetometer is not
    // calibrated. It is learned again (relearnMagneticReference: heading, rate and bias kept).
    // Kept, it refused the field for good and the heading ran on the gyro alone. Iron brought
    // close for less than this is left out, the heading held by the gyro: with 3 s (the
    // firmware's rule until issue 12, 300 samples) the magdisturbance profile's 6-8 s of iron
    // were learned and unlearned, heading RMS 0.33 / 0.40 deg instead of 0.24 / 0.29. 20 s is
    // VQF's magNewTime. 0 disables.
    T magRelearnS{T(20)};

    // --- Plausibility (issue 15): readings no sensor or motion produces ---
    // Refused before they reach any filter, counted (EkfCounters::implausible) and reported
    // (SensorVerdict::Implausible). Range, per axis, in the sensor's unit: beyond the GY-85's
    // chips at their widest ranges (ITG-3205 2000 deg/s, ADXL345 16 g, HMC5883L 8.1 G), a
    // reading is a corrupted transfer (or saturated, and then wrong too). 0 disables.
    T gyroRange{T(34.9)};  // rad/s
    T accelRange{T(157)};  // m/s^2
    T magRange{T(810)};    // uT
    // A gyro reading that departs from the estimated rate on any axis by more than
    // gyroJumpLimit * dt plus 6 innovation sigmas needs an angular acceleration above
    // gyroJumpLimit, rad/s^2 (hand-held fast rotation stays below 300): it is held, not used.
    // When the next reading confirms it (within the same bound of it) the motion is real: the
    // rotation the held reading would have added is added and the rate follows; otherwise it
    // was a glitch and is counted. 0 disables.
    T gyroJumpLimit{T(500)};
    // An accelerometer reading more than accelJumpLimit, m/s^2, from the previous one is held
    // the same way (hand-held swings reach 3-5 g from one 100 Hz sample to the next, rarely; a
    // corrupted transfer anything): confirmed by the next reading it is used (both enter the
    // low-pass), else refused and counted. It keeps a bad reading out of the 3 s low-pass, where
    // its pull on the tilt would take seconds to fade. 0 disables.
    T accelJumpLimit{T(30)};
    // Initialisation check: while the reading the attitude was initialised from (TRIAD) is not
    // confirmed by a later one, accelerometer direction within initAgreementAngle, rad, and
    // field within magNormTolerance / magDipTolerance, each reading that disagrees initialises
    // again from itself; at most initCheckSamples readings are checked. A glitch at power-up
    // then costs one sample, not the attitude. 0 samples disables. The same angle decides when
    // the accelerometer agrees with the attitude (the gate closes, the field may be averaged):
    // d^2 alone passed a sample 10 deg off while a large correction was under way.
    T initAgreementAngle{T(0.087)};  // 5 deg
    int initCheckSamples{20};

    // --- Rest detection (zero-rate update for the gyro bias) ---
    // At rest when, for restTimeS, s, every gyro, accelerometer and magnetometer reading stays
    // within these deviations of its own low-pass (time constant restFilterTimeS, s), and the
    // bias-corrected rate is below restRateLimit, rad/s. A constant-rate turn keeps the gyro
    // steady but not the magnetometer. At rest the body rate is measured as zero with
    // restRateNoise, rad/s, which makes the bias the gyro's average. The rate test passes with
    // either the raw gyro average or the bias-corrected one below restRateLimit, so a bias
    // estimate thrown off (a glitch, a wrong start) cannot keep the filter from finding rest
    // (and the wrong bias turns the strapdown frame, which holds the accelerometer low-pass,
    // and with it the tilt, off for good). restTimeS 0 disables.
    T restTimeS{T(1.5)};
    T restFilterTimeS{T(0.5)};
    // 2 deg/s, VQF's default: with 1 deg/s one sample of the ITG-3205's own noise (0.2 deg/s
    // per axis at 100 Hz) broke the rest every 0.5 s on average, and rest was found in 12 % of
    // 10 s at rest (85 % now).
    T restGyroDeviation{T(0.035)};
    T restAccelDeviation{T(0.5)};  // m/s^2
    T restMagDeviation{T(1)};      // uT
    // A slow turn keeps every reading near its low-pass (a 1 deg/s yaw swing of the vibration
    // profile was taken for rest, and the zero-rate updates put the turn into the bias: heading
    // 5.5 deg behind). A rest period ends when the magnetometer's low-pass has turned by more
    // than restMagTurn, rad, since the period began: no turn faster than 0.67 deg/s lasts
    // restTimeS. Far above the low-pass's direction noise (0.1 deg). 0 disables.
    T restMagTurn{T(0.0175)};
    T restRateLimit{T(0.1)};  // 5.7 deg/s
    T restRateNoise{T(0.002)};
    // At rest the gyro's low-pass is the bias. When the estimate is further from it than
    // restBiasMismatch, rad/s, and than 6 sigmas (each axis by its own), the covariance was wrong,
    // and so is the attitude that integrated that bias (a fuzz finding: garbage left the bias 0.02
    // rad/s off while claiming 0.0008, and the tilt 2.3 deg off after 10 s at rest): the filter
    // recovers as after accelRecoveryRestS. Tested only as rest is found: later in a rest period
    // the low-pass lags the start of a slow turn (the drive profile pulling into a bend at
    // 0.04 rad/s while still at rest recovered three times and ended 180 deg off). 0.01 rad/s (0.57
    // deg/s) is far above the low-pass's noise at rest (0.02 deg/s) and what is left of a 2 deg/s
    // deviation after restTimeS (0.1 deg/s). 0 disables.
    T restBiasMismatch{T(0.01)};

    // --- Time step handling ---
    // Largest dt integrated in one prediction, s. Longer gaps are counted and clamped.
    T maxDt{T(0.5)};
};

}  // namespace imu
