#pragma once
// Small synthetic IMU streams for the estimation tests: exact quaternion kinematics for a
// body rate given as a function of time, ideal sensors plus Gaussian noise and a constant bias.
#include <functional>
#include <random>
#include <vector>

#include "estimation/filter_runner.hpp"
#include "estimation/imu_sample.hpp"
#include "math/quaternion.hpp"

namespace imu::test {

struct SyntheticConfig {
    double rateHz = 100.0;
    double durationS = 60.0;
    quat::Quat<double> initial = quat::identity<double>();
    std::function<quat::Vec3<double>(double)> bodyRate = [](double) {
        return quat::Vec3<double>::Zero();
    };
    // Linear acceleration in the earth frame (NED), m/s^2.
    std::function<quat::Vec3<double>(double)> linearAccel = [](double) {
        return quat::Vec3<double>::Zero();
    };
    // Extra field in the earth frame (nearby iron), uT.
    std::function<quat::Vec3<double>(double)> magDisturbance = [](double) {
        return quat::Vec3<double>::Zero();
    };
    quat::Vec3<double> gyroBias = quat::Vec3<double>::Zero();                 // rad/s
    double gyroNoise = 0.0035;                                                // rad/s per sample
    double accelNoise = 0.02;                                                 // m/s^2
    double magNoise = 0.2;                                                    // uT
    quat::Vec3<double> earthField = quat::Vec3<double>(38.77, -1.18, 24.15);  // uT NED
    unsigned seed = 1;
};

struct SyntheticRun {
    std::vector<ImuSample<double>> samples;
    std::vector<estimation::AttitudeRecord> truth;
};

inline SyntheticRun makeSynthetic(const SyntheticConfig& c) {
    SyntheticRun run;
    std::mt19937 rng(c.seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    auto noise = [&](double sigma) {
        return quat::Vec3<double>(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng));
    };
    const double dt = 1.0 / c.rateHz;
    const long count = static_cast<long>(c.durationS * c.rateHz);
    quat::Quat<double> q = c.initial.normalized();
    for (long k = 0; k < count; ++k) {
        const double t = double(k) * dt;
        if (k > 0) {
            // Exact for a rate constant over the step (sampled at its middle).
            const quat::Vec3<double> wMid = c.bodyRate(t - dt / 2);
            q = quat::normalized(quat::multiply(q, quat::fromRotationVector<double>(wMid * dt)));
        }
        ImuSample<double> s;
        s.t = t;
        // The mean rate over the interval ending at t, as a real gyro reads it (simulator.cpp).
        s.gyro = c.bodyRate(k > 0 ? t - dt / 2 : t) + c.gyroBias + noise(c.gyroNoise);
        const quat::Vec3<double> specificForceNed =
            c.linearAccel(t) - quat::Vec3<double>(0, 0, kGravity<double>);
        s.accel = quat::rotateEarthToBody(q, specificForceNed) + noise(c.accelNoise);
        s.mag = quat::rotateEarthToBody<double>(q, c.earthField + c.magDisturbance(t)) +
                noise(c.magNoise);
        run.samples.push_back(s);
        run.truth.push_back({t, q});
    }
    return run;
}

template <typename T>
ImuSample<T> castSample(const ImuSample<double>& s) {
    ImuSample<T> o;
    o.t = T(s.t);
    o.gyro = s.gyro.cast<T>();
    o.accel = s.accel.cast<T>();
    o.mag = s.mag.cast<T>();
    o.gyroValid = s.gyroValid;
    o.accelValid = s.accelValid;
    o.magValid = s.magValid;
    return o;
}

}  // namespace imu::test
