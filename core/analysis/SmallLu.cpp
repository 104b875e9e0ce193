// The 16 × 16 LU of the harmonic balance (SmallLu.hpp). Plain loops over whole columns and
// blocks of four rows, so that the compiler vectorizes them: two SSE2 lanes, or four AVX2 lanes
// with fused multiply-adds where the processor has them (numerics/HwClones.hpp).
#include "analysis/SmallLu.hpp"
#include "numerics/HwClones.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isolab::detail {

namespace {
constexpr int kN = SmallLu::kN;
static_assert(kN % 4 == 0);
} // namespace

/// In place: A (column-major) becomes L\U, inv[k] = 1 / U(k, k), piv[k] the row swapped with
/// row k at step k.
ISOLAB_HW_CLONES void smallLuFactor(double* __restrict A, double* __restrict inv,
                                    int* __restrict piv) {
    for (int k = 0; k < kN; ++k) {
        double* ck = A + k * kN;
        int p = k;
        double best = std::abs(ck[k]); // in a register: re-reading ck[p] serializes the search
        for (int i = k + 1; i < kN; ++i) {
            const double v = std::abs(ck[i]);
            if (v > best) {
                best = v;
                p = i;
            }
        }
        piv[k] = p;
        if (p != k)
            for (int j = 0; j < kN; ++j)
                std::swap(A[j * kN + k], A[j * kN + p]);
        // A zero pivot: as Eigen, the column is left as it is (solve then gives inf or NaN).
        const double d = 1 / ck[k];
        inv[k] = d;
        if (ck[k] != 0)
            for (int i = k + 1; i < kN; ++i)
                ck[i] *= d;
        // Rank-1 update of the trailing block, column by column: the rows up to the next
        // multiple of four one by one, then blocks of four.
        const int i0 = k + 1, iv = std::min(kN, (i0 + 3) & ~3);
        for (int j = k + 1; j < kN; ++j) {
            double* cj = A + j * kN;
            const double m = cj[k];
            for (int i = i0; i < iv; ++i)
                cj[i] -= ck[i] * m;
            for (int i = iv; i < kN; i += 4)
                for (int l = 0; l < 4; ++l)
                    cj[i + l] -= ck[i + l] * m;
        }
    }
}

/// v = A⁻¹ v with the factorization above.
ISOLAB_HW_CLONES void smallLuSolve(const double* __restrict A, const double* __restrict inv,
                                   const int* __restrict piv, double* __restrict v) {
    for (int k = 0; k < kN; ++k)
        std::swap(v[k], v[piv[k]]);
    // y[from, to) −= c[from, to) · m, the head one by one up to a multiple of four.
    auto axpy = [](double* __restrict y, const double* __restrict c, double m, int from, int to) {
        const int iv = std::min(to, (from + 3) & ~3);
        int i = from;
        for (; i < iv; ++i)
            y[i] -= c[i] * m;
        for (; i + 4 <= to; i += 4)
            for (int l = 0; l < 4; ++l)
                y[i + l] -= c[i + l] * m;
        for (; i < to; ++i)
            y[i] -= c[i] * m;
    };
    for (int k = 0; k + 1 < kN; ++k) // L (unit diagonal)
        axpy(v, A + k * kN, v[k], k + 1, kN);
    for (int k = kN - 1; k >= 0; --k) { // U
        v[k] *= inv[k];
        axpy(v, A + k * kN, v[k], 0, k);
    }
}

LogDet logDet(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
    LogDet d{static_cast<double>(lu.permutationP().determinant()), 0};
    const Eigen::MatrixXd& U = lu.matrixLU();
    // One log for the whole product: its mantissa and binary exponent kept apart (frexp), so
    // no overflow at any H (a log per pivot was 3 % of a branch).
    double mantissa = 1;
    long exponent = 0;
    for (Eigen::Index i = 0; i < U.rows(); ++i) {
        d.sign = U(i, i) < 0 ? -d.sign : d.sign;
        int e = 0;
        mantissa = std::frexp(mantissa * std::abs(U(i, i)), &e);
        exponent += e;
    }
    d.logAbs = std::log(mantissa) + static_cast<double>(exponent) * std::numbers::ln2;
    return d;
}

void SmallLu::compute(const Eigen::MatrixXd& a) {
    m_fixed = a.rows() == kN && a.cols() == kN;
    if (!m_fixed) {
        m_lu.compute(a);
        return;
    }
    std::copy(a.data(), a.data() + kN * kN, m_a.data());
    smallLuFactor(m_a.data(), m_inv.data(), m_piv.data());
}

void SmallLu::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    if (!m_fixed) {
        x = m_lu.solve(b);
        return;
    }
    // On a local array: the compiler then knows the stores do not touch A.
    alignas(32) std::array<double, kN> v;
    std::copy(b.data(), b.data() + kN, v.begin());
    smallLuSolve(m_a.data(), m_inv.data(), m_piv.data(), v.data());
    x.resize(kN);
    std::copy(v.begin(), v.end(), x.data());
}

LogDet SmallLu::logDet() const {
    if (!m_fixed)
        return isolab::detail::logDet(m_lu);
    LogDet d{1, 0};
    double mantissa = 1;
    long exponent = 0;
    for (int k = 0; k < kN; ++k) {
        const double u = m_a[static_cast<std::size_t>(k * kN + k)];
        d.sign = (u < 0) != (m_piv[static_cast<std::size_t>(k)] != k) ? -d.sign : d.sign;
        int e = 0;
        mantissa = std::frexp(mantissa * std::abs(u), &e);
        exponent += e;
    }
    d.logAbs = std::log(mantissa) + static_cast<double>(exponent) * std::numbers::ln2;
    return d;
}

} // namespace isolab::detail
