// ns per EKF step (predict + gyro, accelerometer and magnetometer updates), float and double,
// and the covariance arithmetic alone.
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

// Steps a filter from makeFilter() through the stream, a fresh one each time the stream starts
// again: the stream's last attitude is not its first, and a filter kept across the jump is left
// wrong (until session 13 this bench kept it: the EKF then gated the accelerometer and refused
// the magnetometer on almost every timed step, and the figures were those of a cheaper step).
template <typename T, typename MakeFilter>
void runSteps(benchmark::State& state, MakeFilter makeFilter) {
    const auto samples = makeSamples<T>(4096);
    auto filter = makeFilter();
    filter.step(samples[0]);
    std::size_t i = 1;
    for (auto _ : state) {
        filter.step(samples[i]);
        benchmark::DoNotOptimize(filter.attitude());
        if (++i == samples.size()) {
            i = 1;
            state.PauseTiming();
            filter = makeFilter();
            filter.step(samples[0]);
            state.ResumeTiming();
        }
    }
    state.SetItemsProcessed(state.iterations());
}

template <typename T>
void BM_EkfStep(benchmark::State& state) {
    runSteps<T>(state, [] {
        imu::Ekf<T> ekf;
        ekf.setMagneticReference(imu::quat::Vec3<T>(T(38.77), T(-1.18), T(24.15)));
        return ekf;
    });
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

// The covariance arithmetic of one step and nothing else (no model evaluation, gating logic,
// heuristics or library calls): Phi P Phi^T with the process noise, the gyro's, accelerometer's
// and magnetometer's scalar updates folded into their passes over P, and the one normalisation
// projection after them, on a converged filter's P. The floor the 10-state model's step
// cannot go below with this arithmetic; P is reset to the same matrix each iteration (a 10x10
// copy, counted in).
template <typename T>
void BM_EkfCovarianceArithmetic(benchmark::State& state) {
    namespace ekf = imu::ekf;
    using Vec3 = imu::quat::Vec3<T>;
    using Vec4 = Eigen::Matrix<T, 4, 1>;
    imu::Ekf<T> filter;
    filter.setMagneticReference(Vec3(T(38.77), T(-1.18), T(24.15)));
    for (const auto& s : makeSamples<T>(2000)) filter.step(s);
    const ekf::StateVector<T> x0 = filter.state().x;
    const ekf::StateMatrix<T> P0 = filter.state().P;
    const imu::quat::Quat<T> q = x0.template segment<4>(ekf::kQ);
    const ekf::TransitionBlocks<T> phi =
        ekf::transitionBlocks(q, ekf::rotationStep<T>(x0.template segment<3>(ekf::kW), T(0.01)));
    const ekf::Mat34<T> ha =
        ekf::paperEarthToBodyJacobian<T>(q, Vec3(T(0), T(0), T(-imu::units::kStandardGravity)));
    const Vec4 hm = T(2) * Vec4(-q[3], -q[2], q[1], q[0]);
    const T r = T(1e-4), noise = T(1e-8);
    for (auto _ : state) {
        ekf::StateMatrix<T> P = P0;
        ekf::StateVector<T> x = x0;
        ekf::propagateCovariance(P, phi.dqdq, phi.dqdw);
        ekf::addTangentNoise(P, q, noise);
        for (int i = 0; i < 3; ++i) {
            P(ekf::kW + i, ekf::kW + i) += noise;
            P(ekf::kB + i, ekf::kB + i) += noise;
        }
        ekf::ScalarUpdateSequence<T, 3> gyro;
        for (int i = 0; i < 3; ++i) {
            const int w = ekf::kW + i, b = ekf::kB + i;
            gyro.add(
                x, ekf::StateVector<T>(P.col(w) + P.col(b)),
                [w, b](const auto& v) { return v[w] + v[b]; }, r, T(0));
        }
        gyro.apply(P);
        const Eigen::Matrix<T, ekf::kStateSize, 3> pht =
            P.template leftCols<4>().lazyProduct(ha.transpose());
        const imu::quat::Mat3<T> S =
            ha.lazyProduct(pht.template topRows<4>()) + r * imu::quat::Mat3<T>::Identity();
        benchmark::DoNotOptimize(ekf::mahalanobisSquared<T>(S, Vec3(T(0.01), T(0.02), T(0.03))));
        ekf::ScalarUpdateSequence<T, 3> accel;
        for (int i = 0; i < 3; ++i) {
            const Vec4 hi = ha.row(i).transpose();
            accel.add(
                x, ekf::StateVector<T>(pht.col(i)),
                [&hi](const auto& v) { return hi.dot(v.template head<4>()); }, r, T(0));
        }
        accel.apply(P);
        const ekf::StateVector<T> phm = ekf::covarianceTimesQuaternionRow(P, hm);
        ekf::ScalarUpdateSequence<T, 1> mag;
        mag.add(x, phm, hm.dot(phm.template head<4>()) + r, T(0));
        mag.apply(P);
        ekf::projectNormalisation(P, q, T(1));
        benchmark::DoNotOptimize(P(0, 0));
        benchmark::DoNotOptimize(x[0]);
    }
}

template <typename T>
void BM_Madgwick(benchmark::State& state) {
    runSteps<T>(state, [] { return imu::Madgwick<T>(); });
}

template <typename T>
void BM_Mahony(benchmark::State& state) {
    runSteps<T>(state, [] { return imu::Mahony<T>(); });
}

}  // namespace

BENCHMARK_TEMPLATE(BM_EkfStep, double);
BENCHMARK_TEMPLATE(BM_EkfStep, float);
BENCHMARK_TEMPLATE(BM_EkfPredict, double);
BENCHMARK_TEMPLATE(BM_EkfPredict, float);
BENCHMARK_TEMPLATE(BM_EkfAccelUpdate, double);
BENCHMARK_TEMPLATE(BM_EkfAccelUpdate, float);
BENCHMARK_TEMPLATE(BM_EkfCovarianceArithmetic, double);
BENCHMARK_TEMPLATE(BM_EkfCovarianceArithmetic, float);
BENCHMARK_TEMPLATE(BM_Madgwick, double);
BENCHMARK_TEMPLATE(BM_Mahony, double);
