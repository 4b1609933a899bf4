#pragma once
// The simulator's distortions (imu-sitl --truth-out JSON, read by core/sim/truth_json) as the
// per-axis S/B the firmware holds: S = diag(W) of the determinant-1 true soft-iron inverse W,
// B = -S b (b the hard iron), and the field strength to express B errors in.
#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <string>

#include "sim/truth_json.hpp"

namespace imu::testing_support {

struct TrueScaleBias {
    Eigen::Vector3d scale, offset;  // uT
    double fieldUt = 0;
};

inline std::optional<TrueScaleBias> readTrueScaleBias(const std::string& truthPath) {
    const auto truth = sim::readMagTruthFile(truthPath);
    if (!truth) return std::nullopt;
    const Eigen::Matrix3d winv = truth->softIronInverse;
    const double norm = std::cbrt(winv.determinant());
    TrueScaleBias t;
    for (int i = 0; i < 3; ++i) {
        t.scale[i] = winv(i, i) / norm;
        t.offset[i] = -t.scale[i] * truth->hardIronUt[i];
    }
    t.fieldUt = truth->earthFieldNedUt.norm();
    return t;
}

}  // namespace imu::testing_support
