#pragma once
// The paper's 10-state attitude EKF (Hue et al., section III, Table II), header-only,
// fixed-size, no heap, no exceptions. Conventions: see ekf_jacobians.hpp.
//
// Table II's gain (k9) is printed without its inverse; this implements
// K = P H^T (H P H^T + R)^-1 as sequential scalar updates (the three axes of a sensor are
// independent), each taking the rank-1 term (P h)(P h)^T / s off P, not the Joseph form (the
// two agree for the optimal gain; ekf_covariance.hpp). The magnetometer is used for heading
// only (one scalar update about the earth vertical); the accelerometer is low-passed in a
// strapdown frame first, and its model holds that low-pass's lag from a gyro-bias error
// (strapdown_low_pass.hpp). Once per cycle, after every sensor, the quaternion is
// renormalised and P projected through the normalisation Jacobian, so P never carries variance
// along the (meaningless) norm direction (after each sensor instead: the same accuracy figures
// on every data set, and 13 % more time). The covariance arithmetic uses P's symmetry
// and the models' sparsity (ekf_covariance.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "estimation/attitude_init.hpp"
#include "estimation/ekf_covariance.hpp"
#include "estimation/ekf_jacobians.hpp"
#include "estimation/ekf_params.hpp"
#include "estimation/ekf_state.hpp"
#include "estimation/imu_sample.hpp"
#include "math/asin.hpp"
#include "math/euler.hpp"

namespace imu {

template <typename T>
class Ekf {
  public:
    using Vec3 = quat::Vec3<T>;
    using Quat = quat::Quat<T>;
    using Vec4 = Eigen::Matrix<T, 4, 1>;
    using StateVector = ekf::StateVector<T>;
    using StateMatrix = ekf::StateMatrix<T>;
    using AccelBiasModel = ekf::AccelBiasModel<T>;

    explicit Ekf(const EkfParams<T>& params = EkfParams<T>{})
        : params_(params), agreementSine_(std::sin(params.initAgreementAngle)) {}

    const EkfParams<T>& params() const { return params_; }
    void setParams(const EkfParams<T>& params) {
        params_ = params;
        agreementSine_ = std::sin(params_.initAgreementAngle);
    }

    // Forgets the attitude (the next step() initialises again); keeps an external magnetic
    // reference.
    void reset() {
        const bool keepRef = state_.magReferenceExternal;
        const Vec3 ref = state_.magReference;
        state_ = EkfState<T>{};
        status_ = EkfStatus<T>{};
        if (keepRef) setMagneticReference(ref);
    }

    // Earth magnetic field, NED, uT (e.g. from the WMM at the current position). Without it the
    // reference is taken from the data: north = magnetic north, dip and strength averaged over
    // the first params().magReferenceSamples samples.
    void setMagneticReference(const Vec3& magNed) {
        if (!magNed.allFinite() || !(magNed.norm() > T(0))) return;
        state_.magReference = magNed;
        state_.hasMagReference = true;
        state_.magReferenceFixed = true;
        state_.magReferenceExternal = true;
    }

    // TRIAD initialisation from one accelerometer + magnetometer sample. False (and nothing
    // changes) when the accelerometer reading is unusable: beyond the sensor's range (counted as
    // implausible), or not gravity alone (|a| - g beyond accelRejectThreshold: the direction of
    // a 10 g shock says nothing about the tilt, and an attitude started upside down from one
    // sits on the accelerometer model's blind spot).
    bool initialise(const Vec3& accel, const Vec3& mag, bool magUsable = true) {
        if (beyondRange(accel, params_.accelRange)) {
            ++status_.counters.implausible;
            return false;
        }
        if (!readsGravity(accel)) return false;
        magUsable = magUsable && mag.allFinite() && mag.norm() > T(0) &&
                    !beyondRange(mag, params_.magRange);
        const InitialAttitude<T> init = attitudeFromAccelMag<T>(accel, mag, magUsable);
        if (!init.ok) return false;
        Quat q = init.q;
        if (magUsable && state_.magReferenceExternal) {
            // Turn the magnetic-north attitude to the reference's north (declination).
            const Vec3 m = quat::rotateBodyToEarth(q, mag);
            const T headingData = std::atan2(m[1], m[0]);
            const T headingRef = std::atan2(state_.magReference[1], state_.magReference[0]);
            const T turn = headingRef - headingData;
            q = quat::multiply(Quat(std::cos(turn / T(2)), T(0), T(0), std::sin(turn / T(2))), q);
        }
        initialise(q);
        if (!state_.magReferenceExternal) {
            startMagReference(false);
            if (magUsable) accumulateMagReference(mag);
        }
        state_.initAccel = accel;
        state_.initMag = mag;
        state_.initMagUsable = magUsable;
        state_.initChecksLeft = params_.initCheckSamples;
        return true;
    }

    // The initialisation check (EkfParams::initCheckSamples): call with each sample's readings
    // before predicting, once initialised. True when the initial reading was not confirmed and
    // the filter initialised again from these readings (the time base starts again too).
    bool checkInitialisation(const Vec3& accel, bool accelOk, const Vec3& mag, bool magOk) {
        if (!state_.initialised || state_.initChecksLeft <= 0) return false;
        if (!accelOk || !accel.allFinite() || beyondRange(accel, params_.accelRange) ||
            !readsGravity(accel))
            return false;  // no evidence either way
        const int left = state_.initChecksLeft - 1;
        const Quat q = attitude();
        const Vec3 up = ekf::earthToBody<T>(q, Vec3(T(0), T(0), T(-1)));
        bool agrees = quat::withinAngleOfSine<T>(accel, up, agreementSine_);
        magOk =
            magOk && mag.allFinite() && !beyondRange(mag, params_.magRange) && mag.norm() > T(0);
        if (magOk && state_.hasMagReference) {
            const Vec3 expected = ekf::earthToBody<T>(q, state_.magReference);
            const T ratio = mag.norm() / expected.norm();
            agrees = agrees && std::abs(ratio - T(1)) < params_.magNormTolerance &&
                     quat::angleBetweenVectors<T>(mag, expected) < T(2) * params_.magDipTolerance;
        }
        if (agrees) {
            state_.initChecksLeft = 0;
            return false;
        }
        const EkfCounters counters = status_.counters;
        reset();
        status_.counters = counters;
        if (!initialise(accel, mag, magOk)) return false;
        state_.initChecksLeft = left;
        ++status_.counters.reinitialisations;
        return true;
    }

    // Learns the field reference again from the next magnetometer samples, for a reference
    // taken from the data that no longer fits (calibration changed, or learned while the
    // attitude was wrong, e.g. tilted by an accelerating start). Heading, rate and bias are
    // kept (the filter's north stays where it is); at rest the tilt is first set from the
    // accelerometer, so the new reference is not learned in a wrong tilt. (In motion one raw
    // reading is not gravity alone even when its magnitude is: levelling from it made the tilt
    // jump 1-2 deg at each relearn of a tumble.) No effect on an external reference.
    void relearnMagneticReference() {
        if (state_.magReferenceExternal || !state_.initialised) return;
        levelAtRest();
        startMagReference(true);
        ++status_.counters.referenceRelearns;
    }

    // Explicit initial attitude (body-to-earth NED) and gyro bias (rad/s).
    void initialise(const Quat& q, const Vec3& gyroBias = Vec3::Zero()) {
        state_.x.setZero();
        const Quat qn = q.normalized();
        state_.x.template segment<4>(ekf::kQ) = qn;
        state_.x.template segment<3>(ekf::kB) = gyroBias;
        state_.P.setZero();
        const T sq = params_.initialAttitudeSigma;
        ekf::addTangentNoise(state_.P, qn, sq * sq);
        const T sw = params_.initialRateSigma, sb = params_.initialBiasSigma;
        state_.P.template block<3, 3>(ekf::kW, ekf::kW).diagonal().setConstant(sw * sw);
        state_.P.template block<3, 3>(ekf::kB, ekf::kB).diagonal().setConstant(sb * sb);
        state_.accelFilter.reset(qn);
        state_.gyroHeld = false;
        state_.accelHeld = false;
        state_.accelListening = true;
        state_.accelConsistent = true;
        state_.initChecksLeft = 0;
        state_.initialised = true;
    }

    bool initialised() const { return state_.initialised; }

    // Propagates the state dt seconds (k4, k5, k8). Negative or non-finite dt: counted, nothing
    // done, false. dt above maxDt: counted and clamped.
    bool predict(T dt) {
        const T used = beginPrediction(dt);
        if (used < T(0)) return false;
        if (used > T(0)) {
            propagateAttitude(used);
            addRateAndBiasNoise(used);
        }
        return true;
    }

    // One sensor's update on its own, q renormalised after it; correct() is the whole cycle.
    bool updateGyro(const Vec3& z) { return renormalised(gyroUpdate(z)); }
    bool updateAccel(const Vec3& z) { return renormalised(accelUpdate(z)); }
    bool updateMag(const Vec3& z) { return renormalised(magUpdate(z)); }

    // One cycle's measurements after predict(): each sensor whose reading is valid, then the
    // rest update, with q renormalised once, at the end.
    void correct(const Vec3& gyro, bool gyroValid, const Vec3& accel, bool accelValid,
                 const Vec3& mag, bool magValid) {
        if (gyroValid) {
            gyroUpdate(gyro);
        } else {
            status_.gyro = SensorVerdict::NotPresent;
        }
        correctAfterGyro(accel, accelValid, mag, magValid);
    }

    // One whole cycle dt seconds after the last (0: no time step). With a valid gyro reading
    // the rate is updated before the attitude is propagated with it: the reading stands for the
    // interval that ends with it. Propagated with the rate before it (predict() then correct()),
    // the attitude lags one sample: 2.3 deg at 4 rad/s and 100 Hz.
    void cycle(T dt, const Vec3& gyro, bool gyroValid, const Vec3& accel, bool accelValid,
               const Vec3& mag, bool magValid) {
        if (!gyroValid) {
            predict(dt);
            correct(gyro, gyroValid, accel, accelValid, mag, magValid);
            return;
        }
        const T used = beginPrediction(dt);
        if (used > T(0)) addRateAndBiasNoise(used);
        gyroUpdate(gyro);
        if (used > T(0)) propagateAttitude(used);
        correctAfterGyro(accel, accelValid, mag, magValid);
    }

    // One sample: initialises on the first usable one, then predicts by the time stamp
    // difference and applies the valid sensors. Bad time stamps never crash: non-finite t is
    // counted and ignored, a backwards step restarts the time base, long gaps are clamped.
    void step(const ImuSample<T>& s) {
        ++status_.counters.steps;
        if (!state_.initialised) {
            if (s.accelValid && s.accel.allFinite()) {
                initialise(s.accel, s.mag, s.magValid);
                if (std::isfinite(s.t)) {
                    state_.lastTime = s.t;
                    state_.hasTime = true;
                }
            }
            return;
        }
        if (checkInitialisation(s.accel, s.accelValid, s.mag, s.magValid)) {
            if (std::isfinite(s.t)) {
                state_.lastTime = s.t;
                state_.hasTime = true;
            }
            return;
        }
        const StateVector before = state_.x;
        T dt = T(0);
        if (!std::isfinite(s.t)) {
            ++status_.counters.badTime;
        } else if (!state_.hasTime) {
            state_.lastTime = s.t;
            state_.hasTime = true;
        } else {
            dt = s.t - state_.lastTime;
            state_.lastTime = s.t;
            if (dt < T(0)) {
                ++status_.counters.negativeDt;
                dt = T(0);
            }
        }
        cycle(dt, s.gyro, s.gyroValid, s.accel, s.accelValid, s.mag, s.magValid);
        if (!ekf::stateFinite(state_.x, state_.P)) {
            // Numerical failure: back to the last good attitude and bias, initial uncertainty.
            const Quat q = before.template segment<4>(ekf::kQ);
            initialise(q, before.template segment<3>(ekf::kB));
            ++status_.counters.divergenceResets;
        }
    }

    // Body-to-earth (NED) attitude, unit, scalar part >= 0.
    Quat attitude() const { return quat::normalized<T>(state_.x.template segment<4>(ekf::kQ)); }
    Euler<T> euler() const { return quat::toEuler(attitude()); }
    Vec3 rate() const { return state_.x.template segment<3>(ekf::kW); }      // rad/s, body
    Vec3 gyroBias() const { return state_.x.template segment<3>(ekf::kB); }  // rad/s, body
    const Vec3& magneticReference() const { return state_.magReference; }

    const EkfState<T>& state() const { return state_; }
    void setState(const EkfState<T>& s) { state_ = s; }
    const EkfStatus<T>& status() const { return status_; }

  private:
    // predict()'s bookkeeping: the dt to propagate by (clamped to maxDt), 0 for none, -1 for a
    // bad one (counted).
    T beginPrediction(T dt) {
        if (!state_.initialised) return T(-1);
        if (!std::isfinite(dt) || dt < T(0)) {
            ++status_.counters.badTime;
            return T(-1);
        }
        if (dt == T(0)) return T(0);
        if (dt > params_.maxDt) {
            ++status_.counters.longDt;
            dt = params_.maxDt;
        }
        ++status_.counters.predictions;
        state_.lastDt = dt;
        state_.accelFilter.addTime(dt);
        if (state_.magMismatching) state_.magMismatchTime += dt;
        return dt;
    }

    // The quaternion turned by the estimated rate over dt, P through the transition, and the
    // attitude's process noise.
    void propagateAttitude(T dt) {
        StateVector& x = state_.x;
        StateMatrix& P = state_.P;
        const Quat q = x.template segment<4>(ekf::kQ);
        const ekf::RotationStep<T> step = ekf::rotationStep<T>(x.template segment<3>(ekf::kW), dt);
        const ekf::TransitionBlocks<T> phi = ekf::transitionBlocks(q, step);
        x.template segment<4>(ekf::kQ) = phi.dqdq * q;
        ekf::propagateCovariance(P, phi.dqdq, phi.dqdw);
        const Quat qn = x.template segment<4>(ekf::kQ);
        const T qa = params_.attitudeRandomWalk * params_.attitudeRandomWalk * dt / T(4);
        ekf::addTangentNoise(P, qn, qa);
    }

    // The rate's and the bias's random walks over dt.
    void addRateAndBiasNoise(T dt) {
        const T qw = params_.rateRandomWalk * params_.rateRandomWalk * dt;
        const T qb = params_.biasRandomWalk * params_.biasRandomWalk * dt;
        for (int i = 0; i < 3; ++i) {
            state_.P(ekf::kW + i, ekf::kW + i) += qw;
            state_.P(ekf::kB + i, ekf::kB + i) += qb;
        }
    }

    // correct() after the gyro: the accelerometer, the magnetometer, the rest update, and the one
    // renormalisation.
    void correctAfterGyro(const Vec3& accel, bool accelValid, const Vec3& mag, bool magValid) {
        if (accelValid) {
            accelUpdate(accel);
        } else {
            state_.accelConsistent = false;
            status_.accel = SensorVerdict::NotPresent;
        }
        if (magValid) {
            magUpdate(mag);
        } else {
            status_.mag = SensorVerdict::NotPresent;
        }
        restUpdate();
        renormalise();
    }

    // Gyroscope, rad/s, body FRD: z = w + b.
    bool gyroUpdate(const Vec3& z) {
        if (!state_.initialised) return verdict(status_.gyro, SensorVerdict::NotInitialised);
        if (!z.allFinite()) {
            ++status_.counters.nonFinite;
            return verdict(status_.gyro, SensorVerdict::NotFinite);
        }
        if (beyondRange(z, params_.gyroRange)) {
            ++status_.counters.implausible;
            return verdict(status_.gyro, SensorVerdict::Implausible);
        }
        const T r = params_.gyroNoise * params_.gyroNoise;
        StateMatrix& P = state_.P;
        if (!plausibleGyroStep(z, r)) return verdict(status_.gyro, SensorVerdict::Implausible);
        state_.gyroSteady =
            steady(state_.gyroRestFiltered, state_.gyroRestStarted, z, params_.restGyroDeviation);
        const StateVector x0 = state_.x;
        const Vec3 y = z - ekf::gyroModel<T>(x0);
        status_.gyroInnovation = y;
        ekf::ScalarUpdateSequence<T, 3> updates;
        for (int i = 0; i < 3; ++i) {
            const int w = ekf::kW + i, b = ekf::kB + i;
            const T innov =
                y[i] - ((state_.x[w] - x0[w]) + (state_.x[b] - x0[b]));  // relinearised at x0
            updates.add(
                state_.x, StateVector(P.col(w) + P.col(b)),
                [w, b](const auto& v) { return v[w] + v[b]; }, r, innov);
        }
        updates.apply(P);
        renormalisePending_ = true;
        advanceStrapdown(z - state_.x.template segment<3>(ekf::kB));
        return verdict(status_.gyro, SensorVerdict::Used);
    }

    // Accelerometer, m/s^2 specific force, body FRD: z = T(q) [0 0 -g]. The reading is first
    // low-pass filtered in the strapdown frame (EkfParams::accelTimeConstant); the filtered
    // vector is de-weighted smoothly as | |a| - g | grows and skipped above accelRejectThreshold.
    bool accelUpdate(const Vec3& zRaw) {
        // Until this reading agrees (below): a refused one (linear acceleration, implausible)
        // confirms nothing, and the field must not be averaged through a tilt that went wrong
        // meanwhile (a fuzz finding: 12 refused readings averaged it 1.7 deg off).
        state_.accelConsistent = false;
        if (!state_.initialised) return verdict(status_.accel, SensorVerdict::NotInitialised);
        if (!zRaw.allFinite()) {
            ++status_.counters.nonFinite;
            return verdict(status_.accel, SensorVerdict::NotFinite);
        }
        if (beyondRange(zRaw, params_.accelRange)) {
            ++status_.counters.implausible;
            return verdict(status_.accel, SensorVerdict::Implausible);
        }
        const StepCheck jump = accelStep(zRaw);
        if (jump == StepCheck::Held) return verdict(status_.accel, SensorVerdict::Implausible);
        state_.accelSteady = steady(state_.accelRestFiltered, state_.accelRestStarted, zRaw,
                                    params_.restAccelDeviation);
        advanceStrapdown(state_.x.template segment<3>(ekf::kW));
        AccelBiasModel model;
        if (jump == StepCheck::Confirmed) filteredAccel(state_.accelHeldReading, model);
        const Vec3 z = filteredAccel(zRaw, model);
        const T rawDeviation = std::abs(zRaw.norm() - params_.gravity);
        const bool gravityOnly = rawDeviation < params_.accelRecoveryGravityTolerance;
        const T e = std::max(std::abs(z.norm() - params_.gravity), rawDeviation);
        const T ratio = e / params_.accelDeweightScale;
        status_.accelWeight = T(1) / (T(1) + ratio * ratio);
        if (e > params_.accelRejectThreshold) {
            status_.accelWeight = T(0);
            ++status_.counters.accelRejected;
            return verdict(status_.accel, SensorVerdict::LinearAccel);
        }
        const T r = params_.accelNoise * params_.accelNoise / status_.accelWeight;
        const Vec3 ref(T(0), T(0), -params_.gravity);
        // See EkfParams::innovationGate: open while listening, and for a reading that gravity
        // alone explains and no horizontal acceleration could.
        auto gateOpen = [&] {
            return state_.accelListening ||
                   (gravityOnly && beyondHorizontalAcceleration(
                                       zRaw, quat::rotateBodyToEarth<T>(attitude(), zRaw)));
        };
        const bool used = vectorUpdate(z, ref, model, r, params_.accelInnovationThreshold, gateOpen,
                                       status_.accelInnovation, status_.accelInnovationWeight);
        // Agreement is judged by the angle as well as by d^2: while P is large (a wrong start
        // converging) d^2 is small for any error, and a sample half way down from 108 deg,
        // taken for agreement, closed the gate 12 deg off and averaged the field through that
        // tilt (a fuzz finding).
        const Vec3 expected = z - status_.accelInnovation;
        const bool agrees = used && status_.accelInnovationWeight >= T(0.5) &&
                            quat::withinAngleOfSine<T>(z, expected, agreementSine_);
        // The field is averaged only while the raw reading agrees too: after a jump the
        // low-pass still holds the old vertical (a fuzz finding: it agreed with an estimate 30
        // deg off, and the reference's dip was learned 2.6 deg off).
        state_.accelConsistent = agrees && status_.accelInnovationWeight >= T(1) &&
                                 quat::withinAngleOfSine<T>(zRaw, expected, agreementSine_);
        if (agrees) state_.accelListening = false;
        trackAccelDisagreement(!used || status_.accelInnovationWeight < T(0.5),
                               gravityOnly && state_.restTime > T(0), zRaw);
        if (!used) {
            ++status_.counters.accelRejected;
            return verdict(status_.accel, SensorVerdict::InnovationGate);
        }
        return verdict(status_.accel, SensorVerdict::Used);
    }

    // Magnetometer, uT, body FRD, calibrated: z = T(q) m_earth. Skipped when the field strength
    // or the dip angle departs from the reference (nearby iron).
    bool magUpdate(const Vec3& z) {
        if (!state_.initialised) return verdict(status_.mag, SensorVerdict::NotInitialised);
        if (!z.allFinite()) {
            ++status_.counters.nonFinite;
            return verdict(status_.mag, SensorVerdict::NotFinite);
        }
        if (beyondRange(z, params_.magRange)) {
            ++status_.counters.implausible;
            return verdict(status_.mag, SensorVerdict::Implausible);
        }
        state_.magSteady =
            steady(state_.magRestFiltered, state_.magRestStarted, z, params_.restMagDeviation);
        if (!state_.hasMagReference) {
            // Learning from the data: this sample starts the average.
            if (!state_.magReferenceExternal && zNormPositive(z)) accumulateMagReference(z);
            return verdict(status_.mag, SensorVerdict::NoReference);
        }
        const ReferenceFigures& ref = referenceFigures();
        const T zNorm = z.norm();
        status_.magNormRatio = zNorm / ref.norm;
        const Quat q = state_.x.template segment<4>(ekf::kQ);
        // T(q) [0 0 1]: the matrix's last column.
        const Vec3 downBody = quat::paperEarthToBody(q).col(2);
        const T dipMeasured = asinViaAtan2(z.dot(downBody) / (zNorm + T(1e-30)));
        status_.magDipError = dipMeasured - ref.dip;
        const bool strengthFits = std::abs(status_.magNormRatio - T(1)) <= params_.magNormTolerance;
        const bool dipFits = std::abs(status_.magDipError) <= params_.magDipTolerance;
        if (!strengthFits || !dipFits) {
            ++status_.counters.magRejected;
            const SensorVerdict v =
                strengthFits ? SensorVerdict::DipMismatch : SensorVerdict::NormMismatch;
            relearnWhenLongRefused();
            return verdict(status_.mag, v);
        }
        state_.magMismatching = false;
        state_.magMismatchTime = T(0);
        // Learned in a wrong tilt, the reference would hold the error (a fuzz finding: 1.4 deg
        // of dip, enough to hide a 9 deg tilt from fieldConfirmsAccelTilt).
        if (!state_.magReferenceFixed && state_.accelConsistent) accumulateMagReference(z);
        const bool used = headingUpdate(z);
        trackHeadingDisagreement(used && status_.magInnovationWeight < T(0.5));
        if (!used) {
            ++status_.counters.magRejected;
            return verdict(status_.mag, SensorVerdict::InnovationGate);
        }
        return verdict(status_.mag, SensorVerdict::Used);
    }

    // Zero-rate update when the gyro, accelerometer and magnetometer have all been steady for
    // restTimeS (EkfParams), once per cycle after the sensor updates.
    bool restUpdate() {
        status_.atRest = false;
        const bool steadyNow =
            state_.gyroSteady && state_.accelSteady && (state_.magSteady || !state_.magRestStarted);
        state_.gyroSteady = state_.accelSteady = false;
        if (!state_.initialised || !(params_.restTimeS > T(0))) return false;
        const Vec3 rate = state_.gyroRestFiltered - state_.x.template segment<3>(ekf::kB);
        const T limit = params_.restRateLimit;
        const bool slow = limit > T(0) && (rate.squaredNorm() < limit * limit ||
                                           state_.gyroRestFiltered.squaredNorm() < limit * limit);
        if (!steadyNow || !slow || turnedSinceRestBegan()) {
            state_.restTime = T(0);
            return false;
        }
        if (state_.restTime == T(0)) state_.magRestAnchor = state_.magRestFiltered;
        state_.restTime += state_.lastDt;
        if (state_.restTime < params_.restTimeS) return false;
        // Only as rest is found: later, the low-pass lags the start of a slow turn.
        if (state_.restTime - state_.lastDt < params_.restTimeS && biasContradictsRest()) recover();
        const T r = params_.restRateNoise * params_.restRateNoise;
        StateMatrix& P = state_.P;
        ekf::ScalarUpdateSequence<T, 3> updates;
        for (int i = 0; i < 3; ++i) {
            const int w = ekf::kW + i;
            updates.add(
                state_.x, StateVector(P.col(w)), [w](const auto& v) { return v[w]; }, r,
                -state_.x[w]);
        }
        updates.apply(P);
        renormalisePending_ = true;
        ++status_.counters.restUpdates;
        status_.atRest = true;
        return true;
    }

    static bool verdict(SensorVerdict& slot, SensorVerdict v) {
        slot = v;
        return v == SensorVerdict::Used;
    }

    // Any axis beyond `range` (0: no limit).
    static bool beyondRange(const Vec3& z, T range) {
        return range > T(0) && !(z.cwiseAbs().maxCoeff() <= range);
    }

    // EkfParams::gyroJumpLimit. False: the reading is held (or refused and counted).
    bool plausibleGyroStep(const Vec3& z, T r) {
        if (!(params_.gyroJumpLimit > T(0)) || !(state_.lastDt > T(0))) return true;
        const StateMatrix& P = state_.P;
        const Vec3 y = z - ekf::gyroModel<T>(state_.x);
        const T step = params_.gyroJumpLimit * state_.lastDt;
        T variance[3];
        bool jump = false;
        for (int i = 0; i < 3; ++i) {
            const int w = ekf::kW + i, b = ekf::kB + i;
            const T s = P(w, w) + P(b, b) + T(2) * P(w, b) + r;
            variance[i] = s > T(0) ? s : T(0);
            // Within six sigma: inside the bound, no square root needed.
            jump = jump || !(y[i] * y[i] <= T(36) * variance[i] ||
                             std::abs(y[i]) <= step + T(6) * std::sqrt(variance[i]));
        }
        const bool wasHeld = state_.gyroHeld;
        state_.gyroHeld = false;
        if (!jump) {
            if (wasHeld) ++status_.counters.implausible;  // the held reading was a glitch
            return true;
        }
        T bound[3];
        for (int i = 0; i < 3; ++i) bound[i] = step + T(6) * std::sqrt(variance[i]);
        bool confirmed = wasHeld;
        for (int i = 0; i < 3; ++i)
            confirmed = confirmed && std::abs(z[i] - state_.gyroHeldReading[i]) <= bound[i];
        if (!confirmed) {
            if (wasHeld) ++status_.counters.implausible;
            state_.gyroHeld = true;
            state_.gyroHeldReading = z;
            return false;
        }
        // Real motion: the last prediction (and the strapdown frame over the held step) used
        // the old rate; add the rotation the held reading stands for, and let the rate follow.
        const Vec3 missed = state_.gyroHeldReading - ekf::gyroModel<T>(state_.x);
        const Quat d = quat::fromRotationVector<T>(Vec3(missed * state_.lastDt));
        const Quat q = state_.x.template segment<4>(ekf::kQ);
        state_.x.template segment<4>(ekf::kQ) = quat::normalized<T>(quat::multiply(q, d));
        state_.accelFilter.turnBy(d);
        for (int i = 0; i < 3; ++i) state_.P(ekf::kW + i, ekf::kW + i) += y[i] * y[i];
        return true;
    }

    enum class StepCheck : std::uint8_t { Plausible, Held, Confirmed };

    // EkfParams::accelJumpLimit, against the last reading used.
    StepCheck accelStep(const Vec3& z) {
        const T limit = params_.accelJumpLimit;
        const bool wasHeld = state_.accelHeld;
        state_.accelHeld = false;
        StepCheck out = StepCheck::Plausible;
        if (limit > T(0) && state_.accelLastValid &&
            !((z - state_.accelLastReading).squaredNorm() <= limit * limit)) {
            if (wasHeld && (z - state_.accelHeldReading).squaredNorm() <= limit * limit) {
                out = StepCheck::Confirmed;
            } else {
                if (wasHeld) ++status_.counters.implausible;
                state_.accelHeld = true;
                state_.accelHeldReading = z;
                return StepCheck::Held;
            }
        } else if (wasHeld) {
            ++status_.counters.implausible;  // the held reading was a glitch
        }
        state_.accelLastReading = z;
        state_.accelLastValid = true;
        return out;
    }

    // A reading that stayed within `deviation` of its low-pass (rest detection).
    bool steady(Vec3& filtered, bool& started, const Vec3& z, T deviation) {
        if (!started) {
            filtered = z;
            started = true;
            return false;
        }
        filtered += lowPassGain(params_.restFilterTimeS) * (z - filtered);
        return deviation > T(0) && (z - filtered).squaredNorm() < deviation * deviation;
    }

    // EkfParams::restMagTurn: the magnetometer's low-pass has turned since the rest period began.
    bool turnedSinceRestBegan() const {
        if (!(state_.restTime > T(0)) || !state_.magRestStarted || !(params_.restMagTurn > T(0)))
            return false;
        return quat::angleBetweenVectors<T>(state_.magRestFiltered, state_.magRestAnchor) >
               params_.restMagTurn;
    }

    // EkfParams::restBiasMismatch: at rest the gyro's low-pass is the bias.
    bool biasContradictsRest() const {
        if (!(params_.restBiasMismatch > T(0))) return false;
        const Vec3 offset = state_.gyroRestFiltered - state_.x.template segment<3>(ekf::kB);
        // Each axis against its own sigma: summed, the yaw axis's variance (large while the
        // field is refused) hid a roll bias 13 sigmas off (a fuzz finding).
        T normalised = T(0);
        for (int i = 0; i < 3; ++i)
            normalised += offset[i] * offset[i] / (state_.P(ekf::kB + i, ekf::kB + i) + T(1e-30));
        return offset.squaredNorm() > params_.restBiasMismatch * params_.restBiasMismatch &&
               normalised > T(36);
    }

    // EkfParams::accelRecoveryDipMargin: at rest, the field's angle to the vertical the
    // accelerometer gives matches the reference's, and its angle to the estimated vertical does
    // not (a wrong tilt; a real acceleration would leave the estimate the one that matches).
    bool fieldConfirmsAccelTilt() const {
        const T margin = params_.accelRecoveryDipMargin;
        if (!(margin > T(0)) || !state_.hasMagReference || !state_.magRestStarted ||
            !state_.accelRestStarted)
            return false;
        const Vec3& m = state_.magRestFiltered;
        const Vec3 down(T(0), T(0), T(1));
        const T reference = quat::angleBetweenVectors<T>(state_.magReference, down);
        const T estimated =
            quat::angleBetweenVectors<T>(m, quat::rotateEarthToBody<T>(attitude(), down));
        const T measured = quat::angleBetweenVectors<T>(m, Vec3(-state_.accelRestFiltered));
        const T before = std::abs(estimated - reference), after = std::abs(measured - reference);
        return after < margin && before > T(2) * margin;
    }

    // A horizontal acceleration h tilts the reading by atan(h / g) and makes it g / cos of that:
    // a reading z of g's magnitude (m: z in the earth frame of the current attitude) further off
    // the estimated vertical than that cannot be one.
    bool beyondHorizontalAcceleration(const Vec3& z, const Vec3& m) const {
        const T n = z.norm();
        const T c = -m[2] / n;  // cosine of the disagreement with the estimated vertical
        return !(c > T(0)) || params_.gravity / c - n > params_.accelRecoveryGravityTolerance;
    }

    // See EkfParams::accelRecoveryVelocity: integrated only over readings of gravity alone.
    void trackAccelDisagreement(bool disagrees, bool gravityOnly, const Vec3& zRaw) {
        if (!disagrees) {
            state_.accelDisagreementVelocity.setZero();
            state_.accelRestDisagreementTime = T(0);
            return;
        }
        if (!gravityOnly) return;
        const Vec3 m = quat::rotateBodyToEarth<T>(attitude(), zRaw);
        const Vec3 a = m + Vec3(T(0), T(0), params_.gravity);
        state_.accelDisagreementVelocity += a * state_.lastDt;
        const bool notHorizontal = beyondHorizontalAcceleration(zRaw, m);
        const bool atRest = params_.restTimeS > T(0) && state_.restTime >= params_.restTimeS;
        state_.accelRestDisagreementTime = atRest && (notHorizontal || fieldConfirmsAccelTilt())
                                               ? state_.accelRestDisagreementTime + state_.lastDt
                                               : T(0);
        const bool tooFast =
            params_.accelRecoveryVelocity > T(0) &&
            state_.accelDisagreementVelocity.norm() > params_.accelRecoveryVelocity;
        const bool tooLongAtRest = params_.accelRecoveryRestS > T(0) &&
                                   state_.accelRestDisagreementTime > params_.accelRecoveryRestS;
        if (!tooFast && !tooLongAtRest) return;
        recover();
    }

    // The filter went wrong (trackAccelDisagreement, biasContradictsRest): the tilt from the
    // accelerometer at rest, the attitude and the bias uncertain again.
    void recover() {
        state_.accelRestDisagreementTime = T(0);
        state_.accelDisagreementVelocity.setZero();
        state_.accelListening = true;
        // The accelerometer's low-pass was held in a strapdown frame turned by the rates the
        // filter no longer believes: it starts again from the next reading.
        state_.accelFilter.restart();
        ++status_.counters.recoveries;
        // At rest the reading is gravity alone, and its direction is the tilt. Raising the
        // uncertainty alone cannot turn an attitude that is upside down: there the model's
        // slope is zero (the accelerometer's blind spot), and the filter would stay there.
        levelAtRest();
        StateMatrix& P = state_.P;
        const Quat u = state_.x.template segment<4>(ekf::kQ).normalized();
        const T sq = params_.initialAttitudeSigma, sb = params_.initialBiasSigma;
        // The attitude is unknown again. Its old covariance and its correlation with rate and
        // bias belong to an attitude the filter no longer holds (levelAtRest may have turned it
        // by up to 180 deg): kept, they put a heading update's correction into the bias (a fuzz
        // finding: 0.5 rad/s, and the tilt gated 4.7 deg off again).
        // A plain loop: Eigen's row and column blocks cost 900 B of the STM32's flash.
        for (int i = 0; i < ekf::kStateSize; ++i)
            for (int j = ekf::kQ; j < ekf::kQ + 4; ++j) P(i, j) = P(j, i) = T(0);
        ekf::addTangentNoise(P, u, sq * sq);
        for (int i = 0; i < 3; ++i) P(ekf::kB + i, ekf::kB + i) += sb * sb;
    }

    // See EkfParams::magRecoveryS: raises only the variance of the rotation about the vertical.
    void trackHeadingDisagreement(bool disagrees) {
        if (!disagrees) {
            state_.magOutlierTime = T(0);
            return;
        }
        state_.magOutlierTime += state_.lastDt;
        if (!(params_.magRecoveryS > T(0)) || state_.magOutlierTime < params_.magRecoveryS) return;
        state_.magOutlierTime = T(0);
        ++status_.counters.recoveries;
        const Vec4 g = verticalTurn(state_.x.template segment<4>(ekf::kQ).normalized());
        const T sq = params_.initialAttitudeSigma;
        ekf::addQuaternionRankOne(state_.P, g, sq * sq);
    }

    // See EkfParams::magRelearnS: called on each reading the reference refuses by strength or
    // dip (the time runs in predict()).
    void relearnWhenLongRefused() {
        if (state_.magReferenceExternal) return;
        state_.magMismatching = true;
        if (!(params_.magRelearnS > T(0)) || state_.magMismatchTime < params_.magRelearnS) return;
        relearnMagneticReference();  // startMagReference clears the mismatch time
    }

    // First-order low-pass gain for the last step's dt and time constant tau, s (0: no filter).
    T lowPassGain(T tau) const {
        const T dt = state_.lastDt;
        return tau > T(0) ? dt / (tau + dt) : T(1);
    }

    // e_z * q: the unit quaternion direction along which q turns about the earth vertical
    // (dq = e_z * q dpsi / 2).
    static Vec4 verticalTurn(const Quat& q) { return Vec4(-q[3], -q[2], q[1], q[0]); }

    // Turns the low-pass's strapdown frame through the time predicted since the last call.
    void advanceStrapdown(const Vec3& rate) {
        state_.accelFilter.advance(rate, state_.x.template segment<3>(ekf::kB));
    }

    // The accelerometer low-pass filtered in the strapdown frame, back in body axes; `model` gets
    // its dependence on the gyro bias (strapdown_low_pass.hpp).
    Vec3 filteredAccel(const Vec3& z, AccelBiasModel& model) {
        T tau = params_.accelTimeConstant;
        model = AccelBiasModel{};
        if (!(tau > T(0))) return z;
        const T biasVariance =
            state_.P.template block<3, 3>(ekf::kB, ekf::kB).diagonal().maxCoeff();
        // tau at most accelFilterDriftLimit / (3 sigma_b), without a square root while it is not.
        const T limit = params_.accelFilterDriftLimit;
        if (limit > T(0) && biasVariance > T(0) && T(9) * biasVariance * tau * tau > limit * limit)
            tau = limit / (T(3) * std::sqrt(biasVariance));
        ekf::StrapdownLowPass<T>& filter = state_.accelFilter;
        if (!filter.started() &&
            !(std::abs(z.norm() - params_.gravity) <= params_.accelRejectThreshold))
            return z;
        return filter.filter(z, lowPassGain(tau), params_.accelFilterBiasCoupling, model);
    }

    // Magnetometer as a heading measurement only: the field turned into the earth frame with
    // the current attitude, its horizontal direction against the reference's. The Jacobian is
    // the rotation about the earth vertical, so a disturbed field can turn the heading but
    // never tilts the attitude directly, nor through P while the accelerometer is not used
    // (EkfParams::magTiltCoupling).
    bool headingUpdate(const Vec3& z) {
        const Quat q = state_.x.template segment<4>(ekf::kQ);
        const Vec3 m = quat::rotateBodyToEarth<T>(q, z);
        const Vec3& ref = state_.magReference;
        const T horizontal2 = m[0] * m[0] + m[1] * m[1];
        const T refHorizontal = referenceFigures().horizontal;
        status_.magInnovationWeight = T(1);
        if (!(horizontal2 > T(0.01) * refHorizontal * refHorizontal) || !(refHorizontal > T(0)))
            return false;
        // The angle from m's horizontal direction to the reference's, in (-pi, pi].
        const T y = std::atan2(m[0] * ref[1] - m[1] * ref[0], m[0] * ref[0] + m[1] * ref[1]);
        status_.magInnovation = Vec3(T(0), T(0), y);
        T r = params_.magNoise * params_.magNoise / horizontal2;
        const Vec4 h = T(2) * verticalTurn(q);  // d(heading)/dq: 1 per radian turned
        StateMatrix& P = state_.P;
        const StateVector pht = ekf::covarianceTimesQuaternionRow(P, h);
        T s = h.dot(pht.template head<4>()) + r;
        const T softThreshold = params_.magInnovationThreshold / T(3);  // one degree of freedom
        if (softThreshold > T(0) && y * y / s > softThreshold) {
            status_.magInnovationWeight = softThreshold * s / (y * y);
            r /= status_.magInnovationWeight;
            s = h.dot(pht.template head<4>()) + r;
        }
        // EkfParams::magTiltCoupling: the gain's tilt part (the quaternion rows off the vertical
        // turn u and off q) scaled by `coupling`, k = a / s with a = ph - d. Joseph form for that
        // gain: P - k ph^T - ph k^T + s k k^T = P - a a^T / s - (a d^T + d a^T) / s.
        const T coupling = status_.accel == SensorVerdict::Used ? T(1) : params_.magTiltCoupling;
        const bool reduced = coupling != T(1);
        StateVector a = pht;
        Vec4 d = Vec4::Zero();
        if (reduced) {
            const Quat qn = quat::normalized<T>(q);
            const Vec4 u = verticalTurn(qn);
            const Vec4 pq = pht.template head<4>();
            d = (T(1) - coupling) * (pq - u * u.dot(pq) - qn * qn.dot(pq));
            a.template head<4>() -= d;
        }
        ekf::ScalarUpdateSequence<T, 1> update;
        update.add(state_.x, a, s, y);
        update.apply(P);
        if (reduced) ekf::subtractQuaternionRowsRankTwo(P, a, d, T(1) / s);
        renormalisePending_ = true;
        return true;
    }

    // Sequential scalar updates of z = T(q) ref + B b - c (B, c: `model`), linearised once at
    // the prior state (equal to the batch update with a diagonal R).
    template <typename GateOpen>
    bool vectorUpdate(const Vec3& z, const Vec3& ref, const AccelBiasModel& model, T r,
                      T softThreshold, GateOpen gateOpen, Vec3& innovationOut, T& weightOut) {
        const StateVector x0 = state_.x;
        const Quat q0 = x0.template segment<4>(ekf::kQ);
        const ekf::Mat34<T> h = ekf::paperEarthToBodyJacobian<T>(q0, ref);
        const quat::Mat3<T>& hb = model.bias;
        const Vec3 b0 = x0.template segment<3>(ekf::kB);
        const Vec3 y = z - ekf::earthToBody<T>(q0, ref) - (hb * b0 - model.offset);
        innovationOut = y;
        weightOut = T(1);
        StateMatrix& P = state_.P;
        // P H^T (the quaternion and bias columns of P meet H); its rows there give H P H^T.
        // A column of P at a time (contiguous, vectorised on the host); Eigen's unrolled
        // products overflow the STM32's flash.
        Eigen::Matrix<T, ekf::kStateSize, 3> pht;
        for (int m = 0; m < 3; ++m) {
            StateVector v = P.col(ekf::kQ) * h(m, 0);
            for (int l = 1; l < 7; ++l) {
                const bool quaternion = l < 4;
                v += P.col(quaternion ? ekf::kQ + l : ekf::kB + l - 4) *
                     (quaternion ? h(m, l) : hb(m, l - 4));
            }
            pht.col(m) = v;
        }
        auto hDot = [&h, &hb](int m, const auto& v) {
            T d = T(0);
            for (int l = 0; l < 4; ++l) d += h(m, l) * v[ekf::kQ + l];
            for (int l = 0; l < 3; ++l) d += hb(m, l) * v[ekf::kB + l];
            return d;
        };
        if (softThreshold > T(0) || params_.innovationGate > T(0)) {
            quat::Mat3<T> s;  // its lower triangle: all mahalanobisSquared reads
            for (int m = 0; m < 3; ++m)
                for (int n = 0; n <= m; ++n) s(m, n) = hDot(m, pht.col(n)) + (m == n ? r : T(0));
            const T d2 = ekf::mahalanobisSquared<T>(s, y);
            if (params_.innovationGate > T(0) && d2 > params_.innovationGate && !gateOpen())
                return false;
            if (softThreshold > T(0) && d2 > softThreshold) {
                weightOut = softThreshold / d2;
                r /= weightOut;
            }
        }
        ekf::ScalarUpdateSequence<T, 3> updates;
        for (int i = 0; i < 3; ++i) {
            const T innov = y[i] - hDot(i, StateVector(state_.x - x0));
            updates.add(
                state_.x, StateVector(pht.col(i)), [&hDot, i](const auto& v) { return hDot(i, v); },
                r, innov);
        }
        updates.apply(P);
        renormalisePending_ = true;
        return true;
    }

    // The magnetic reference's strength, horizontal part (uT) and dip (rad), computed once per
    // reference: it changes only while it is averaged.
    struct ReferenceFigures {
        Vec3 of{Vec3::Zero()};
        T norm{0};
        T horizontal{0};
        T dip{0};
        bool valid{false};
    };
    const ReferenceFigures& referenceFigures() {
        const Vec3& ref = state_.magReference;
        ReferenceFigures& f = referenceFigures_;
        if (f.valid && ref == f.of) return f;
        f.of = ref;
        f.norm = ref.norm();
        f.horizontal = std::sqrt(ref[0] * ref[0] + ref[1] * ref[1]);
        f.dip = asinViaAtan2(ref[2] / f.norm);
        f.valid = true;
        return f;
    }

    // After the updates that changed q.
    void renormalise() {
        if (renormalisePending_) finishUpdate();
        renormalisePending_ = false;
    }

    bool renormalised(bool used) {
        renormalise();
        return used;
    }

    // Renormalises q and projects P through d(q/|q|)/dq = (I - u u^T) / |q|.
    void finishUpdate() {
        const Quat q = state_.x.template segment<4>(ekf::kQ);
        const T n = q.norm();
        if (!(n > T(0))) return;  // caught by the divergence guard in step()
        const T inv = T(1) / n;
        const Quat u = q * inv;
        state_.x.template segment<4>(ekf::kQ) = u;
        ekf::projectNormalisation(state_.P, u, inv);
    }

    static bool zNormPositive(const Vec3& z) { return z.norm() > T(0); }

    // The reading could be gravity alone (within the linear-acceleration rejection threshold).
    bool readsGravity(const Vec3& accel) const {
        const T n = accel.norm();
        return n > T(0) && std::abs(n - params_.gravity) <= params_.accelRejectThreshold;
    }

    // While every sensor is steady (restTime > 0, not yet restTimeS): the tilt from the
    // accelerometer's low-pass, when that is gravity alone (levelFromAccel).
    void levelAtRest() {
        if (state_.restTime > T(0) && state_.accelRestStarted)
            levelFromAccel(state_.accelRestFiltered);
    }

    // Turns the attitude about a horizontal earth axis so the measured specific force points
    // straight up; only when it is gravity alone (within accelRecoveryGravityTolerance). Upside
    // down (the measured down is the estimated up) it rolls about the body's forward axis, so
    // the heading is kept there too.
    void levelFromAccel(const Vec3& accel) {
        const T n = accel.norm();
        if (!accel.allFinite() ||
            !(std::abs(n - params_.gravity) < params_.accelRecoveryGravityTolerance))
            return;
        const Quat q = attitude();
        const Vec3 downEarth = quat::rotateBodyToEarth<T>(q, Vec3(-accel / n));
        const Vec3 axis = downEarth.cross(Vec3(T(0), T(0), T(1)));
        const T s = axis.norm();
        const T c = downEarth[2];
        Vec3 rotation;
        if (s > T(1e-6)) {
            rotation = axis / s * std::atan2(s, c);
        } else if (c > T(0)) {
            return;  // level already
        } else {
            Vec3 turnAxis = Vec3::Zero();
            for (int k = 0; k < 3 && !(turnAxis.norm() > T(0.1)); ++k) {
                const Vec3 bodyAxis = quat::rotateBodyToEarth<T>(q, Vec3::Unit(k));
                turnAxis = Vec3(bodyAxis[0], bodyAxis[1], T(0));
            }
            rotation = turnAxis.normalized() * std::numbers::pi_v<T>;
        }
        state_.x.template segment<4>(ekf::kQ) =
            quat::normalized<T>(quat::multiply(quat::fromRotationVector<T>(rotation), q));
    }

    void startMagReference(bool keepEast) {
        state_.magMismatching = false;
        state_.magMismatchTime = T(0);
        state_.magReferenceSum.setZero();
        state_.magReferenceCount = 0;
        state_.magReferenceFixed = false;
        state_.hasMagReference = false;
        state_.magReferenceKeepsEast = keepEast;
    }

    // Running earth-frame average of the field. After initialisation north stays magnetic north
    // (east part dropped); when relearning, the east part is kept so the attitude does not turn.
    void accumulateMagReference(const Vec3& magBody) {
        const Vec3 m = quat::rotateBodyToEarth<T>(attitude(), magBody);
        state_.magReferenceSum += m;
        ++state_.magReferenceCount;
        const Vec3 mean = state_.magReferenceSum / T(state_.magReferenceCount);
        state_.magReference =
            state_.magReferenceKeepsEast
                ? mean
                : Vec3(std::sqrt(mean[0] * mean[0] + mean[1] * mean[1]), T(0), mean[2]);
        state_.hasMagReference = true;
        if (state_.magReferenceCount >= params_.magReferenceSamples)
            state_.magReferenceFixed = true;
    }

    EkfParams<T> params_;
    T agreementSine_{0};  // sin(params_.initAgreementAngle), for quat::withinAngleOfSine
    EkfState<T> state_;
    EkfStatus<T> status_;
    ReferenceFigures referenceFigures_;
    bool renormalisePending_{false};  // an update changed q since the last renormalisation
};

}  // namespace imu
