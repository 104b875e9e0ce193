#pragma once
/// @file HbTracer.hpp
/// The corrector of the harmonic-balance continuation (HbWalk.cpp; not public API): Newton on
/// the HB equations plus the arc-length condition, the unit tangent and det(∂R/∂x) from the
/// same factorization.

#include "analysis/HbSystem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isolab::detail {

constexpr int kMaxNewton = 12;
constexpr double kNewtonTol = 1e-8;   // last Newton step, relative to max(1, |x|∞)
constexpr double kNewtonFloor = 1e-6; // … or a step that no longer shrinks, below this
constexpr int kMaxUnchecked = 4;      // one-step corrections in a row, at most

/// One per thread (it keeps the last factorization and the system's samples).
class HbTracer {
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

public:
    explicit HbTracer(const HbSystem& sys)
        : m_sys(sys), m_N(sys.unknowns()), m_aug(m_N + 1, m_N + 1), m_rhs(m_N + 1),
          m_d(m_N + 1) {}

    /// Newton on R(y) = 0 with t·(y − y0) = s; `its` the iterations used. On success `tn`
    /// (if given) is the unit tangent there, oriented like t, from the last factorization.
    /// Converged when the step is below kNewtonTol: Newton converges quadratically, so the
    /// point after that step is accurate to about its square, and the last Jacobian (one step
    /// away) serves the tangent and the stability without another evaluation. Also converged
    /// when the steps stop shrinking below kNewtonFloor: the rounding floor of f = F(q) − F(q_op)
    /// where F holds large cancelling parts (LaCoste: spring and weight moments ≈ 5 N·m against
    /// a residual scale of 2.5e-6 N·m leave steps of ~1e-10 whatever the iterate). And converged
    /// after one step below kNewtonFloor when the quadratic constant measured at an earlier
    /// point puts the error left below kNewtonTol / 100: far from resonance the predictor
    /// lands within ~1e-7 and the second step only confirmed it (about half of all points;
    /// the last Jacobian then lies within kNewtonFloor, as HbSystem::hill requires).
    bool correct(Vec& y, const Vec& t, const Vec& y0, double s, int& its, Vec* tn = nullptr) {
        double last = std::numeric_limits<double>::infinity();
        for (its = 1; its <= kMaxNewton; ++its) {
            if (!m_sys.residual(y, m_r, m_aug.data(), m_N + 1))
                return false;
            m_aug.row(m_N) = t.transpose();
            m_lu.compute(m_aug);
            m_rhs.head(m_N) = -m_r;
            m_rhs[m_N] = -(t.dot(y - y0) - s);
            m_lu.solve(m_rhs, m_d);
            if (!m_d.allFinite())
                return false;
            m_jacAt = y;
            y += m_d;
            const double size = std::max(1.0, y.head(m_N).lpNorm<Eigen::Infinity>());
            const double step = m_d.lpNorm<Eigen::Infinity>();
            // Quadratic convergence: e_{k+1} ≈ C e_k², C ≈ d_k / d_{k−1}², so the error left
            // after this step is about d_k³ / d_{k−1}²: accepted below kNewtonTol / 100.
            const bool quadratic = its > 1 && step < 0.1 * last &&
                                   step * step * step < 0.01 * kNewtonTol * size * last * last;
            if (its == 2)
                m_contraction = step / (last * last);
            // One step from a close predictor: its error C d² by the constant C of the last
            // point that took two (ten times, for safety), below the same kNewtonTol / 100.
            // Never more than kMaxUnchecked points in a row, so that C stays current.
            const bool predicted = its == 1 && m_contraction >= 0 &&
                                   m_unchecked < kMaxUnchecked && step < kNewtonFloor * size &&
                                   10 * m_contraction * step * step < 0.01 * kNewtonTol * size;
            if (step < kNewtonTol * size || quadratic || predicted ||
                (step < kNewtonFloor * size && step > 0.25 * last)) {
                m_unchecked = predicted ? m_unchecked + 1 : its > 1 ? 0 : m_unchecked;
                return !tn || tangentFromLu(t, *tn);
            }
            last = step;
        }
        return false;
    }

    /// Newton at fixed μ = y[N].
    bool correctAt(Vec& y, double mu) {
        Vec e = Vec::Zero(m_N + 1);
        e[m_N] = 1;
        y[m_N] = mu;
        int its = 0;
        return correct(y, e, y, 0.0, its);
    }

    /// Unit tangent of the branch at y, oriented like `prev`.
    bool tangent(const Vec& y, const Vec& prev, Vec& t) {
        if (!m_sys.residual(y, m_r, m_aug.data(), m_N + 1))
            return false;
        m_aug.row(m_N) = prev.transpose();
        m_lu.compute(m_aug);
        m_jacAt = y;
        return tangentFromLu(prev, t);
    }

    /// det(∂R/∂x) of the last tangent, when it was evaluated within 1e-6 of y (as HbSystem::hill
    /// requires), else null.
    const LogDet* jacobianDet(const Vec& y) const {
        if (m_detAt.size() != y.size() ||
            (y - m_detAt).lpNorm<Eigen::Infinity>() >
                1e-6 * std::max(1.0, y.head(m_N).lpNorm<Eigen::Infinity>()))
            return nullptr;
        return &m_det;
    }

private:
    /// [J; prevᵀ] t = e_N with the current factorization, normalized and oriented.
    bool tangentFromLu(const Vec& prev, Vec& t) {
        m_rhs.setZero();
        m_rhs[m_N] = 1;
        m_lu.solve(m_rhs, t);
        const double n = t.norm();
        if (!(n > 0) || !t.allFinite())
            return false;
        // Cramer: t_N = det(∂R/∂x) / det([J; prevᵀ]), so the Hill determinant comes free.
        m_det = m_lu.logDet();
        m_det.sign *= t[m_N] < 0 ? -1 : 1;
        m_det.logAbs += std::log(std::abs(t[m_N]));
        m_detAt = m_jacAt;
        t /= n;
        if (t.dot(prev) < 0)
            t = -t;
        return true;
    }

    const HbSystem& m_sys;
    int m_N;
    Vec m_r;
    Mat m_aug; ///< [∂R/∂x ∂R/∂μ; tangent row]
    Vec m_rhs, m_d;
    SmallLu m_lu;
    Vec m_jacAt, m_detAt; ///< where the Jacobian in m_aug was evaluated; where m_det was
    LogDet m_det;
    double m_contraction = -1; ///< C of e_{k+1} ≈ C e_k², from the last two-step correction
    int m_unchecked = 0;       ///< one-step corrections since then
};

} // namespace isolab::detail
