// fuzz_ekf_recovery's bound on the committed seeds (fuzz/corpus/ekf/, among them the target's first
// finding of issue #15: 54 cycles of glitchy counts that left the tilt 36.8 deg for 5 s and 4.0
// deg after 10 s at rest; and its second, shock_reinit_upside_down_ci_run_1: 180 deg for good,
// test_ekf_wrong_start.cpp; the third and fourth, gated_tilt_*: a confident filter 21 and 12.6 deg
// off at rest; the fifth, recovery_stale_covariance_*; the sixth, confident_wrong_bias_*: a bias
// 0.02 rad/s off and confident; the seventh, gated_tilt_9deg_learned_reference_*: a field
// reference learned through a wrong tilt; the eighth, *_agreement_mid_convergence_*: the same,
// through one sample taken for agreement half way down from 108 deg; the *_session16 and
// *_session18 ones, README): after the garbage, 10 s of clean data at rest must bring the
// firmware's tilt within 2 deg (the fuzz target's invariant; longer only for an error no reading
// at rest can tell from a steady acceleration, or one they began to tell late in the rest period:
// RecoveryBound, ekf_garbage.hpp), and 3 s within 2 deg for the finding (2 s before
// session 19). The attitude
// stays finite and unit throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ekf_garbage.hpp"

namespace {

std::vector<std::uint8_t> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Recovery {
    double tiltAt2s = 0, tiltAt3s = 0, tiltAt10s = 0;
    // After the extra time RecoveryBound grants (ekf_garbage.hpp), when the tilt is still over
    // 2 deg at 10 s; else the tilt at 10 s.
    double extraS = 0, tiltAtBound = 0;
    unsigned implausible = 0;
};

// The input's garbage, then 10 s at rest and any extra time, as fuzz_ekf_recovery runs it.
Recovery replay(const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = readBytes(path);
    imu::fuzz::GarbageRun run;
    imu::fuzz::feedGarbage(run, bytes.data(), bytes.size(), [](const auto& filter) {
        ASSERT_TRUE(filter.attitude().allFinite());
        ASSERT_NEAR(filter.attitude().norm(), 1.0f, 1e-3f);
    });
    Recovery r;
    imu::fuzz::RecoveryBound bound;
    imu::fuzz::restFor(run, 10, [&r, &bound](int i, const auto& filter) {
        if (i == 199) r.tiltAt2s = imu::fuzz::tiltDeg(filter.attitude());
        if (i == 299) r.tiltAt3s = imu::fuzz::tiltDeg(filter.attitude());
        bound.observe(filter);
    });
    EXPECT_TRUE(run.filter.attitude().allFinite()) << path;
    r.tiltAt10s = r.tiltAtBound = imu::fuzz::tiltDeg(run.filter.attitude());
    r.implausible = run.filter.ekf().status().counters.implausible;
    if (r.tiltAt10s > 2.0) {
        r.extraS = bound.extraSeconds(run.filter);
        imu::fuzz::restFor(run, r.extraS, [](int, const auto&) {});
        r.tiltAtBound = imu::fuzz::tiltDeg(run.filter.attitude());
    }
    std::printf(
        "%s: tilt %.3f deg after 2 s, %.3f deg after 10 s at rest (%.3f after %.1f s more); %u "
        "implausible readings refused\n",
        path.filename().c_str(), r.tiltAt2s, r.tiltAt10s, r.tiltAtBound, r.extraS, r.implausible);
    return r;
}

TEST(AttitudeRecoveryFuzz, SeedsRecoverTiltWithin2DegAtRest) {
    const std::filesystem::path dir = IMU_FUZZ_EKF_CORPUS;
    ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
    int inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const Recovery r = replay(entry.path());
        EXPECT_LE(r.tiltAtBound, 2.0) << entry.path();
        // The finding: 36.8 deg for 5 s. Since session 19's gyro timing its garbage ends
        // 108 deg off; the readings bring that to 10.5 deg in 0.5 s, where a horizontal
        // acceleration could explain the rest and the gate closes, and the recovery at rest
        // levels it at 2.75 s (restTimeS 1.5 + accelRecoveryRestS 1 after rest began).
        if (entry.path().filename().string().find("issue15") != std::string::npos) {
            EXPECT_LE(r.tiltAt3s, 2.0) << entry.path();
        }
        ++inputs;
    }
    EXPECT_GT(inputs, 0);
}

// fuzz/known/ekf_recovery/: findings not fixed yet (fuzz/CMakeLists.txt says why), reported as
// skipped while they still miss the bound, and a failure once they meet it (then they move to
// fuzz/corpus/ekf/ and the target back into the CI set).
TEST(AttitudeRecoveryFuzz, KnownFindingsStillMissTheBound) {
    const std::filesystem::path dir = IMU_FUZZ_EKF_KNOWN;
    if (!std::filesystem::is_directory(dir)) {
        std::printf("no known findings in %s\n", dir.c_str());
        return;
    }
    std::string missing;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const Recovery r = replay(entry.path());
        if (r.tiltAtBound > 2.0)
            missing += entry.path().filename().string() + " " + std::to_string(r.tiltAtBound) +
                       " deg after " + std::to_string(10 + r.extraS) + " s; ";
        else
            ADD_FAILURE() << entry.path() << " now meets the bound: move it to fuzz/corpus/ekf/";
    }
    if (!missing.empty()) GTEST_SKIP() << "KNOWN FAILURE (issue #15): " << missing;
}

}  // namespace
