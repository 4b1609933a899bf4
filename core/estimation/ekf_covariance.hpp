#pragma once
// The EKF's covariance arithmetic, written for its structure (tested against the dense
// matrix forms in tests/estimation/test_ekf_structured.cpp):
// - P is symmetric: every function computes the lower triangle and mirrors it, so P stays
//   exactly symmetric and no symmetrisation is needed;
// - the transition Phi = [[A B 0], [0 I 0], [0 0 I]] changes only the quaternion rows and
//   columns;
// - a scalar measurement with gain k = P h / s updates P by the symmetric rank-1 term
//   (P h)(P h)^T / s, which equals the Joseph form for that gain.
// Plain loops over the fixed-size matrix: no heap, no exceptions, no temporaries the size of P.
#include <cstdint>
#include <type_traits>

#include "estimation/ekf_jacobians.hpp"

namespace imu::ekf {

// P(q, q) = M's lower triangle, mirrored (M computed in full, symmetric up to rounding).
template <typename T>
void setQuaternionBlock(StateMatrix<T>& P, const Mat4<T>& M) {
    P.template topLeftCorner<4, 4>() = M;
    P(0, 1) = M(1, 0);
    P(0, 2) = M(2, 0);
    P(0, 3) = M(3, 0);
    P(1, 2) = M(2, 1);
    P(1, 3) = M(3, 1);
    P(2, 3) = M(3, 2);
}

// P = Phi P Phi^T with Phi = [[A B 0], [0 I 0], [0 0 I]] (A = dq/dq 4x4, B = dq/dw 4x3).
template <typename T>
void propagateCovariance(StateMatrix<T>& P, const Mat4<T>& A, const Mat43<T>& B) {
    // R = (Phi P) quaternion rows = A P(q, :) + B P(w, :), a column of P at a time. Plain loops
    // over contiguous columns: they vectorise on the host, and stay small on the Cortex-M3
    // (Eigen's unrolled products cost 800 B of its flash).
    Eigen::Matrix<T, 4, kStateSize> R;
    for (int j = 0; j < kStateSize; ++j) {
        T r[4];
        for (int i = 0; i < 4; ++i) r[i] = A(i, 0) * P(0, j);
        for (int k = 1; k < 4; ++k)
            for (int i = 0; i < 4; ++i) r[i] += A(i, k) * P(k, j);
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 4; ++i) r[i] += B(i, k) * P(kW + k, j);
        for (int i = 0; i < 4; ++i) R(i, j) = r[i];
    }
    // Rate and bias columns of the quaternion rows: R as it is (Phi^T leaves them alone).
    P.template topRightCorner<4, kStateSize - 4>() = R.template rightCols<kStateSize - 4>();
    P.template bottomLeftCorner<kStateSize - 4, 4>() =
        R.template rightCols<kStateSize - 4>().transpose();
    // Quaternion block: column k = R(:, q) A(k, :)^T + R(:, w) B(k, :)^T.
    Mat4<T> M;
    for (int k = 0; k < 4; ++k) {
        T m[4];
        for (int i = 0; i < 4; ++i) m[i] = R(i, 0) * A(k, 0);
        for (int l = 1; l < 4; ++l)
            for (int i = 0; i < 4; ++i) m[i] += R(i, l) * A(k, l);
        for (int l = 0; l < 3; ++l)
            for (int i = 0; i < 4; ++i) m[i] += R(i, kW + l) * B(k, l);
        for (int i = 0; i < 4; ++i) M(i, k) = m[i];
    }
    setQuaternionBlock<T>(P, M);
}

// P(q, q) += scale * (I - u u^T): noise or uncertainty on the quaternion's tangent space.
template <typename T>
void addTangentNoise(StateMatrix<T>& P, const quat::Quat<T>& u, T scale) {
    P.template topLeftCorner<4, 4>() +=
        scale * (Mat4<T>::Identity() - u.lazyProduct(u.transpose()));
}

// P(q, q) += scale * g g^T.
template <typename T>
void addQuaternionRankOne(StateMatrix<T>& P, const Eigen::Matrix<T, 4, 1>& g, T scale) {
    P.template topLeftCorner<4, 4>() += scale * g.lazyProduct(g.transpose());
}

// P h for a measurement row h that is non-zero on the quaternion only.
template <typename T>
StateVector<T> covarianceTimesQuaternionRow(const StateMatrix<T>& P,
                                            const Eigen::Matrix<T, 4, 1>& h) {
    return P.template leftCols<4>().lazyProduct(h);
}

// P -= (a d^T + d a^T) * scale for a vector d that is non-zero on the quaternion only.
template <typename T>
void subtractQuaternionRowsRankTwo(StateMatrix<T>& P, const StateVector<T>& a,
                                   const Eigen::Matrix<T, 4, 1>& d, T scale) {
    for (int j = 0; j < kStateSize; ++j)
        for (int i = 0; i < 4; ++i) {
            const T t = a[j] * d[i] * scale;
            P(i, j) -= t;
            P(j, i) -= t;
        }
}

// Scalar measurements applied one after the other (each seeing the covariance the previous
// ones left), with one pass over P at the end. Measurement l with row h_l needs
// P_{l-1} h_l = P h_l - sum_{m<l} k_m (p_m . h_l), where p_m = P_{m-1} h_m and k_m = p_m / s_m,
// so only the rows' products with the earlier p_m are needed; the final
// P -= sum_m k_m p_m^T equals the sequence of rank-1 updates.
template <typename T, int N>
class ScalarUpdateSequence {
  public:
    // ph = P h (P as before the sequence), hDot(v) = h . v, r the noise variance, innovation
    // relinearised by the caller. Returns false (nothing changed) when the sequence is full.
    template <typename HDot>
    bool add(StateVector<T>& x, StateVector<T> ph, HDot hDot, T r, T innovation) {
        if (count_ == N) return false;
        for (int m = 0; m < count_; ++m) ph -= p_.col(m) * (hDot(p_.col(m)) * inv_[m]);
        add(x, ph, hDot(ph) + r, innovation);
        return true;
    }

    // A measurement whose P_{l-1} h (ph) and s are known (the first one, or the only one).
    void add(StateVector<T>& x, const StateVector<T>& ph, T s, T innovation) {
        const T inv = T(1) / s;
        p_.col(count_) = ph;
        x += ph * (inv * innovation);
        inv_[count_] = inv;
        ++count_;
    }

    // P -= sum_m k_m p_m^T (lower triangle, mirrored). Unused slots are zero. Plain loops:
    // unrolling this per column costs about 6 KB of flash on the Cortex-M3.
    void apply(StateMatrix<T>& P) const {
        T k[N][kStateSize];
        for (int m = 0; m < N; ++m)
            for (int i = 0; i < kStateSize; ++i) k[m][i] = p_(i, m) * inv_[m];
        for (int j = 0; j < kStateSize; ++j) {
            T pj[N];
            for (int m = 0; m < N; ++m) pj[m] = p_(j, m);
            for (int i = j; i < kStateSize; ++i) {
                T v = P(i, j);
                for (int m = 0; m < N; ++m) v -= k[m][i] * pj[m];
                P(i, j) = v;
                P(j, i) = v;
            }
        }
    }

  private:
    Eigen::Matrix<T, kStateSize, N> p_{Eigen::Matrix<T, kStateSize, N>::Zero()};
    Eigen::Matrix<T, N, 1> inv_{Eigen::Matrix<T, N, 1>::Zero()};
    int count_{0};
};

// P = J P J^T with J = (I - u u^T) / n on the quaternion block (d(q/|q|)/dq at |q| = n,
// inv = 1 / n).
template <typename T>
void projectNormalisation(StateMatrix<T>& P, const quat::Quat<T>& u, T inv) {
    constexpr int kOther = kStateSize - 4;
    // Rate and bias columns: J P(q, j).
    const Eigen::Matrix<T, 1, kOther> c =
        u.transpose().lazyProduct(P.template topRightCorner<4, kOther>());
    const Eigen::Matrix<T, 4, kOther> rows =
        (P.template topRightCorner<4, kOther>() - u.lazyProduct(c)) * inv;
    P.template topRightCorner<4, kOther>() = rows;
    P.template bottomLeftCorner<kOther, 4>() = rows.transpose();
    // Quaternion block: (Pqq - u v^T - w u^T) / n^2 with v = Pqq u, w = v - (u^T v) u.
    const Eigen::Matrix<T, 4, 1> v = P.template topLeftCorner<4, 4>().lazyProduct(u);
    const Eigen::Matrix<T, 4, 1> w = v - u.dot(v) * u;
    setQuaternionBlock<T>(P, (P.template topLeftCorner<4, 4>() - u.lazyProduct(v.transpose()) -
                              w.lazyProduct(u.transpose())) *
                                 (inv * inv));
}

// y^T S^-1 y for a symmetric positive definite 3x3 S (its lower triangle), by S = L D L^T:
// no inverse. A singular or indefinite S gives inf or NaN, as the inverse would.
template <typename T>
T mahalanobisSquared(const Eigen::Matrix<T, 3, 3>& S, const Eigen::Matrix<T, 3, 1>& y) {
    const T d0 = S(0, 0);
    const T l10 = S(1, 0) / d0, l20 = S(2, 0) / d0;
    const T d1 = S(1, 1) - l10 * S(1, 0);
    const T l21 = (S(2, 1) - l20 * S(1, 0)) / d1;
    const T d2 = S(2, 2) - l20 * S(2, 0) - l21 * l21 * d1;
    const T z0 = y[0], z1 = y[1] - l10 * z0, z2 = y[2] - l20 * z0 - l21 * z1;
    return z0 * z0 / d0 + z1 * z1 / d1 + z2 * z2 / d2;
}

// x and P finite: v * 0 is 0 for every finite v and NaN for inf or NaN, so the sum is 0
// exactly when all are finite (no overflow possible; vectorised, unlike isfinite per element).
template <typename T>
bool stateFinite(const StateVector<T>& x, const StateMatrix<T>& P) {
    return (x.array() * T(0)).sum() + (P.array() * T(0)).sum() == T(0);
}

}  // namespace imu::ekf
