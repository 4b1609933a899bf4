#pragma once
// What a reference lets a filter score. At rest gravity alone gives the vertical, and the
// accelerometer measures it to within its noise, so its angle to the reference's vertical there
// is the reference's own tilt (marker frame against the sensor's axes, world against gravity),
// which every filter's score carries. A filter scored on the same samples is compared with it.
// (In motion the accelerometer is no judge: a sideways acceleration of 2.4 m/s^2 changes |a| by
// only 0.3 m/s^2 but tilts the measured vertical by 14 deg.)
#include <cstddef>
#include <vector>

#include "estimation/filter_runner.hpp"
#include "estimation/imu_sample.hpp"
#include "math/quaternion.hpp"

namespace imu::bench {

// Which samples count: |a| within accelMs2 of g, rate below rateRadS.
struct StillThresholds {
    double accelMs2;
    double rateRadS;
};
inline constexpr StillThresholds kAtRest{0.05, 0.05};

struct ReferenceFloor {
    std::size_t samples = 0;    // samples still enough, with a reference and an estimate
    double accelRmsDeg = 0;     // accelerometer's vertical against the reference's, RMS
    double estimateRmsDeg = 0;  // the estimate's tilt error on the same samples, RMS
};

// samples: body FRD; truth and estimate: body FLU to a z-up world (as bench_real_data scores
// them), time stamps in the samples' clock.
ReferenceFloor referenceFloor(const std::vector<ImuSample<double>>& samples,
                              const std::vector<estimation::AttitudeRecord>& truth,
                              const std::vector<estimation::AttitudeRecord>& estimate,
                              double gravity, StillThresholds still);

// The constant rotation between the reference's body axes and the sensor's (both FLU) that
// best maps the reference's vertical onto the accelerometer's at rest (Wahba's problem, solved
// by SVD), pulled towards identity about the axes the rest samples leave unseen. A diagnostic:
// scoring against the truth turned by it shows how much of a filter's inclination figure is a
// fixed misalignment of the reference rather than the filter's error in motion.
struct ReferenceAlignment {
    quat::Quat<double> q = quat::identity<double>();  // R(q) v_reference = v_sensor
    double angleDeg = 0;                              // size of that rotation
    std::size_t samples = 0;
};

ReferenceAlignment alignReference(const std::vector<ImuSample<double>>& samples,
                                  const std::vector<estimation::AttitudeRecord>& truth,
                                  double gravity);

// truth (body FLU of the reference) as the attitude of the sensor's axes.
std::vector<estimation::AttitudeRecord> alignedTruth(
    const std::vector<estimation::AttitudeRecord>& truth, const ReferenceAlignment& alignment);

}  // namespace imu::bench
