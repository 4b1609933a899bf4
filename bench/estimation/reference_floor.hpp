#pragma once
// What a reference lets a filter score. At rest (|a| within kStaticAccelMs2 of g, rate below
// kStaticRateRadS) gravity alone gives the vertical, and the accelerometer measures it to within
// its noise, so its angle to the reference's vertical there is the reference's own tilt
// (marker frame against the sensor's axes, world against gravity), which every filter's score
// carries. A filter scored on the same samples is compared with it.
#include <cstddef>
#include <vector>

#include "estimation/filter_runner.hpp"
#include "estimation/imu_sample.hpp"

namespace imu::bench {

inline constexpr double kStaticAccelMs2 = 0.05;
inline constexpr double kStaticRateRadS = 0.05;

struct ReferenceFloor {
    std::size_t samples = 0;    // samples at rest with a reference and an estimate
    double accelRmsDeg = 0;     // accelerometer's vertical against the reference's, RMS
    double estimateRmsDeg = 0;  // the estimate's tilt error on the same samples, RMS
};

// samples: body FRD; truth and estimate: body FLU to a z-up world (as bench_real_data scores
// them), time stamps in the samples' clock.
ReferenceFloor referenceFloor(const std::vector<ImuSample<double>>& samples,
                              const std::vector<estimation::AttitudeRecord>& truth,
                              const std::vector<estimation::AttitudeRecord>& estimate,
                              double gravity);

}  // namespace imu::bench
