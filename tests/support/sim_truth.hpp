#pragma once
// The simulator's distortions (imu-sitl --truth-out JSON) as the per-axis S/B the firmware holds:
// S = diag(W) of the determinant-1 true soft-iron inverse W, B = -S b (b the hard iron), and the
// field strength to express B errors in.
#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace imu::testing_support {

// The first `n` numbers after "key" in a JSON text.
inline std::vector<double> jsonNumbersAfter(const std::string& text, const std::string& key,
                                            int n) {
    std::vector<double> out;
    auto at = text.find("\"" + key + "\"");
    if (at == std::string::npos) return out;
    at += key.size() + 2;
    while (static_cast<int>(out.size()) < n && at < text.size()) {
        const char c = text[at];
        if (c == '-' || (c >= '0' && c <= '9')) {
            char* end = nullptr;
            out.push_back(std::strtod(text.c_str() + at, &end));
            at = static_cast<std::size_t>(end - text.c_str());
        } else {
            ++at;
        }
    }
    return out;
}

struct TrueScaleBias {
    Eigen::Vector3d scale, offset;  // uT
    double fieldUt = 0;
};

inline std::optional<TrueScaleBias> readTrueScaleBias(const std::string& truthPath) {
    std::ifstream file(truthPath);
    std::stringstream text;
    text << file.rdbuf();
    const auto b = jsonNumbersAfter(text.str(), "mag_hard_iron_ut", 3);
    const auto w = jsonNumbersAfter(text.str(), "mag_soft_iron_inverse", 9);
    const auto e = jsonNumbersAfter(text.str(), "earth_field_ned_ut", 3);
    if (b.size() != 3 || w.size() != 9 || e.size() != 3) return std::nullopt;
    const Eigen::Matrix3d winv =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(w.data());
    const double norm = std::cbrt(winv.determinant());
    TrueScaleBias t;
    for (int i = 0; i < 3; ++i) {
        t.scale[i] = winv(i, i) / norm;
        t.offset[i] = -t.scale[i] * b[static_cast<std::size_t>(i)];
    }
    t.fieldUt = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    return t;
}

}  // namespace imu::testing_support
