#pragma once
// Known-truth magnetometer data for the calibration tests: raw = A h + b + noise, where h is the
// earth field seen in the body frame along a smooth path of directions or attitudes.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "calibration/ellipsoid_fit.hpp"
#include "estimation/imu_sample.hpp"
#include "math/euler.hpp"

namespace imu::calibration::testing {

struct Distortion {
    Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  // A, symmetric
    Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      // b, uT
    Eigen::Vector3d apply(const Eigen::Vector3d& h) const { return softIron * h + hardIron; }
    // The model that undoes it, normalised like the fits (det W = 1).
    EllipsoidModel truthModel(double fieldUt) const {
        EllipsoidModel m;
        const Eigen::Matrix3d w = softIron.inverse();
        const double s = std::cbrt(w.determinant());
        m.softIron = w / s;
        m.offset = hardIron;
        m.fieldStrength = fieldUt / s;
        return m;
    }
};

inline Distortion fullSoftIron() {
    Distortion d;
    d.softIron << 1.08, 0.06, -0.04, 0.06, 0.95, 0.05, -0.04, 0.05, 1.02;
    d.hardIron << 15.0, -10.0, 25.0;
    return d;
}

// Unit directions on a spiral from +z down to z = 1 - 2 * capFraction: the samples cover that
// share of the sphere's area, densely and with neighbouring samples close together.
inline std::vector<Eigen::Vector3d> spiralDirections(int n, double capFraction = 1.0,
                                                     double turns = 40) {
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) / n;
        const double z = 1 - 2 * capFraction * t;
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        const double lon = 2 * std::numbers::pi * turns * t;
        out.emplace_back(r * std::cos(lon), r * std::sin(lon), z);
    }
    return out;
}

inline std::vector<Eigen::Vector3d> distort(const std::vector<Eigen::Vector3d>& directions,
                                            double fieldUt, const Distortion& d, double noiseUt,
                                            unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseUt);
    std::vector<Eigen::Vector3d> out;
    for (const auto& u : directions) {
        const Eigen::Vector3d n(noise(rng), noise(rng), noise(rng));
        out.push_back(d.apply(fieldUt * u) + n);
    }
    return out;
}

// Replaces `fraction` of the samples with spikes (offsets of 0.5..3 F in random directions).
inline std::vector<bool> injectSpikes(std::vector<Eigen::Vector3d>& raw, double fraction,
                                      double fieldUt, unsigned seed = 11) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<bool> spike(raw.size(), false);
    for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
        if (uni(rng) >= fraction || spike[i - 1]) continue;  // isolated spikes
        const Eigen::Vector3d dir =
            Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
        raw[i] += dir * fieldUt * (0.5 + 2.5 * uni(rng));
        spike[i] = true;
    }
    return spike;
}

// A tumbling board (roll spins, pitch swings +-80 deg, yaw spins): attitudes and the matching
// accelerometer (static: specific force -g down) and field readings.
struct Tumble {
    std::vector<Eigen::Vector3d> mag;        // raw, uT
    std::vector<Eigen::Vector3d> accel;      // m/s^2
    std::vector<Eigen::Vector3d> fieldBody;  // true field in the body frame, uT
};

inline Eigen::Vector3d nedField(double fieldUt, double inclinationRad) {
    return fieldUt * Eigen::Vector3d(std::cos(inclinationRad), 0, std::sin(inclinationRad));
}

inline Tumble tumble(int n, double fieldUt, double inclinationRad, const Distortion& d,
                     double noiseUt, unsigned seed = 5) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseUt);
    Tumble out;
    const Eigen::Vector3d earth = nedField(fieldUt, inclinationRad);
    for (int i = 0; i < n; ++i) {
        const double t = 60.0 * i / n;  // a one-minute dance
        const double roll = 2 * std::numbers::pi * t / 7.3;
        const double pitch = 1.4 * std::sin(2 * std::numbers::pi * t / 11.0);
        const double yaw = 2 * std::numbers::pi * t / 17.0;
        const Eigen::Matrix3d r = quat::toRotationMatrix(quat::fromEuler(roll, pitch, yaw));
        const Eigen::Vector3d h = r.transpose() * earth;
        out.fieldBody.push_back(h);
        out.mag.push_back(d.apply(h) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
        out.accel.push_back(r.transpose() * Eigen::Vector3d(0, 0, -kGravity<double>));
    }
    return out;
}

}  // namespace imu::calibration::testing
