#include "calibration/ellipsoid_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace imu::calibration {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

bool isPositiveDefinite(const Matrix3d& m) {
    Eigen::LLT<Matrix3d> llt(m);
    return llt.info() == Eigen::Success && m.allFinite();
}

Matrix3d symmetricSqrt(const Matrix3d& m) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig(m);
    return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
           eig.eigenvectors().transpose();
}

// Full model: p = [W00 W11 W22 W01 W02 W12 b0 b1 b2], W unnormalised so that |W (m - b)| = 1.
struct FullModel {
    static constexpr int kParams = 9;
    using Params = Eigen::Matrix<double, kParams, 1>;

    static Matrix3d softIron(const Params& p) {
        Matrix3d w;
        w << p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2];
        return w;
    }
    static Params pack(const Matrix3d& w, const Vector3d& b) {
        Params p;
        p << w(0, 0), w(1, 1), w(2, 2), w(0, 1), w(0, 2), w(1, 2), b;
        return p;
    }
    static bool admissible(const Params& p) { return isPositiveDefinite(softIron(p)); }
    static double residual(const Params& p, const Vector3d& m) {
        return (softIron(p) * (m - p.tail<3>())).norm() - 1.0;
    }
    static double residualAndGradient(const Params& p, const Vector3d& m, Params& g) {
        const Matrix3d w = softIron(p);
        const Vector3d d = m - p.tail<3>();
        const Vector3d u = w * d;
        const double n = std::max(u.norm(), 1e-12);
        g[0] = u[0] * d[0] / n;
        g[1] = u[1] * d[1] / n;
        g[2] = u[2] * d[2] / n;
        g[3] = (u[0] * d[1] + u[1] * d[0]) / n;
        g[4] = (u[0] * d[2] + u[2] * d[0]) / n;
        g[5] = (u[1] * d[2] + u[2] * d[1]) / n;
        g.tail<3>() = -(w * u) / n;
        return n - 1.0;
    }
};

// Diagonal model: p = [w0 w1 w2 b0 b1 b2], |w * (m - b)| = 1.
struct DiagonalParamModel {
    static constexpr int kParams = 6;
    using Params = Eigen::Matrix<double, kParams, 1>;

    static bool admissible(const Params& p) {
        return p.allFinite() && p[0] > 0 && p[1] > 0 && p[2] > 0;
    }
    static double residual(const Params& p, const Vector3d& m) {
        return p.head<3>().cwiseProduct(m - p.tail<3>()).norm() - 1.0;
    }
    static double residualAndGradient(const Params& p, const Vector3d& m, Params& g) {
        const Vector3d w = p.head<3>();
        const Vector3d d = m - p.tail<3>();
        const Vector3d u = w.cwiseProduct(d);
        const double n = std::max(u.norm(), 1e-12);
        g.head<3>() = u.cwiseProduct(d) / n;
        g.tail<3>() = -w.cwiseProduct(u) / n;
        return n - 1.0;
    }
};

template <class Model>
double cost(const typename Model::Params& p, const std::vector<Vector3d>& data,
            const std::vector<bool>& use) {
    double c = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (!use[i]) continue;
        const double r = Model::residual(p, data[i]);
        c += r * r;
    }
    return c;
}

// Smallest over largest singular value of J^T J at p: near zero when the samples leave a
// direction of the parameters undetermined (all samples in one plane: a one-axis rotation).
template <class Model>
double conditioning(const typename Model::Params& p, const std::vector<Vector3d>& data,
                    const std::vector<bool>& use) {
    constexpr int N = Model::kParams;
    Eigen::Matrix<double, N, N> jtj = Eigen::Matrix<double, N, N>::Zero();
    typename Model::Params g;
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (!use[i]) continue;
        Model::residualAndGradient(p, data[i], g);
        jtj.noalias() += g * g.transpose();
    }
    // Scale the parameters alike (soft iron ~ 1/F, offsets ~ F) before judging.
    const typename Model::Params d = jtj.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    jtj = d.asDiagonal() * jtj * d.asDiagonal();
    Eigen::JacobiSVD<Eigen::Matrix<double, N, N>> svd(jtj);
    const auto sv = svd.singularValues();
    return sv[0] > 0 ? sv[N - 1] / sv[0] : 0.0;
}

struct LmOutcome {
    bool converged = false;
    int iterations = 0;
};

template <class Model>
LmOutcome levenbergMarquardt(typename Model::Params& p, const std::vector<Vector3d>& data,
                             const std::vector<bool>& use, const EllipsoidFitSettings& settings) {
    constexpr int N = Model::kParams;
    using Params = typename Model::Params;
    using Normal = Eigen::Matrix<double, N, N>;
    LmOutcome out;
    double lambda = 1e-3;
    double current = cost<Model>(p, data, use);
    for (int it = 0; it < settings.maxIterations; ++it) {
        out.iterations = it + 1;
        Normal jtj = Normal::Zero();
        Params jtr = Params::Zero();
        Params g;
        for (std::size_t i = 0; i < data.size(); ++i) {
            if (!use[i]) continue;
            const double r = Model::residualAndGradient(p, data[i], g);
            jtj.noalias() += g * g.transpose();
            jtr.noalias() += g * r;
        }
        bool improved = false;
        Params step = Params::Zero();
        double next = current;
        while (lambda < 1e12) {
            Normal a = jtj;
            a.diagonal() += lambda * jtj.diagonal() + Params::Constant(1e-15);
            step = a.ldlt().solve(-jtr);
            const Params candidate = p + step;
            if (step.allFinite() && Model::admissible(candidate)) {
                next = cost<Model>(candidate, data, use);
                if (next <= current) {
                    p = candidate;
                    lambda = std::max(lambda / 10, 1e-12);
                    improved = true;
                    break;
                }
            }
            lambda *= 10;
        }
        if (!improved) {
            out.converged = true;  // no step lowers the cost: at the minimum
            return out;
        }
        const bool smallStep = step.norm() <= settings.stepTolerance * (1 + p.norm());
        const bool flatCost = current - next <= 1e-14 * std::max(current, 1e-300);
        current = next;
        if (smallStep || flatCost) {
            out.converged = true;
            return out;
        }
    }
    return out;
}

// Marks inliers by the residuals of p; returns how many.
template <class Model>
std::size_t selectInliers(const typename Model::Params& p, const std::vector<Vector3d>& data,
                          const std::vector<bool>& finite, const EllipsoidFitSettings& settings,
                          std::vector<bool>& use) {
    std::vector<double> r;
    r.reserve(data.size());
    for (std::size_t i = 0; i < data.size(); ++i)
        if (finite[i]) r.push_back(Model::residual(p, data[i]));
    const double med = median(r);
    for (double& v : r) v = std::abs(v - med);
    const double mad = 1.4826 * median(r);
    const double threshold = settings.outlierMadFactor * std::max(mad, settings.madFloorRelative);
    std::size_t count = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        use[i] = finite[i] && std::abs(Model::residual(p, data[i]) - med) <= threshold;
        count += use[i];
    }
    return count;
}

template <class Model>
FitDiagnostics robustFit(typename Model::Params& p, const std::vector<Vector3d>& data,
                         const EllipsoidFitSettings& settings) {
    FitDiagnostics diag;
    std::vector<bool> finite(data.size());
    for (std::size_t i = 0; i < data.size(); ++i) finite[i] = data[i].allFinite();
    std::vector<bool> use(data.size());
    std::size_t count = selectInliers<Model>(p, data, finite, settings, use);
    bool converged = false;
    for (int round = 0; round <= settings.maxOutlierRounds; ++round) {
        if (count < settings.minSamples) {
            diag.status = FitStatus::TooFewSamples;
            diag.message = "only " + std::to_string(count) + " usable samples, need " +
                           std::to_string(settings.minSamples);
            diag.inlier = use;
            return diag;
        }
        const LmOutcome lm = levenbergMarquardt<Model>(p, data, use, settings);
        diag.iterations += lm.iterations;
        diag.outlierRounds = round;
        converged = lm.converged;
        std::vector<bool> next(data.size());
        const std::size_t nextCount = selectInliers<Model>(p, data, finite, settings, next);
        if (next == use) break;
        use = std::move(next);
        count = nextCount;
    }
    diag.inlier = use;
    diag.inliers = count;
    diag.outliers = data.size() - count;
    double sum = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (!use[i]) continue;
        const double r = Model::residual(p, data[i]);
        sum += r * r;
    }
    diag.residualRmsRelative = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0;
    diag.conditioning = conditioning<Model>(p, data, use);
    if (!p.allFinite() || !Model::admissible(p)) {
        diag.status = FitStatus::Degenerate;
        diag.message = "the fit left the space of ellipsoids";
    } else if (diag.conditioning < settings.minConditioning) {
        diag.status = FitStatus::Degenerate;
        diag.message = "the samples do not determine an ellipsoid (they lie close to one plane)";
    } else if (!converged) {
        diag.status = FitStatus::NotConverged;
        diag.message = "Levenberg-Marquardt did not converge in " +
                       std::to_string(settings.maxIterations) + " iterations";
    } else {
        diag.status = FitStatus::Ok;
    }
    return diag;
}

// Algebraic quadric fit; W unnormalised (|W (m - b)| = 1).
bool algebraicUnnormalised(const std::vector<Vector3d>& raw, Matrix3d& w, Vector3d& b) {
    std::size_t n = 0;
    Vector3d mean = Vector3d::Zero();
    for (const auto& m : raw)
        if (m.allFinite()) {
            mean += m;
            ++n;
        }
    if (n < 10) return false;
    mean /= static_cast<double>(n);
    double spread = 0;
    for (const auto& m : raw)
        if (m.allFinite()) spread += (m - mean).squaredNorm();
    spread = std::sqrt(spread / static_cast<double>(n));
    if (!(spread > 0)) return false;

    using Row = Eigen::Matrix<double, 10, 1>;
    Eigen::Matrix<double, 10, 10> scatter = Eigen::Matrix<double, 10, 10>::Zero();
    for (const auto& m : raw) {
        if (!m.allFinite()) continue;
        const Vector3d x = (m - mean) / spread;
        Row row;
        row << x[0] * x[0], x[1] * x[1], x[2] * x[2], 2 * x[0] * x[1], 2 * x[0] * x[2],
            2 * x[1] * x[2], 2 * x[0], 2 * x[1], 2 * x[2], 1;
        scatter.noalias() += row * row.transpose();
    }
    // The scatter matrix is symmetric positive semi-definite: its right singular vector of the
    // smallest singular value is the least-squares quadric. (JacobiSVD: exact on 10x10, and it
    // avoids a GCC 12 false maybe-uninitialized in Eigen's tridiagonal solver.)
    Eigen::JacobiSVD<Eigen::Matrix<double, 10, 10>> svd(scatter, Eigen::ComputeFullV);
    const Row v = svd.matrixV().col(9);
    if (!v.allFinite()) return false;
    Matrix3d q;
    q << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    const Vector3d lin(v[6], v[7], v[8]);
    Eigen::FullPivLU<Matrix3d> lu(q);
    if (!lu.isInvertible()) return false;
    const Vector3d center = -lu.solve(lin);
    const double k = center.dot(q * center) - v[9];
    if (!(std::abs(k) > 0)) return false;
    const Matrix3d shape = q / k;
    if (!isPositiveDefinite(shape)) return false;
    w = symmetricSqrt(shape) / spread;
    b = mean + spread * center;
    return w.allFinite() && b.allFinite();
}

// Per-axis min/max start: centre and half-ranges.
void minMaxStart(const std::vector<Vector3d>& raw, Vector3d& halfRange, Vector3d& center) {
    Vector3d lo = Vector3d::Constant(INFINITY), hi = Vector3d::Constant(-INFINITY);
    for (const auto& m : raw) {
        if (!m.allFinite()) continue;
        lo = lo.cwiseMin(m);
        hi = hi.cwiseMax(m);
    }
    center = (hi + lo) / 2;
    halfRange = ((hi - lo) / 2).cwiseMax(1e-9);
}

EllipsoidModel normalise(const Matrix3d& w, const Vector3d& b) {
    EllipsoidModel m;
    const double s = std::cbrt(w.determinant());
    m.softIron = w / s;
    m.offset = b;
    m.fieldStrength = 1.0 / s;
    return m;
}

}  // namespace

const char* toString(FitStatus status) {
    switch (status) {
        case FitStatus::Ok:
            return "ok";
        case FitStatus::TooFewSamples:
            return "too few samples";
        case FitStatus::Degenerate:
            return "degenerate";
        case FitStatus::NotConverged:
            return "not converged";
    }
    return "?";
}

EllipsoidModel asEllipsoid(const ScaleBias& sb, double fieldStrength) {
    EllipsoidModel m;
    m.softIron = sb.scale.asDiagonal();
    m.offset = -sb.offset.cwiseQuotient(sb.scale);
    m.fieldStrength = fieldStrength;
    return m;
}

bool algebraicEllipsoidFit(const std::vector<Vector3d>& raw, EllipsoidModel& model) {
    Matrix3d w;
    Vector3d b;
    if (!algebraicUnnormalised(raw, w, b)) return false;
    model = normalise(w, b);
    return true;
}

EllipsoidFitResult fitEllipsoid(const std::vector<Vector3d>& raw,
                                const EllipsoidFitSettings& settings) {
    EllipsoidFitResult result;
    Matrix3d w;
    Vector3d b;
    if (!algebraicUnnormalised(raw, w, b)) {
        // Not an ellipsoid algebraically (sparse or partial data): start from min/max instead.
        Vector3d half;
        minMaxStart(raw, half, b);
        w = half.cwiseInverse().asDiagonal();
    }
    FullModel::Params p = FullModel::pack(w, b);
    result.diagnostics = robustFit<FullModel>(p, raw, settings);
    if (FullModel::admissible(p)) result.model = normalise(FullModel::softIron(p), p.tail<3>());
    result.diagnostics.residualRmsMicroTesla =
        result.diagnostics.residualRmsRelative * result.model.fieldStrength;
    return result;
}

DiagonalFitResult fitDiagonal(const std::vector<Vector3d>& raw,
                              const EllipsoidFitSettings& settings, const EllipsoidModel* start) {
    DiagonalFitResult result;
    DiagonalParamModel::Params p;
    if (start != nullptr && start->fieldStrength > 0) {
        p << start->softIron.diagonal() / start->fieldStrength, start->offset;
    } else {
        Vector3d half, center;
        minMaxStart(raw, half, center);
        p << half.cwiseInverse(), center;
    }
    result.diagnostics = robustFit<DiagonalParamModel>(p, raw, settings);
    if (DiagonalParamModel::admissible(p)) {
        const Vector3d w = p.head<3>();
        const double s = std::cbrt(w.prod());
        result.model.scale = w / s;
        result.model.offset = -result.model.scale.cwiseProduct(p.tail<3>());
        result.fieldStrength = 1.0 / s;
    }
    result.diagnostics.residualRmsMicroTesla =
        result.diagnostics.residualRmsRelative * result.fieldStrength;
    return result;
}

}  // namespace imu::calibration
