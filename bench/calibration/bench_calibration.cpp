// Time to calibrate the magnetometer: ellipsoid fit, diagonal fit, the whole run, and the
// firmware's streaming min/max per sample.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "calibration/ellipsoid_fit.hpp"
#include "calibration/mag_calibration.hpp"
#include "calibration/robust_minmax.hpp"

namespace {

using Eigen::Vector3d;

// A spiral over the whole sphere through a full soft-iron distortion, 0.2 uT noise.
std::vector<Vector3d> samples(int n) {
    Eigen::Matrix3d a;
    a << 1.08, 0.06, -0.04, 0.06, 0.95, 0.05, -0.04, 0.05, 1.02;
    const Vector3d b(15, -10, 25);
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.2);
    std::vector<Vector3d> out;
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) / n, z = 1 - 2 * t, r = std::sqrt(1 - z * z);
        const double lon = 2 * std::numbers::pi * 40 * t;
        const Vector3d h = 45.7 * Vector3d(r * std::cos(lon), r * std::sin(lon), z);
        out.push_back(a * h + b + Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    return out;
}

void BM_EllipsoidFit(benchmark::State& state) {
    const auto raw = samples(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(imu::calibration::fitEllipsoid(raw));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EllipsoidFit)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_DiagonalFit(benchmark::State& state) {
    const auto raw = samples(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(imu::calibration::fitDiagonal(raw));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DiagonalFit)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_CalibrationRun(benchmark::State& state) {
    imu::calibration::MagCalInput in;
    in.mag = samples(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(imu::calibration::calibrateMagnetometer(in));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CalibrationRun)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_StreamingMinMaxPerSample(benchmark::State& state) {
    const auto raw = samples(10000);
    std::vector<imu::quat::Vec3<float>> rawF;
    for (const auto& m : raw) rawF.push_back(m.cast<float>());
    imu::calibration::RobustMinMax<float> mm;
    std::size_t i = 0;
    for (auto _ : state) {
        mm.add(rawF[i]);
        i = (i + 1) % rawF.size();
    }
    benchmark::DoNotOptimize(mm.calibration());
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StreamingMinMaxPerSample);

}  // namespace
