#pragma once
/// @file SmallLu.hpp
/// The dense LU of the harmonic balance's Newton and Hill matrices (HbSystem.hpp; not public
/// API), and the determinant as sign × exp(log) that stability reads from it.

#include <Eigen/Dense>

#include <array>

namespace isolab::detail {

/// det(∂R/∂x) as sign × exp(logAbs) (any H without overflow).
struct LogDet {
    double sign = 0, logAbs = 0;
};

/// det of a factorized matrix.
LogDet logDet(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu);

/// Partial-pivoting LU of a square matrix. 16 × 16 (the augmented Newton system and the
/// antiperiodic Hill matrix of the default H = 7: the largest item of the profile after the
/// force) is factorized here in plain loops on a fixed array, which the compiler vectorizes for
/// the machine it runs on (SSE2, or AVX2 with FMA: SmallLu.cpp), one division per pivot; other
/// sizes go to Eigen. Same pivots as Eigen (largest in the column).
class SmallLu {
public:
    void compute(const Eigen::MatrixXd& a);
    /// x = A⁻¹ b (x is resized; inf or NaN when A is singular).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    /// det A.
    LogDet logDet() const;

    static constexpr int kN = 16;

private:
    bool m_fixed = false;
    alignas(32) std::array<double, kN * kN> m_a{}; ///< L\U, column-major
    std::array<double, kN> m_inv{};                ///< 1 / U(k, k)
    std::array<int, kN> m_piv{};                   ///< row swapped with row k at step k
    Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
};

} // namespace isolab::detail
