// Analytic Jacobians of the EKF models against central differences.
#include <gtest/gtest.h>

#include <random>

#include "estimation/ekf_jacobians.hpp"
#include "estimation/vector_observation.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"

namespace {

using namespace imu;
using ekf::StateMatrix;
using ekf::StateVector;

StateVector<double> randomState(std::mt19937& rng, double rateScale) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    StateVector<double> x;
    quat::Quat<double> q(u(rng), u(rng), u(rng), u(rng));
    x.segment<4>(ekf::kQ) = q.normalized();
    for (int i = 0; i < 3; ++i) {
        x[ekf::kW + i] = rateScale * u(rng);
        x[ekf::kB + i] = 0.05 * u(rng);
    }
    return x;
}

template <int Rows, typename F>
Eigen::Matrix<double, Rows, ekf::kStateSize> numericJacobian(F f, const StateVector<double>& x) {
    Eigen::Matrix<double, Rows, ekf::kStateSize> j;
    const double h = 1e-6;
    for (int i = 0; i < ekf::kStateSize; ++i) {
        StateVector<double> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        j.col(i) = (f(xp) - f(xm)) / (2 * h);
    }
    return j;
}

TEST(EkfJacobians, TransitionMatchesNumericalDifferentiation) {
    std::mt19937 rng(3);
    // Slow (series branch of exp) and fast (closed form) rotations, several step lengths.
    for (double rateScale : {1e-4, 0.05, 3.0, 20.0}) {
        for (double dt : {0.001, 0.01, 0.1}) {
            for (int trial = 0; trial < 20; ++trial) {
                const StateVector<double> x = randomState(rng, rateScale);
                const StateMatrix<double> analytic = ekf::transitionMatrix(x, dt);
                const StateMatrix<double> numeric = numericJacobian<ekf::kStateSize>(
                    [dt](const StateVector<double>& s) { return ekf::processModel(s, dt); }, x);
                EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-8)
                    << "rate scale " << rateScale << " dt " << dt;
            }
        }
    }
}

TEST(EkfJacobians, ProcessModelIsTheExactQuaternionStep) {
    // A constant rate for 1 s in 100 steps equals one rotation of w * 1 s.
    StateVector<double> x = StateVector<double>::Zero();
    x.segment<4>(ekf::kQ) = quat::fromEuler(0.3, -0.2, 1.0);
    x.segment<3>(ekf::kW) = quat::Vec3<double>(0.4, -0.7, 1.3);
    const quat::Quat<double> expected = quat::multiply<double>(
        x.segment<4>(ekf::kQ), quat::fromRotationVector<double>(x.segment<3>(ekf::kW)));
    for (int k = 0; k < 100; ++k) x = ekf::processModel(x, 0.01);
    EXPECT_LT(quat::angleBetween<double>(x.segment<4>(ekf::kQ), expected), 1e-12);
}

TEST(EkfJacobians, AccelAndMagMatchNumericalDifferentiation) {
    std::mt19937 rng(5);
    const quat::Vec3<double> field(38.77, -1.18, 24.15);
    for (int trial = 0; trial < 50; ++trial) {
        const StateVector<double> x = randomState(rng, 1.0);
        const auto ha = ekf::vectorJacobian(x, quat::Vec3<double>(0, 0, -units::kStandardGravity));
        const auto na = numericJacobian<3>(
            [](const StateVector<double>& s) {
                return ekf::accelModel(s, units::kStandardGravity);
            },
            x);
        EXPECT_LT((ha - na).cwiseAbs().maxCoeff(), 1e-7);
        const auto hm = ekf::vectorJacobian(x, field);
        const auto nm = numericJacobian<3>(
            [&](const StateVector<double>& s) { return ekf::magModel(s, field); }, x);
        EXPECT_LT((hm - nm).cwiseAbs().maxCoeff(), 1e-6);
    }
}

TEST(EkfJacobians, GyroMatchesNumericalDifferentiation) {
    std::mt19937 rng(7);
    const StateVector<double> x = randomState(rng, 1.0);
    const auto n =
        numericJacobian<3>([](const StateVector<double>& s) { return ekf::gyroModel(s); }, x);
    EXPECT_LT((ekf::gyroJacobian<double>() - n).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(EkfJacobians, PaperRotationIsTheTransposeOfR) {
    std::mt19937 rng(9);
    const StateVector<double> x = randomState(rng, 1.0);
    const quat::Quat<double> q = x.segment<4>(ekf::kQ);
    const quat::Vec3<double> v(1.0, -2.0, 0.5);
    EXPECT_LT((ekf::earthToBody(q, v) - quat::rotateEarthToBody(q, v)).norm(), 1e-12);
}

TEST(EkfJacobians, HomogeneousRotationJacobianOfTheBaselines) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        quat::Quat<double> q(u(rng), u(rng), u(rng), u(rng));
        q.normalize();
        const quat::Vec3<double> v(u(rng), u(rng), u(rng));
        const auto a = observe::rotateEarthToBodyJacobian(q, v);
        Eigen::Matrix<double, 3, 4> n;
        for (int i = 0; i < 4; ++i) {
            quat::Quat<double> qp = q, qm = q;
            qp[i] += 1e-6;
            qm[i] -= 1e-6;
            // R(q) from quaternion.hpp is homogeneous only on the unit sphere; differentiate the
            // polynomial form directly.
            auto rt = [&](const quat::Quat<double>& p) {
                const double w = p[0], x = p[1], y = p[2], z = p[3];
                quat::Mat3<double> r;
                r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
                return quat::Vec3<double>(r.transpose() * v);
            };
            n.col(i) = (rt(qp) - rt(qm)) / 2e-6;
        }
        EXPECT_LT((a - n).cwiseAbs().maxCoeff(), 1e-8);
    }
}

}  // namespace
