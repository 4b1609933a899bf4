#pragma once
// Arbitrary bytes as samples for the firmware's attitude filter, then clean data at rest: shared
// by fuzz_ekf.cpp and the normal suite's regression test of its findings.
// Input: byte 0 picks the magnetic setup (bit 0: MAG_F/MAG_INC configured, else learned), then
// records of 1 flag byte + 9 values in 4-byte slots: bits 0-2 gyro/accel/mag ok, bit 3 the
// values are raw float bits (any float: NaN, inf, 1e38) instead of int16 sensor counts (the full
// range of the GY-85's chips), bits 4-7 stretch the 10 ms cycle (a late cycle, up to 160 ms).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "app/attitude_filter.hpp"
#include "app/params.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"

namespace imu::fuzz {

inline constexpr std::uint64_t kCycleUs = 10000;  // the firmware's 100 Hz cycle
inline constexpr double kCycleS = double(kCycleUs) * 1e-6;
inline constexpr std::size_t kMaxGarbageCycles = 500;  // 5 s at 100 Hz
inline constexpr std::size_t kGarbageRecord = 1 + 9 * 4;

struct GarbageRun {
    fw::app::AttitudeFilter filter;
    std::uint64_t nowUs = 1000000;
};

// Configures `run.filter` from byte 0 and feeds the records; calls check(filter) after each.
template <typename Check>
void feedGarbage(GarbageRun& run, const std::uint8_t* data, std::size_t size, Check&& check) {
    constexpr float kGyroRadPerCount = gy85::itg3205::kRadPerSecondPerLsb<float>;
    // The datasheet's rounded 3.9 mg/LSB (not 1/256 g), as the recorded findings were made with.
    constexpr float kAccelMs2PerCount =
        float(gy85::adxl345::kMilliGPerLsb / units::kMilliGPerG) * units::standardGravity<float>;
    constexpr float kMagUtPerCount = gy85::hmc5883l::kMicroTeslaPerLsb<float>[1];  // GN1
    fw::app::Parameters params;
    if (size > 0 && (data[0] & 1)) {
        params.set(fw::app::Param::MagF, 49.2f);    // |(20, 0, 45)| uT
        params.set(fw::app::Param::MagInc, 66.0f);  // atan2(45, 20)
    }
    run.filter.configure(params);
    std::size_t pos = 1;
    for (std::size_t cycle = 0; cycle < kMaxGarbageCycles && pos + kGarbageRecord <= size;
         ++cycle, pos += kGarbageRecord) {
        const std::uint8_t flags = data[pos];
        float v[9];
        for (int k = 0; k < 9; ++k) {
            const std::uint8_t* p = data + pos + 1 + 4 * k;
            if (flags & 8) {
                std::memcpy(&v[k], p, 4);
            } else {
                std::int16_t counts;
                std::memcpy(&counts, p, 2);
                v[k] = float(counts) * (k < 3   ? kGyroRadPerCount
                                        : k < 6 ? kAccelMs2PerCount
                                                : kMagUtPerCount);
            }
        }
        fw::app::BodySample s;
        s.gyroOk = flags & 1;
        s.accelOk = flags & 2;
        s.magOk = flags & 4;
        s.gyro = quat::Vec3<float>(v[0], v[1], v[2]);
        s.accel = quat::Vec3<float>(v[3], v[4], v[5]);
        s.mag = quat::Vec3<float>(v[6], v[7], v[8]);
        run.nowUs += kCycleUs * (1 + (flags >> 4));
        run.filter.update(s, run.nowUs);
        check(run.filter);
    }
}

// One cycle at rest, level, heading north: gravity's specific force is up (-z in FRD), the field
// the configured one (20 uT north, 45 uT down).
inline fw::app::BodySample restSample() {
    fw::app::BodySample rest;
    rest.gyroOk = rest.accelOk = rest.magOk = true;
    rest.accel = quat::Vec3<float>(0, 0, -units::standardGravity<float>);
    rest.mag = quat::Vec3<float>(20, 0, 45);
    return rest;
}

// Angle between the body's down axis and the earth's down axis, degrees.
inline double tiltDeg(const quat::Quat<float>& q) {
    const quat::Vec3<float> down = quat::rotateBodyToEarth(q, quat::Vec3<float>(0, 0, 1));
    return std::acos(std::clamp(double(down[2]), -1.0, 1.0)) * 180.0 / 3.141592653589793;
}

// Feeds `seconds` of restSample() after what came before; calls eachCycle(i, filter) after the
// i-th cycle.
template <typename EachCycle>
void restFor(GarbageRun& run, double seconds, EachCycle&& eachCycle) {
    const fw::app::BodySample rest = restSample();
    for (int i = 0, n = int(seconds / kCycleS); i < n; ++i) {
        run.nowUs += kCycleUs;
        run.filter.update(rest, run.nowUs);
        eachCycle(i, run.filter);
    }
}

// The recovery's bound (fuzz_ekf_recovery and its regression test): the tilt within 2 deg after
// 10 s at rest, or after longer for the one error that no reading at rest can tell from a steady
// acceleration. A tilt that lengthens |a| by less than EkfParams::accelRecoveryGravityTolerance
// (under 14 deg), about an axis that moves the field's angle to the vertical by less than twice
// accelRecoveryDipMargin (about magnetic north), reads exactly as gravity plus a steady
// horizontal acceleration along magnetic east or west (about any axis when the field reference
// was learned from the data, garbage included). The filter may then wait until that
// acceleration would have reached accelRecoveryVelocity, as a car pulling away does. Returns
// those extra seconds for the filter's tilt now, 0 when the readings can tell.
inline double extraSecondsTheReadingsCannotTell(const fw::app::AttitudeFilter& filter) {
    const EkfParams<float>& p = filter.ekf().params();
    const double tilt = tiltDeg(filter.attitude()) * 3.141592653589793 / 180.0;
    const double g = p.gravity;
    if (!(tilt > 0) || g / std::cos(tilt) - g >= p.accelRecoveryGravityTolerance) return 0;
    // The field witnesses only against a reference the filter was given: one learned from the
    // data may have been learned from the garbage itself, and then says nothing of the tilt.
    if (filter.ekf().state().magReferenceExternal) {
        const quat::Vec3<float> field = restSample().mag, down(0, 0, 1);
        const quat::Vec3<float> estimatedDown = quat::rotateEarthToBody(filter.attitude(), down);
        const double dipShift = std::abs(quat::angleBetweenVectors<float>(field, estimatedDown) -
                                         quat::angleBetweenVectors<float>(field, down));
        if (dipShift >= 2 * p.accelRecoveryDipMargin) return 0;
    }
    // The disagreement integrated as velocity: gravity turned by the tilt, less gravity.
    return p.accelRecoveryVelocity / (2 * g * std::sin(tilt / 2)) + 1;
}

// The bound over a rest period. A tilt error can move at rest (heading updates through the
// correlations garbage left in P turn it), from an axis the readings cannot tell to one they can;
// the filter's rest witness then needs accelRecoveryRestS of readings that tell (a fuzz finding,
// session 18: the field could tell the error from 9.2 s at rest on, the filter levelled at
// 10.2 s). observe() after every cycle at rest (restFor's); extraSeconds() is the time the filter
// may take beyond the rest observed so far: the velocity's for an error the readings cannot
// tell, else what is left of accelRecoveryRestS (plus half a second) since they began to tell.
class RecoveryBound {
  public:
    void observe(const fw::app::AttitudeFilter& filter) {
        restS_ += kCycleS;
        const bool tells = extraSecondsTheReadingsCannotTell(filter) == 0;
        if (tells && !telling_) tellingSinceS_ = restS_;
        telling_ = tells;
    }
    double extraSeconds(const fw::app::AttitudeFilter& filter) const {
        const double cannotTell = extraSecondsTheReadingsCannotTell(filter);
        if (cannotTell > 0 || !telling_) return cannotTell;
        const double witness = tellingSinceS_ + filter.ekf().params().accelRecoveryRestS + 0.5;
        return std::max(0.0, witness - restS_);
    }

  private:
    double restS_ = 0;  // observed at rest so far
    double tellingSinceS_ = 0;
    bool telling_ = false;
};

}  // namespace imu::fuzz
