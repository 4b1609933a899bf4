#pragma once
// The host EKF, one RAW_IMU sample at a time, as the firmware computes it: for the ground
// station's live host EKF and for log replay (runHostEkf in host_ekf_replay.hpp uses it).
//
//   HostEkf ekf(loggedParameters(file));          // or HostEkf{} for firmware defaults
//   for (each RAW_IMU r)
//       if (auto e = ekf.step(RawImuSample::from(r))) show(e->q);   // nullopt until initialised
//   ekf.setNoise(noise);                            // EKF_* while running, nothing restarts
//   ekf.setParameters(p);                           // a parameter change (MAG_*, EKF_*)
//
// The same arithmetic as the firmware: RAW_IMU counts (body FRD already, the firmware maps the
// chip axes before sending) scaled in float with the GY-85 scales (gyro 14.375 LSB/(deg/s),
// accel 256 LSB/g, mag 1090 LSB/G at GN1; -4096 on an axis = overflow, magnetometer not used),
// the magnetometer corrected with MAG_S*/MAG_B* (paper eq. 1), then the firmware's own cycle
// estimator (estimation/cycle_estimator.hpp) in float. Given every RAW_IMU from the firmware's
// boot and the same parameters, the attitude equals the firmware's. A lost frame is predicted
// over the real dt (as the firmware would after a late cycle) and counted as a gap; time going
// backwards (firmware restarted) resets the filter. Not visible in RAW_IMU: a gyro or
// accelerometer read failure (the counts then repeat the last good reading).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "estimation/cycle_estimator.hpp"
#include "estimation/ekf_params.hpp"
#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "protocol/msg_sensor.hpp"
#include "sensors/gy85.hpp"

namespace imu::hostekf {

inline constexpr std::uint64_t kFirmwareCycleUs = 10000;  // 100 Hz

// The firmware's calibration and filter parameters as far as the host EKF needs them.
struct LoggedParameters {
    quat::Vec3<double> magScale{1, 1, 1};  // MAG_SX..Z
    quat::Vec3<double> magBias{0, 0, 0};   // MAG_BX..Z, uT
    double declinationDeg = 0;             // MAG_DEC
    double inclinationDeg = 0;             // MAG_INC
    double fieldUt = 0;                    // MAG_F (0: reference from the data)
    EkfParams<double> ekf;                 // EKF_GYR_NSE, ... (firmware defaults otherwise)
    int seen = 0;                          // how many of them the log had
    bool magCalibrationSeen = false;       // all six MAG_S*/MAG_B*
};

// Sets the field behind one firmware parameter (PARAM_VALUE name, value in the parameter's
// units); false for a name the host EKF does not use. magMask gets one bit per MAG_SX..MAG_BZ
// (63 = all six).
inline bool applyFirmwareParameter(std::string_view name, double v, LoggedParameters& p,
                                   unsigned& magMask) {
    struct Entry {
        std::string_view name;
        double* target;
        unsigned magBit;
    };
    const Entry entries[] = {
        {"MAG_SX", &p.magScale[0], 1},
        {"MAG_SY", &p.magScale[1], 2},
        {"MAG_SZ", &p.magScale[2], 4},
        {"MAG_BX", &p.magBias[0], 8},
        {"MAG_BY", &p.magBias[1], 16},
        {"MAG_BZ", &p.magBias[2], 32},
        {"MAG_DEC", &p.declinationDeg, 0},
        {"MAG_INC", &p.inclinationDeg, 0},
        {"MAG_F", &p.fieldUt, 0},
        {"EKF_GYR_NSE", &p.ekf.gyroNoise, 0},
        {"EKF_ACC_NSE", &p.ekf.accelNoise, 0},
        {"EKF_MAG_NSE", &p.ekf.magNoise, 0},
        {"EKF_RATE_RW", &p.ekf.rateRandomWalk, 0},
        {"EKF_BIAS_RW", &p.ekf.biasRandomWalk, 0},
        {"EKF_ACC_REJ", &p.ekf.accelRejectThreshold, 0},
    };
    for (const Entry& e : entries) {
        if (e.name != name) continue;
        *e.target = v;
        magMask |= e.magBit;
        return true;
    }
    return false;
}

// The same calibration and filter settings (the counters seen/magCalibrationSeen aside).
inline bool sameParameters(const LoggedParameters& a, const LoggedParameters& b) {
    return a.magScale == b.magScale && a.magBias == b.magBias &&
           a.declinationDeg == b.declinationDeg && a.inclinationDeg == b.inclinationDeg &&
           a.fieldUt == b.fieldUt && a.ekf.gyroNoise == b.ekf.gyroNoise &&
           a.ekf.accelNoise == b.ekf.accelNoise && a.ekf.magNoise == b.ekf.magNoise &&
           a.ekf.rateRandomWalk == b.ekf.rateRandomWalk &&
           a.ekf.biasRandomWalk == b.ekf.biasRandomWalk &&
           a.ekf.accelRejectThreshold == b.ekf.accelRejectThreshold;
}

// The EKF settings behind the firmware's EKF_* parameters.
struct HostEkfNoise {
    double gyroNoise = EkfParams<double>{}.gyroNoise;                        // rad/s
    double accelNoise = EkfParams<double>{}.accelNoise;                      // m/s^2
    double magNoise = EkfParams<double>{}.magNoise;                          // uT
    double rateRandomWalk = EkfParams<double>{}.rateRandomWalk;              // rad/s/sqrt(s)
    double biasRandomWalk = EkfParams<double>{}.biasRandomWalk;              // rad/s/sqrt(s)
    double accelRejectThreshold = EkfParams<double>{}.accelRejectThreshold;  // m/s^2

    static HostEkfNoise from(const EkfParams<double>& p) {
        return {p.gyroNoise,      p.accelNoise,     p.magNoise,
                p.rateRandomWalk, p.biasRandomWalk, p.accelRejectThreshold};
    }
};

// One RAW_IMU: firmware cycle time and counts, body FRD.
struct RawImuSample {
    std::uint64_t timeUs = 0;  // RAW_IMU time_usec (the firmware's cycle time)
    std::array<std::int16_t, 3> gyro{};
    std::array<std::int16_t, 3> accel{};
    std::array<std::int16_t, 3> mag{};  // gy85::hmc5883l::kOverflow on an overflowing axis

    static RawImuSample from(const mavlink::msg::RawImu& r) {
        return {r.timeUsec,
                {r.xgyro, r.ygyro, r.zgyro},
                {r.xacc, r.yacc, r.zacc},
                {r.xmag, r.ymag, r.zmag}};
    }
    bool magOverflow() const {
        constexpr std::int16_t kOverflow = gy85::hmc5883l::kOverflow;
        return mag[0] == kOverflow || mag[1] == kOverflow || mag[2] == kOverflow;
    }
};

struct HostEkfEstimate {
    std::uint64_t sampleUs = 0;                                // RAW_IMU time_usec
    quat::Quat<double> q = quat::identity<double>();           // body-to-NED, true north
    quat::Vec3<double> rate = quat::Vec3<double>::Zero();      // rad/s, body
    quat::Vec3<double> gyroBias = quat::Vec3<double>::Zero();  // rad/s, body
};

struct HostEkfCounters {
    std::uint64_t samples = 0;
    std::uint64_t magOverflows = 0;
    std::uint64_t gaps = 0;        // samples more than 1.5 cycles after the previous one
    std::uint64_t timeResets = 0;  // time went backwards: filter reset
    std::uint64_t restarts = 0;    // filter (re)starts, the first included
    std::uint64_t divergences = 0;
    std::uint64_t referenceRelearns = 0;
};

class HostEkf {
  public:
    explicit HostEkf(const LoggedParameters& p = {}) { setParameters(p); }

    // As the firmware applies a parameter change: EKF_*, MAG_S*/B* and MAG_DEC at once (a
    // learned reference is learned again when S/B changed), a new MAG_INC/MAG_F restarts.
    void setParameters(const LoggedParameters& p) {
        const bool calibrationChanged =
            p.magScale != parameters_.magScale || p.magBias != parameters_.magBias;
        parameters_ = p;
        setNoise(HostEkfNoise::from(p.ekf));
        MagneticSetup<float> m;
        // Degrees to radians in float, like the firmware's parameter path.
        m.declinationRad = float(p.declinationDeg) * units::radPerDeg<float>;
        m.inclinationRad = float(p.inclinationDeg) * units::radPerDeg<float>;
        m.fieldUt = float(p.fieldUt);
        estimator_.setMagnetic(m);
        if (calibrationChanged) estimator_.calibrationChanged();
        syncCounters();
    }
    const LoggedParameters& parameters() const { return parameters_; }

    // Noise and gating while running (the attitude carries on).
    void setNoise(const HostEkfNoise& n) {
        EkfParams<float> e = estimator_.params();
        e.gyroNoise = float(n.gyroNoise);
        e.accelNoise = float(n.accelNoise);
        e.magNoise = float(n.magNoise);
        e.rateRandomWalk = float(n.rateRandomWalk);
        e.biasRandomWalk = float(n.biasRandomWalk);
        e.accelRejectThreshold = float(n.accelRejectThreshold);
        estimator_.setParams(e);
        parameters_.ekf.gyroNoise = n.gyroNoise;
        parameters_.ekf.accelNoise = n.accelNoise;
        parameters_.ekf.magNoise = n.magNoise;
        parameters_.ekf.rateRandomWalk = n.rateRandomWalk;
        parameters_.ekf.biasRandomWalk = n.biasRandomWalk;
        parameters_.ekf.accelRejectThreshold = n.accelRejectThreshold;
    }
    HostEkfNoise noise() const { return HostEkfNoise::from(parameters_.ekf); }

    // One sample; the estimate once the filter is initialised.
    std::optional<HostEkfEstimate> step(const RawImuSample& r) {
        ++counters_.samples;
        if (hasLast_ && r.timeUs < lastUs_) {
            ++counters_.timeResets;
            estimator_.restart();
        } else if (hasLast_ && r.timeUs - lastUs_ > kFirmwareCycleUs * 3 / 2) {
            ++counters_.gaps;
        }
        lastUs_ = r.timeUs;
        hasLast_ = true;
        estimator_.update(sample(r), r.timeUs);
        syncCounters();
        if (!estimator_.initialised()) return std::nullopt;
        HostEkfEstimate e;
        e.sampleUs = r.timeUs;
        e.q = estimator_.attitude().cast<double>();
        e.rate = estimator_.rate().cast<double>();
        e.gyroBias = estimator_.gyroBias().cast<double>();
        return e;
    }

    // Forgets the attitude (the next sample initialises again); parameters and noise stay.
    void reset() {
        estimator_.restart();
        hasLast_ = false;
        syncCounters();
    }

    bool initialised() const { return estimator_.initialised(); }
    const HostEkfCounters& counters() const { return counters_; }
    const CycleEstimator<float>& estimator() const { return estimator_; }

  private:
    CycleSample<float> sample(const RawImuSample& r) {
        // The firmware drivers' scale factors, in float.
        const float gyroScale = gy85::itg3205::kRadPerSecondPerLsb<float>;
        const float accelScale = gy85::adxl345::kMetresPerSecond2PerLsb<float>;
        const float magScale =
            gy85::hmc5883l::kMicroTeslaPerLsb<float>[gy85::hmc5883l::kDefaultGain];
        CycleSample<float> c;
        for (int i = 0; i < 3; ++i) {
            c.gyro[i] = float(r.gyro[i]) * gyroScale;
            c.accel[i] = float(r.accel[i]) * accelScale;
        }
        c.gyroOk = c.accelOk = true;
        c.magOk = !r.magOverflow();
        if (c.magOk) {
            for (int i = 0; i < 3; ++i)
                c.mag[i] = float(parameters_.magScale[i]) * (float(r.mag[i]) * magScale) +
                           float(parameters_.magBias[i]);
        } else {
            ++counters_.magOverflows;
        }
        return c;
    }

    void syncCounters() {
        const CycleEstimatorCounters& c = estimator_.counters();
        counters_.restarts = c.restarts;
        counters_.divergences = c.divergences;
        counters_.referenceRelearns = c.referenceRelearns;
    }

    CycleEstimator<float> estimator_{};
    LoggedParameters parameters_{};
    HostEkfCounters counters_{};
    std::uint64_t lastUs_ = 0;
    bool hasLast_ = false;
};

}  // namespace imu::hostekf
