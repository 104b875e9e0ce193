#pragma once
/// @file HbSystem.hpp
/// The harmonic-balance equations of one design (HarmonicBalance.cpp uses it; not public API).
///
/// Unknowns: the Fourier coefficients of z, scaled by a length L,
///     z(τ) = L (a0 + Σ_k a_k cos kτ + b_k sin kτ),  τ = ωt,  x = [a0, a1, b1, …, aH, bH],
/// and the continuation parameter μ, ω = ω_ref·exp(h μ) (h: one step of the log grid, so one
/// unit of μ is one grid step). Residual, scaled by S = A ω_ref² L:
///     R = (A ω² D² x L + c ω D x L + AFT[f(z)] − P e_b1) / S,  f(z) = F(q_op + z) − F(q_op),
/// with P = A Y ω² (base) or F0 (force). AFT: f sampled at Ns ≥ 4H+1 points of the period and
/// transformed back; its Jacobian uses the model's exact K(q), so Newton is analytic.

#include "analysis/DynamicsInternal.hpp"

#include <Eigen/Dense>

#include <array>
#include <complex>
#include <vector>

namespace isolab::detail {

class HbSystem {
public:
    HbSystem(const Model& model, const StaticResult& statics, int harmonics, bool force,
             double drive, double fRef, double logStep);

    int harmonics() const { return m_H; }
    int unknowns() const { return m_N; }
    double length() const { return m_L; }
    double omega(double mu) const;
    double mu(double omega) const;

    /// Residual and, if asked, its Jacobian [∂R/∂x | ∂R/∂μ] (N × N+1). False when the force
    /// is not finite somewhere on the orbit.
    bool residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, Eigen::MatrixXd* jac) const;

    /// The linear steady state at ω (coefficients only).
    Eigen::VectorXd linearSolution(double omega) const;

    /// Whether every sample of the orbit lies inside the well; else `where` is the worst q.
    bool inside(const Eigen::VectorXd& y, double& where) const;

    /// Transmissibility (|X|/Y or |F_T|/F0 of the fundamental) and the fundamental of z.
    void outputs(const Eigen::VectorXd& y, double& transmissibility, double& amplitude) const;
    /// |highest harmonic| / |fundamental| of z.
    double truncation(const Eigen::VectorXd& y) const;

    /// Floquet multipliers: monodromy of A ξ'' + c ξ' + K(q_op + z(t)) ξ = 0 over one period,
    /// integrated by Boost.Odeint (classical Runge–Kutta, fixed step fine enough for the
    /// orbit's largest K).
    std::array<std::complex<double>, 2> floquet(const Eigen::VectorXd& y) const;

    const WellBounds& bounds() const { return m_bounds; }

private:
    double zAt(const Eigen::VectorXd& y, double tau) const;

    const Model* m_model;
    WellBounds m_bounds;
    int m_H, m_N, m_Ns;
    bool m_force;
    double m_qOp, m_fOp, m_A, m_c, m_K0;
    double m_drive; ///< Y (base) or F0 (force)
    double m_wRef, m_h, m_L, m_S;
    Eigen::MatrixXd m_E;    ///< synthesis, Ns × N
    Eigen::MatrixXd m_Einv; ///< analysis, N × Ns
};

} // namespace isolab::detail
