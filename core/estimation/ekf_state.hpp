#pragma once
// The EKF's complete mutable state (save / restore / compare) and its read-only status.
#include <cstdint>

#include "estimation/ekf_jacobians.hpp"
#include "estimation/strapdown_low_pass.hpp"

namespace imu {

// Everything the filter needs to continue from where it was: copy it out, copy it back.
template <typename T>
struct EkfState {
    ekf::StateVector<T> x{ekf::StateVector<T>::Zero()};    // [q, w, b]
    ekf::StateMatrix<T> P{ekf::StateMatrix<T>::Zero()};    // covariance of x
    quat::Vec3<T> magReference{quat::Vec3<T>::Zero()};     // earth field, NED, uT
    quat::Vec3<T> magReferenceSum{quat::Vec3<T>::Zero()};  // earth-frame average in progress
    int magReferenceCount{0};
    bool magReferenceFixed{false};     // external or averaging finished
    bool magReferenceExternal{false};  // set by setMagneticReference()
    // Averaging keeps the field's east part (relearnMagneticReference(): the filter's north
    // stays where it is) instead of dropping it (after initialisation: north = magnetic north).
    bool magReferenceKeepsEast{false};
    bool hasMagReference{false};
    bool initialised{false};
    bool hasTime{false};
    T lastTime{0};  // s
    T lastDt{0};    // s, of the last prediction
    // Gravity seen through the gyro alone: the accelerometer's low-pass (EkfParams::
    // accelTimeConstant).
    ekf::StrapdownLowPass<T> accelFilter;
    // m/s, the accelerometer's disagreement as a velocity (see accelRecoveryVelocity)
    quat::Vec3<T> accelDisagreementVelocity{quat::Vec3<T>::Zero()};
    T accelRestDisagreementTime{0};  // s of it at rest (EkfParams::accelRecoveryRestS)
    T magOutlierTime{0};             // s the heading update has been de-weighted
    // s since the magnetometer last fitted a learned reference's strength and dip (grows in
    // predict() while every reading since has refused it; EkfParams::magRelearnS)
    T magMismatchTime{0};
    bool magMismatching{false};
    // Rest detection: each sensor's low-pass and whether this step's reading stayed near it.
    quat::Vec3<T> gyroRestFiltered{quat::Vec3<T>::Zero()};
    quat::Vec3<T> accelRestFiltered{quat::Vec3<T>::Zero()};
    quat::Vec3<T> magRestFiltered{quat::Vec3<T>::Zero()};
    bool gyroSteady{false}, accelSteady{false}, magSteady{false};
    bool gyroRestStarted{false}, accelRestStarted{false}, magRestStarted{false};
    T restTime{0};                                       // s at rest so far
    quat::Vec3<T> magRestAnchor{quat::Vec3<T>::Zero()};  // magRestFiltered when the rest began
    // A gyro reading held as a jump (EkfParams::gyroJumpLimit) until the next one confirms it.
    quat::Vec3<T> gyroHeldReading{quat::Vec3<T>::Zero()};
    bool gyroHeld{false};
    // The same for the accelerometer (EkfParams::accelJumpLimit), against the last reading used.
    quat::Vec3<T> accelHeldReading{quat::Vec3<T>::Zero()};
    quat::Vec3<T> accelLastReading{quat::Vec3<T>::Zero()};
    bool accelHeld{false};
    bool accelLastValid{false};
    // The hard innovation gate is open (EkfParams::innovationGate) from the initialisation or a
    // recovery until the accelerometer first agrees with the attitude.
    bool accelListening{true};
    // The last accelerometer update agreed with the attitude within its noise and the
    // attitude's uncertainty (not gated, not de-weighted by the innovation test). Only then is
    // the field reference learned from the data: learned in a wrong tilt, it would hold it.
    bool accelConsistent{true};
    // The initialisation's readings, until a later one agrees (EkfParams::initCheckSamples).
    quat::Vec3<T> initAccel{quat::Vec3<T>::Zero()};
    quat::Vec3<T> initMag{quat::Vec3<T>::Zero()};
    bool initMagUsable{false};
    int initChecksLeft{0};

    // Every member, so a field added later cannot be left out of the comparison.
    bool operator==(const EkfState&) const = default;
};

// Why a sensor was not used on the last step.
enum class SensorVerdict : std::uint8_t {
    Used,
    NotPresent,      // sample flagged invalid
    NotFinite,       // NaN / inf in the reading
    LinearAccel,     // | |a| - g | above accelRejectThreshold
    NormMismatch,    // | |m| / |m_ref| - 1 | above magNormTolerance
    DipMismatch,     // dip angle off the reference by more than magDipTolerance
    InnovationGate,  // chi-square gate
    Implausible,     // beyond the sensor's range, or a gyro jump no motion makes
    NoReference,     // magnetic reference unknown (filter not initialised)
    NotInitialised,
};

inline const char* toString(SensorVerdict v) {
    switch (v) {
        case SensorVerdict::Used:
            return "used";
        case SensorVerdict::NotPresent:
            return "no sample";
        case SensorVerdict::NotFinite:
            return "not finite";
        case SensorVerdict::LinearAccel:
            return "linear acceleration";
        case SensorVerdict::NormMismatch:
            return "field strength off reference";
        case SensorVerdict::DipMismatch:
            return "dip angle off reference";
        case SensorVerdict::InnovationGate:
            return "innovation gate";
        case SensorVerdict::Implausible:
            return "implausible";
        case SensorVerdict::NoReference:
            return "no magnetic reference";
        case SensorVerdict::NotInitialised:
            return "not initialised";
    }
    return "?";
}

// Counters since construction or reset().
struct EkfCounters {
    std::uint32_t steps{0};
    std::uint32_t predictions{0};
    std::uint32_t badTime{0};     // non-finite time stamp or dt
    std::uint32_t negativeDt{0};  // time went backwards (time base restarted)
    std::uint32_t longDt{0};      // dt above maxDt (clamped)
    std::uint32_t nonFinite{0};   // readings with NaN / inf
    std::uint32_t accelRejected{0};
    std::uint32_t magRejected{0};
    std::uint32_t divergenceResets{0};  // state became non-finite and was restored
    std::uint32_t recoveries{0};        // uncertainty raised after a long rejection (see EkfParams)
    std::uint32_t restUpdates{0};       // zero-rate updates (steps detected at rest)
    std::uint32_t referenceRelearns{0};  // relearnMagneticReference() calls
    // Readings refused as implausible (EkfParams: beyond range, a gyro jump not confirmed)
    std::uint32_t implausible{0};
    std::uint32_t reinitialisations{0};  // the initial reading not confirmed: initialised again
};

// Read-only view of what the filter did on the last step (for a GUI or a log).
template <typename T>
struct EkfStatus {
    T accelWeight{0};  // 1 = full weight, -> 0 when de-weighted for linear acceleration (norm)
    T accelInnovationWeight{1};  // < 1 when the innovation test de-weighted the accelerometer
    T magInnovationWeight{1};    // < 1 when the innovation test de-weighted the magnetometer
    SensorVerdict gyro{SensorVerdict::NotInitialised};
    SensorVerdict accel{SensorVerdict::NotInitialised};
    SensorVerdict mag{SensorVerdict::NotInitialised};
    quat::Vec3<T> gyroInnovation{quat::Vec3<T>::Zero()};   // rad/s
    quat::Vec3<T> accelInnovation{quat::Vec3<T>::Zero()};  // m/s^2
    quat::Vec3<T> magInnovation{quat::Vec3<T>::Zero()};    // uT
    T magNormRatio{0};                                     // |m| / |m_ref|
    T magDipError{0};                                      // rad, measured dip minus reference dip
    bool atRest{false};                                    // zero-rate update applied this step
    EkfCounters counters;
};

}  // namespace imu
