// ns per EKF step (predict + gyro, accelerometer and magnetometer updates), float and double.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "estimation/ekf.hpp"
#include "estimation/madgwick.hpp"
#include "estimation/mahony.hpp"
#include "math/units.hpp"

namespace {

// A slowly tumbling board sampled at 100 Hz, with a little noise-like wobble on each sensor.
template <typename T>
std::vector<imu::ImuSample<T>> makeSamples(int n) {
    std::vector<imu::ImuSample<T>> out;
    imu::quat::Quat<double> q = imu::quat::identity<double>();
    const imu::quat::Vec3<double> field(38.77, -1.18, 24.15);
    for (int k = 0; k < n; ++k) {
        const double t = k * 0.01;
        const imu::quat::Vec3<double> w(0.3 * std::sin(0.7 * t), 0.2 * std::cos(0.5 * t), 0.4);
        q = imu::quat::multiply(q, imu::quat::fromRotationVector<double>(w * 0.01));
        imu::ImuSample<T> s;
        s.t = T(t);
        s.gyro = (w + imu::quat::Vec3<double>::Constant(0.003 * std::sin(13.0 * k))).cast<T>();
        s.accel = (imu::quat::rotateEarthToBody<double>(q, {0, 0, -imu::units::kStandardGravity}) +
                   imu::quat::Vec3<double>::Constant(0.02 * std::sin(7.0 * k)))
                      .cast<T>();
        s.mag = (imu::quat::rotateEarthToBody<double>(q, field) +
                 imu::quat::Vec3<double>::Constant(0.2 * std::cos(5.0 * k)))
                    .cast<T>();
        out.push_back(s);
    }
    return out;
}

template <typename Filter, typename T>
void runSteps(benchmark::State& state, Filter& filter) {
    const auto samples = makeSamples<T>(4096);
    filter.step(samples[0]);
    std::size_t i = 1;
    for (auto _ : state) {
        filter.step(samples[i]);
        benchmark::DoNotOptimize(filter.attitude());
        if (++i == samples.size()) {
            // Keep time increasing: restart the stream 41 s later.
            i = 1;
            state.PauseTiming();
            filter.step(samples[0]);
            state.ResumeTiming();
        }
    }
    state.SetItemsProcessed(state.iterations());
}

template <typename T>
void BM_EkfStep(benchmark::State& state) {
    imu::Ekf<T> ekf;
    ekf.setMagneticReference(imu::quat::Vec3<T>(T(38.77), T(-1.18), T(24.15)));
    runSteps<imu::Ekf<T>, T>(state, ekf);
}

template <typename T>
void BM_EkfPredict(benchmark::State& state) {
    imu::Ekf<T> ekf;
    ekf.initialise(imu::quat::Quat<T>(T(1), T(0), T(0), T(0)));
    for (auto _ : state) {
        ekf.predict(T(0.01));
        benchmark::DoNotOptimize(ekf.state().P(0, 0));
    }
}

template <typename T>
void BM_EkfAccelUpdate(benchmark::State& state) {
    imu::Ekf<T> ekf;
    ekf.initialise(imu::quat::Quat<T>(T(1), T(0), T(0), T(0)));
    const imu::quat::Vec3<T> z(T(0.01), T(-0.02), T(-9.80));
    for (auto _ : state) {
        ekf.updateAccel(z);
        benchmark::DoNotOptimize(ekf.state().P(0, 0));
    }
}

template <typename T>
void BM_Madgwick(benchmark::State& state) {
    imu::Madgwick<T> f;
    runSteps<imu::Madgwick<T>, T>(state, f);
}

template <typename T>
void BM_Mahony(benchmark::State& state) {
    imu::Mahony<T> f;
    runSteps<imu::Mahony<T>, T>(state, f);
}

}  // namespace

BENCHMARK_TEMPLATE(BM_EkfStep, double);
BENCHMARK_TEMPLATE(BM_EkfStep, float);
BENCHMARK_TEMPLATE(BM_EkfPredict, double);
BENCHMARK_TEMPLATE(BM_EkfPredict, float);
BENCHMARK_TEMPLATE(BM_EkfAccelUpdate, double);
BENCHMARK_TEMPLATE(BM_EkfAccelUpdate, float);
BENCHMARK_TEMPLATE(BM_Madgwick, double);
BENCHMARK_TEMPLATE(BM_Mahony, double);
