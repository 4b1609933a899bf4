#include "estimation/reference_frames.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace imu::estimation {

namespace {

using Vec3 = quat::Vec3<double>;
using Params = Eigen::Matrix<double, 5, 1>;  // M's rotation vector (body), W's about world x, y

// The vertical in body axes of a body-to-earth attitude.
Vec3 verticalInBody(const quat::Quat<double>& q) {
    return quat::rotateEarthToBody<double>(q, Vec3(0, 0, 1));
}

struct Frames {
    quat::Quat<double> w, m;
};

Frames perturbed(const Frames& f, const Params& p) {
    return {quat::normalized<double>(
                quat::multiply(quat::fromRotationVector<double>(Vec3(p[3], p[4], 0)), f.w)),
            quat::normalized<double>(
                quat::multiply(f.m, quat::fromRotationVector<double>(Vec3(p[0], p[1], p[2]))))};
}

// The corrected reference's vertical minus the estimate's, body axes.
Vec3 residual(const AttitudePair& pair, const Frames& f) {
    const quat::Quat<double> corrected = quat::multiply(quat::multiply(f.w, pair.truth), f.m);
    return verticalInBody(corrected) - verticalInBody(pair.estimate);
}

}  // namespace

ReferenceFrames fitReferenceFrames(const std::vector<AttitudePair>& pairs) {
    constexpr int kMaxIterations = 30;
    constexpr double kStep = 1e-7;        // rad, for the numerical Jacobian
    constexpr double kConverged = 1e-10;  // rad: a step this small ends the fit
    // A ridge towards no correction, far below any observable direction's weight: only what
    // the motion leaves unseen (all of M's yaw part for a board that never tilts) stays at zero.
    constexpr double kRidge = 1e-9;
    ReferenceFrames out;
    out.pairs = pairs.size();
    if (pairs.empty()) return out;
    Frames f{quat::identity<double>(), quat::identity<double>()};
    for (int it = 0; it < kMaxIterations; ++it) {
        Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Zero();
        Params jtr = Params::Zero();
        std::vector<Frames> probes;
        for (int k = 0; k < 5; ++k) probes.push_back(perturbed(f, Params::Unit(k) * kStep));
        for (const auto& pair : pairs) {
            const Vec3 r = residual(pair, f);
            Eigen::Matrix<double, 3, 5> j;
            for (int k = 0; k < 5; ++k) j.col(k) = (residual(pair, probes[k]) - r) / kStep;
            jtj += j.transpose() * j;
            jtr += j.transpose() * r;
        }
        jtj += kRidge * double(pairs.size()) * Eigen::Matrix<double, 5, 5>::Identity();
        const Params step = -jtj.ldlt().solve(jtr);
        if (!step.allFinite()) break;
        f = perturbed(f, step);
        out.iterations = it + 1;
        if (step.norm() < kConverged) break;
    }
    out.worldTilt = f.w;
    out.mounting = f.m;
    return out;
}

std::vector<AttitudeRecord> correctedReference(const std::vector<AttitudeRecord>& truth,
                                               const ReferenceFrames& frames) {
    std::vector<AttitudeRecord> out = truth;
    for (auto& r : out)
        r.q = quat::normalized<double>(
            quat::multiply(quat::multiply(frames.worldTilt, r.q), frames.mounting));
    return out;
}

}  // namespace imu::estimation
