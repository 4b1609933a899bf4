// The EKF's accelerometer low-pass (strapdown_low_pass.hpp): its model of the lag a gyro-bias
// error causes, against numerical differentiation and against the lag itself.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/strapdown_low_pass.hpp"

namespace {

using namespace imu;
using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

constexpr double kDt = 0.01;
constexpr double kTau = 1.0;
constexpr double kGain = kDt / (kTau + kDt);
const Vec3 kGravityUp(0, 0, -9.80665);  // specific force at rest, NED

Vec3 bodyRate(double t) {
    return Vec3(0.8 * std::sin(0.7 * t), 0.5 * std::cos(0.4 * t), 0.3);
}

struct LowPassRun {
    Vec3 output = Vec3::Zero();
    Vec3 lagFree = Vec3::Zero();  // the true specific force, body axes
    ekf::AccelBiasModel<double> model;
};

// A board turning at bodyRate with a gyro whose bias is trueBias; the frame turns with the
// estimate usedBias. Readings: gravity alone.
LowPassRun runFor(double seconds, const Vec3& trueBias, const Vec3& usedBias) {
    ekf::StrapdownLowPass<double> filter;
    filter.reset(quat::identity<double>());
    Quat attitude = quat::identity<double>();  // body to earth
    LowPassRun run;
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
        const Vec3 w = bodyRate(k * kDt);
        attitude = quat::normalized<double>(
            quat::multiply(attitude, quat::fromRotationVector<double>(Vec3(w * kDt))));
        const Vec3 gyro = w + trueBias;
        filter.addTime(kDt);
        filter.advance(gyro - usedBias, usedBias);
        run.lagFree = quat::rotateEarthToBody<double>(attitude, kGravityUp);
        run.output = filter.filter(run.lagFree, kGain, 1.0, run.model);
    }
    return run;
}

// model.bias = d(output)/d(b) for the true bias b, so turning the frame with an estimate off by
// +eps moves the output by -eps times each column. To within 2 %: the model takes a step's turn
// as the rate's rotation followed by the bias's, which is off by the order of |w| dt (1 % here).
TEST(StrapdownLowPass, BiasModelMatchesNumericalDifferentiation) {
    const Vec3 bias(0.01, -0.02, 0.005);
    const LowPassRun base = runFor(20, bias, bias);
    const double eps = 1e-6;
    for (int j = 0; j < 3; ++j) {
        const LowPassRun moved = runFor(20, bias, bias + eps * Vec3::Unit(j));
        const Vec3 numeric = -(moved.output - base.output) / eps;
        const Vec3 modelled = base.model.bias.col(j);
        EXPECT_LT((numeric - modelled).norm(), 0.02 * modelled.norm())
            << "column " << j << ": " << numeric.transpose() << " against " << modelled.transpose();
    }
    // With the estimate constant, the offset is bias * estimate: the model adds nothing.
    EXPECT_LT((base.model.bias * bias - base.model.offset).norm(), 1e-9);
    EXPECT_LT((base.output - base.lagFree).norm(), 1e-9);  // the right bias: no lag
}

// A wrong estimate: the output lags the truth by what the model says, to first order.
TEST(StrapdownLowPass, BiasModelPredictsTheLagOfAWrongEstimate) {
    const Vec3 trueBias(0.01, -0.02, 0.005);
    const Vec3 estimate = trueBias + Vec3(0.002, 0.001, -0.0015);  // 0.15 deg/s off
    const LowPassRun run = runFor(20, trueBias, estimate);
    const Vec3 lag = run.output - run.lagFree;
    const Vec3 predicted = run.model.bias * trueBias - run.model.offset;
    std::printf("lag of a 0.15 deg/s bias error: %.4f m/s^2, modelled to %.1e\n", lag.norm(),
                (lag - predicted).norm());
    EXPECT_GT(lag.norm(), 0.01);
    EXPECT_LT((lag - predicted).norm(), 0.01 * lag.norm());
}

// Still, a bias error e makes the output lag by about tau e x a (a: the reading, gravity's
// specific force): the model at rest is -tau [e x] a = tau [a x], times (tau + dt) (1 - gain) /
// tau for the discrete filter.
TEST(StrapdownLowPass, AtRestTheModelIsTauTimesTheReadingCross) {
    ekf::StrapdownLowPass<double> filter;
    filter.reset(quat::identity<double>());
    ekf::AccelBiasModel<double> model;
    for (int k = 0; k < 2000; ++k) {
        filter.addTime(kDt);
        filter.advance(Vec3::Zero(), Vec3::Zero());
        filter.filter(kGravityUp, kGain, 1.0, model);
    }
    quat::Mat3<double> cross;
    for (int j = 0; j < 3; ++j) cross.col(j) = kGravityUp.cross(Vec3::Unit(j));
    const quat::Mat3<double> expected = (kTau + kDt) * (1 - kGain) * cross;
    EXPECT_LT((model.bias - expected).norm(), 1e-6 * expected.norm());
}

}  // namespace
