// Accuracy table: EKF, Madgwick and Mahony on the same simulated GY-85 data, per profile.
// Magnetometer: the simulator's calibrated stream (true iron removed); magnetic reference: the
// simulator's earth field (what the WMM gives at the site). Scored after a 10 s settling time
// (sim/simulated_accuracy.hpp; tests/estimation/test_accuracy_table.cpp holds the README's
// table).
// The last four profiles (translation, fastrotation, magdisturbance, vibration) are the hard ones
// of issue 12; tests/estimation/test_sim_profiles.cpp bounds their max error.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "estimation/accuracy.hpp"
#include "sim/simulated_accuracy.hpp"

namespace {

using namespace imu;

struct Profile {
    sim::ProfileKind kind;
    double durationS;
};

}  // namespace

int main(int argc, char** argv) {
    const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1;
    const double settleS = 10.0;
    const Profile profiles[] = {
        {sim::ProfileKind::Static, 120.0},         {sim::ProfileKind::RateTable, 120.0},
        {sim::ProfileKind::Tumble, 120.0},         {sim::ProfileKind::Drive, 180.0},
        {sim::ProfileKind::Translation, 120.0},    {sim::ProfileKind::FastRotation, 120.0},
        {sim::ProfileKind::MagDisturbance, 120.0}, {sim::ProfileKind::Vibration, 120.0}};
    std::printf(
        "Attitude accuracy on the simulated GY-85, 100 Hz, seed %llu, settle %.0f s "
        "(errors in deg)\n\n",
        static_cast<unsigned long long>(seed), settleS);
    for (const auto& p : profiles) {
        const sim::SimulatedAccuracy a = sim::simulatedAccuracy(p.kind, p.durationS, seed, settleS);
        std::printf("%s", estimation::formatAccuracyTable(a.rows).c_str());
        std::printf("(%zu samples, %.0f s; roll/yaw skipped near +-90 deg pitch: %zu)\n\n",
                    a.samples, p.durationS, a.rows.front().report.nearGimbalLock);
    }
    std::printf(
        "targets: static <= 0.1 deg (aim 0.03 roll/pitch RMS, 0.3 yaw RMS); "
        "ratetable <= 0.5 deg RMS\n");
    return 0;
}
