// The EKF's structured covariance arithmetic (ekf_covariance.hpp: one triangle, block-sparse
// transition, sparse measurement rows, sequential scalar updates) against a plain dense
// reference of the same filter kept here: Phi P Phi^T + Q with the dense 10x10 Phi, batch
// updates K = P H^T (H P H^T + R)^-1 with the Joseph form, and the normalisation projection
// J P J^T as 10x10 products, once per cycle. Same filter to rounding on random states and
// samples.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <random>

#include "estimation/ekf.hpp"

namespace {

using namespace imu;
using StateVector = ekf::StateVector<double>;
using StateMatrix = ekf::StateMatrix<double>;
using Vec3 = quat::Vec3<double>;
using Quat = quat::Quat<double>;

// Parameters that leave only the model's arithmetic: no accelerometer pre-filter, no rest
// updates, no recoveries, no field checks, no hard gate, no plausibility checks. The
// de-weighting and the soft innovation
// thresholds stay (the reference does them too).
EkfParams<double> referenceParams() {
    EkfParams<double> p;
    p.accelTimeConstant = 0;
    p.restTimeS = 0;
    p.accelRecoveryVelocity = 0;
    p.innovationGate = 0;
    p.gyroJumpLimit = 0;
    p.accelJumpLimit = 0;
    p.initCheckSamples = 0;
    p.magRecoveryS = 0;
    p.magNormTolerance = 10;
    p.magDipTolerance = 10;
    return p;
}

struct DenseFilter {
    EkfParams<double> p;
    StateVector x;
    StateMatrix P;
    Vec3 magRef;

    void normalise() {
        const Quat q = x.segment<4>(0);
        const double n = q.norm();
        const Quat u = q / n;
        StateMatrix J = StateMatrix::Identity();
        J.block<4, 4>(0, 0) = (Eigen::Matrix4d::Identity() - u * u.transpose()) / n;
        x.segment<4>(0) = u;
        P = J * P * J.transpose();
    }

    template <int M>
    void update(const Eigen::Matrix<double, M, ekf::kStateSize>& H,
                const Eigen::Matrix<double, M, 1>& y, double r) {
        const Eigen::Matrix<double, M, M> R = r * Eigen::Matrix<double, M, M>::Identity();
        const Eigen::Matrix<double, M, M> S = H * P * H.transpose() + R;
        const Eigen::Matrix<double, ekf::kStateSize, M> K = P * H.transpose() * S.inverse();
        x += K * y;
        const StateMatrix IKH = StateMatrix::Identity() - K * H;
        P = IKH * P * IKH.transpose() + K * R * K.transpose();
    }

    // The scalar update with the gain's tilt part scaled by `coupling`
    // (EkfParams::magTiltCoupling), Joseph form for that gain.
    void headingUpdate(const Eigen::Matrix<double, 1, ekf::kStateSize>& H, double y, double r,
                       double coupling) {
        const double s = (H * P * H.transpose())(0, 0) + r;
        StateVector K = P * H.transpose() / s;
        const Quat u = x.segment<4>(0).normalized();
        const Quat v(-u[3], -u[2], u[1], u[0]);  // the vertical turn
        const Eigen::Matrix4d heading = v * v.transpose() + u * u.transpose();
        const Eigen::Matrix4d tilt = Eigen::Matrix4d::Identity() - heading;
        K.segment<4>(0) = heading * K.segment<4>(0) + coupling * tilt * K.segment<4>(0);
        x += K * y;
        const StateMatrix IKH = StateMatrix::Identity() - K * H;
        P = IKH * P * IKH.transpose() + K * r * K.transpose();
    }

    void step(double dt, const Vec3& gyro, const Vec3& accel, const Vec3& mag,
              bool accelValid = true) {
        // The rate's and bias's random walks, then the gyro (z = w + b), then the attitude
        // turned by the updated rate (Ekf::cycle: the reading is the rate over the interval).
        StateMatrix Q = StateMatrix::Zero();
        Q.block<3, 3>(4, 4).diagonal().setConstant(p.rateRandomWalk * p.rateRandomWalk * dt);
        Q.block<3, 3>(7, 7).diagonal().setConstant(p.biasRandomWalk * p.biasRandomWalk * dt);
        P += Q;
        update<3>(ekf::gyroJacobian<double>(), Vec3(gyro - ekf::gyroModel(x)),
                  p.gyroNoise * p.gyroNoise);
        const StateMatrix phi = ekf::transitionMatrix(x, dt);
        x = ekf::processModel(x, dt);
        const Quat qn = x.segment<4>(0);
        P = phi * P * phi.transpose();
        P.block<4, 4>(0, 0) += p.attitudeRandomWalk * p.attitudeRandomWalk * dt / 4 *
                               (Eigen::Matrix4d::Identity() - qn * qn.transpose());

        // Accelerometer, de-weighted by | |a| - g | and by the soft innovation threshold.
        if (accelValid) accelUpdate(accel);

        // Magnetometer as heading: the horizontal field direction against the reference's.
        const Quat q = x.segment<4>(0);
        const Vec3 m = quat::rotateBodyToEarth(q, mag);
        const double horizontal = std::hypot(m[0], m[1]);
        double ym = std::atan2(magRef[1], magRef[0]) - std::atan2(m[1], m[0]);
        ym = std::remainder(ym, 2 * M_PI);
        double rm = p.magNoise * p.magNoise / (horizontal * horizontal);
        Eigen::Matrix<double, 1, ekf::kStateSize> Hm = Eigen::Matrix<double, 1, 10>::Zero();
        Hm.block<1, 4>(0, 0) << -2 * q[3], -2 * q[2], 2 * q[1], 2 * q[0];
        const double s = (Hm * P * Hm.transpose())(0, 0) + rm;
        const double soft = p.magInnovationThreshold / 3;
        if (ym * ym / s > soft) rm /= soft * s / (ym * ym);
        headingUpdate(Hm, ym, rm, accelValid ? 1.0 : p.magTiltCoupling);
        normalise();  // once per cycle, after every sensor
    }

    void accelUpdate(const Vec3& accel) {
        const double e = std::abs(accel.norm() - p.gravity) / p.accelDeweightScale;
        double r = p.accelNoise * p.accelNoise * (1 + e * e);
        const Vec3 ref(0, 0, -p.gravity);
        const Eigen::Matrix<double, 3, ekf::kStateSize> Ha = ekf::vectorJacobian(x, ref);
        const Vec3 ya = accel - ekf::accelModel(x, p.gravity);
        const Eigen::Matrix3d S = Ha * P * Ha.transpose() + r * Eigen::Matrix3d::Identity();
        const double d2 = ya.dot(S.inverse() * ya);
        if (d2 > p.accelInnovationThreshold) r *= d2 / p.accelInnovationThreshold;
        update<3>(Ha, ya, r);
    }
};

struct Case {
    StateVector x;
    StateMatrix P;
    Vec3 gyro, accel, mag;
};

Case randomCase(std::mt19937& rng, const Vec3& magRef) {
    std::normal_distribution<double> n01(0, 1);
    auto vec3 = [&](double sigma) {
        return Vec3(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng));
    };
    Case c;
    const Quat q = Quat(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
    c.x << q, vec3(1.0), vec3(0.02);
    // A random covariance at the filter's scales (attitude ~0.05, rate ~0.5, bias ~0.02).
    const Eigen::Matrix<double, 10, 1> scale =
        (Eigen::Matrix<double, 10, 1>() << 0.05, 0.05, 0.05, 0.05, 0.5, 0.5, 0.5, 0.02, 0.02, 0.02)
            .finished();
    StateMatrix A;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) A(i, j) = n01(rng);
    const StateMatrix L = scale.asDiagonal() * A / std::sqrt(10.0);
    c.P = L * L.transpose();
    // Samples from an attitude a little off the state's (innovations of the usual size).
    const Quat qTrue = quat::multiply(q, quat::fromRotationVector<double>(vec3(0.01)));
    const Vec3 w = c.x.segment<3>(4) + vec3(0.05);
    c.gyro = w + c.x.segment<3>(7) + vec3(0.003);
    c.accel = quat::rotateEarthToBody(qTrue, Vec3(0, 0, -kGravity<double>)) + vec3(0.1);
    c.mag = quat::rotateEarthToBody(qTrue, magRef) + vec3(0.3);
    return c;
}

Ekf<double> filterAt(const Case& c, const Vec3& magRef, double t0) {
    Ekf<double> ekf(referenceParams());
    ekf.setMagneticReference(magRef);
    EkfState<double> s = ekf.state();
    s.x = c.x;
    s.P = c.P;
    s.initialised = true;
    s.hasTime = true;
    s.lastTime = t0;
    ekf.setState(s);
    return ekf;
}

ImuSample<double> sampleAt(double t, const Case& c) {
    ImuSample<double> s;
    s.t = t;
    s.gyro = c.gyro;
    s.accel = c.accel;
    s.mag = c.mag;
    return s;
}

struct Worst {
    double x = 0, P = 0;  // largest state difference; largest P difference relative to |P|
};

// One step of both filters from 300 random states (every third at 286 Hz), all sensors used
// but the accelerometer when accelValid is false.
Worst oneStepOnRandomStates(unsigned seed, bool accelValid) {
    const Vec3 magRef(38.77, -1.18, 24.15);
    std::mt19937 rng(seed);
    Worst w;
    for (int trial = 0; trial < 300; ++trial) {
        const Case c = randomCase(rng, magRef);
        const double dt = trial % 3 == 0 ? 0.0035 : 0.01;  // 286 Hz and 100 Hz
        Ekf<double> ekf = filterAt(c, magRef, 1.0);
        ImuSample<double> s = sampleAt(1.0 + dt, c);
        s.accelValid = accelValid;
        ekf.step(s);
        EXPECT_EQ(ekf.status().gyro, SensorVerdict::Used);
        EXPECT_EQ(ekf.status().accel, accelValid ? SensorVerdict::Used : SensorVerdict::NotPresent);
        EXPECT_EQ(ekf.status().mag, SensorVerdict::Used);

        DenseFilter ref{referenceParams(), c.x, c.P, magRef};
        ref.step(dt, c.gyro, c.accel, c.mag, accelValid);
        w.x = std::max(w.x, (ekf.state().x - ref.x).cwiseAbs().maxCoeff());
        w.P = std::max(w.P,
                       (ekf.state().P - ref.P).cwiseAbs().maxCoeff() / ref.P.cwiseAbs().maxCoeff());
        // The structured P is exactly symmetric (one triangle, mirrored).
        EXPECT_EQ(ekf.state().P, ekf.state().P.transpose());
    }
    return w;
}

TEST(EkfStructured, OneStepEqualsDenseReferenceOnRandomStates) {
    const Worst w = oneStepOnRandomStates(12, true);
    std::printf("structured vs dense step: state %.2e, covariance %.2e (relative)\n", w.x, w.P);
    // The README: within 3e-15 on the state, 2e-12 relative on P (rounding only).
    EXPECT_LT(w.x, 3e-15);
    EXPECT_LT(w.P, 2e-12);
}

// With the accelerometer out the heading update's gain loses its tilt part
// (EkfParams::magTiltCoupling) and P follows the Joseph form for that gain.
TEST(EkfStructured, StepWithTheAccelerometerOutEqualsDenseReference) {
    const Worst w = oneStepOnRandomStates(21, false);
    std::printf(
        "structured vs dense step, accelerometer out: state %.2e, covariance %.2e "
        "(relative)\n",
        w.x, w.P);
    EXPECT_LT(w.x, 3e-15);
    EXPECT_LT(w.P, 2e-12);
}

TEST(EkfStructured, TumblingRunEqualsDenseReference) {
    // 20 s at 100 Hz, one random state carried through both filters.
    const Vec3 magRef(38.77, -1.18, 24.15);
    std::mt19937 rng(5);
    Case c = randomCase(rng, magRef);
    Ekf<double> ekf = filterAt(c, magRef, 0.0);
    DenseFilter ref{referenceParams(), c.x, c.P, magRef};
    Quat truth = Quat(c.x.segment<4>(0));
    double worstX = 0, worstP = 0;
    for (int k = 1; k <= 2000; ++k) {
        const double t = 0.01 * k;
        const Vec3 w(0.8 * std::sin(0.7 * t), 0.6 * std::cos(0.5 * t), 0.5 * std::sin(0.3 * t));
        truth = quat::multiply(truth, quat::fromRotationVector<double>(w * 0.01));
        const Vec3 accel = quat::rotateEarthToBody(truth, Vec3(0, 0, -kGravity<double>)) +
                           Vec3::Constant(0.03 * std::sin(7.0 * k));
        const Vec3 mag =
            quat::rotateEarthToBody(truth, magRef) + Vec3::Constant(0.2 * std::cos(5.0 * k));
        const Vec3 gyro = w + Vec3(0.01, -0.02, 0.005);
        ImuSample<double> s;
        s.t = t;
        s.gyro = gyro;
        s.accel = accel;
        s.mag = mag;
        ekf.step(s);
        ref.step(0.01, gyro, accel, mag);
        worstX = std::max(worstX, (ekf.state().x - ref.x).cwiseAbs().maxCoeff());
        worstP = std::max(
            worstP, (ekf.state().P - ref.P).cwiseAbs().maxCoeff() / ref.P.cwiseAbs().maxCoeff());
    }
    std::printf("structured vs dense over 2000 steps: state %.2e, covariance %.2e (relative)\n",
                worstX, worstP);
    EXPECT_LT(worstX, 3e-15);
    EXPECT_LT(worstP, 2e-12);
}

}  // namespace
