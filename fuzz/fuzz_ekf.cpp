// The firmware's attitude filter (AttitudeFilter: the core's CycleEstimator with the default
// parameters) fed arbitrary samples (ekf_garbage.hpp says how bytes become samples), then clean
// data at rest.
// Invariants: after every cycle the attitude is finite and a unit quaternion (target ekf, 0.5 s at
// rest after the garbage); and
// (target ekf_recovery, built with IMU_FUZZ_EKF_RECOVERY) after the garbage, kRecoverySeconds of
// clean data at rest bring the tilt within kTiltBoundDeg of level. Its first finding (issue #15:
// a 36.8 deg tilt still 1.6 deg off after 120 s at rest, fixed by the EKF's plausibility checks)
// and its second (a 10 g reading that initialised the attitude upside down, 180 deg for good;
// fixed by initialising from gravity alone and levelling at a recovery), its third (21 deg,
// confident, gated at rest: the recovery at rest) and fourth (12.6 deg, where only the field can
// tell a wrong tilt from an acceleration: EkfParams::accelRecoveryDipMargin) and the later ones
// (README) are seeds in fuzz/corpus/ekf/; tests/firmware/test_attitude_recovery_fuzz.cpp replays
// every seed with the same bound. ekf_garbage.hpp's extraSecondsTheReadingsCannotTell gives the
// filter longer for the one error no reading at rest can tell from a steady acceleration.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "ekf_garbage.hpp"
#include "fuzz_check.hpp"

using namespace imu;

namespace {

#ifdef IMU_FUZZ_EKF_RECOVERY
constexpr bool kRecoveryTarget = true;
constexpr double kRecoverySeconds = 10;
#else
constexpr bool kRecoveryTarget = false;
constexpr double kRecoverySeconds = 0.5;  // enough to see clean data handled; keeps it fast
#endif
constexpr double kTiltBoundDeg = 2;

void checkAttitude(const fw::app::AttitudeFilter& filter) {
    const quat::Quat<float> q = filter.attitude();
    FUZZ_CHECK(q.allFinite());
    FUZZ_CHECK(std::fabs(q.norm() - 1.0f) < 1e-3f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::GarbageRun run;
    fuzz::feedGarbage(run, data, size, checkAttitude);
    // IMU_FUZZ_EKF_TRACE=SECONDS (running one input): print the tilt each second for longer.
    static const char* trace = std::getenv("IMU_FUZZ_EKF_TRACE");
    fuzz::RecoveryBound bound;
    fuzz::restFor(run, trace ? std::atof(trace) : kRecoverySeconds,
                  [&bound](int i, const fw::app::AttitudeFilter& filter) {
                      checkAttitude(filter);
                      if (kRecoveryTarget) bound.observe(filter);
                      if (trace && i % 100 == 99)
                          std::fprintf(stderr, "t %3d s tilt %.3f deg\n", (i + 1) / 100,
                                       fuzz::tiltDeg(filter.attitude()));
                  });
    if (trace) return 0;
    FUZZ_CHECK(run.filter.initialised());
#ifdef IMU_FUZZ_EKF_RECOVERY
    const double tilt = fuzz::tiltDeg(run.filter.attitude());
    if (!(tilt <= kTiltBoundDeg)) {
        const double extra = bound.extraSeconds(run.filter);
        fuzz::restFor(run, extra, [](int, const auto& filter) { checkAttitude(filter); });
        const double after = fuzz::tiltDeg(run.filter.attitude());
        if (!(after <= kTiltBoundDeg)) {
            std::fprintf(stderr, "tilt %.3f deg after %.0f s at rest, %.3f after %.1f s more\n",
                         tilt, kRecoverySeconds, after, extra);
            FUZZ_CHECK(after <= kTiltBoundDeg);
        }
    }
#else
    (void)kTiltBoundDeg;
#endif
    return 0;
}
