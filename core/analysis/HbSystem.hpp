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
/// transformed back; its Jacobian uses the model's exact K(q), so Newton is analytic. With a
/// ForceField, F and K come from its checked Chebyshev fit of the same force law (an elastica
/// or a series chain then costs what a polynomial costs; the fit's K is its exact derivative).
///
/// The Jacobian's K part (and both Hill matrices) are Galerkin matrices of the sampled K,
/// filled from K's discrete Fourier sums C_n, S_n (n ≤ 2H+1) by the product-to-sum identities:
/// the same numbers as E⁺ diag(K) E at a fraction of the cost. The samples of the last orbit
/// are kept (an HbSystem is used by one thread at a time).

#include "analysis/DynamicsInternal.hpp"
#include "analysis/ForceField.hpp"
#include "analysis/SmallLu.hpp"

#include <Eigen/Dense>

#include <array>
#include <complex>
#include <vector>

namespace isolab::detail {

class HbSystem {
public:
    /// `field` (may be null: the model itself) must outlive the system.
    HbSystem(const Model& model, const StaticResult& statics, int harmonics, bool force,
             double drive, double fRef, double logStep, const ForceField* field = nullptr);

    int harmonics() const { return m_H; }
    int unknowns() const { return m_N; }
    double length() const { return m_L; }
    double omega(double mu) const;
    double mu(double omega) const;

    /// Residual and, if asked, its Jacobian [∂R/∂x | ∂R/∂μ] (N × N+1). False when the force
    /// is not finite somewhere on the orbit.
    bool residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, Eigen::MatrixXd* jac) const;
    /// The same with the Jacobian written into column-major storage of leading dimension
    /// `stride` ≥ N (the top N rows of the continuation's (N+1) × (N+1) matrix), or none when
    /// `jac` is null.
    bool residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, double* jac,
                  Eigen::Index stride) const;

    /// The linear steady state at ω (coefficients only).
    Eigen::VectorXd linearSolution(double omega) const;

    /// Whether every sample of the orbit lies inside the well; else `where` is the worst q.
    bool inside(const Eigen::VectorXd& y, double& where) const;

    /// Transmissibility (|X|/Y or |F_T|/F0 of the fundamental) and the fundamental of z.
    void outputs(const Eigen::VectorXd& y, double& transmissibility, double& amplitude) const;
    /// |highest harmonic| / |fundamental| of z.
    double truncation(const Eigen::VectorXd& y) const;

    /// Floquet multipliers by Hill's infinite determinants, truncated like the HB equations
    /// (tests/core/test_harmonic_balance_stability.cpp checks them against a monodromy matrix).
    /// In τ = ωt the variational equation is ξ'' + g ξ' + κ(τ) ξ = 0, g = c/(Aω),
    /// κ = K/(Aω²). Its monodromy M has det M = e^{−2πg} (Liouville), so tr M gives both
    /// multipliers; tr M comes from
    ///     det(I − M) = det(L_per) / det(L0_per) · det(I − M0),
    ///     det(I + M) = det(L_anti) / det(L0_anti) · det(I + M0),
    /// the (Hill–Forman) ratios of the operator L on periodic and on antiperiodic functions to
    /// the constant-coefficient L0 (κ = mean κ), whose monodromy M0 is known in closed form.
    /// L_per in the basis {1, cos hτ, sin hτ}_{h≤H} is the HB Jacobian itself, so a multiplier
    /// crosses +1 exactly at the branch's folds; L_anti, in {cos, sin}((h−½)τ)_{h≤H+1}, has a
    /// multiplier through −1 (period doubling) exactly where it is singular.
    /// When y lies within 1e-6 (scaled) of the last orbit sampled by residual(), that orbit's
    /// samples are used (a converged Newton point differs from its last iterate by less).
    /// `jacobian`: det(∂R/∂x) at the orbit residual() last sampled, if the caller has it (the
    /// continuation gets it from its last factorization by Cramer's rule): it then replaces
    /// one of the two factorizations.
    std::array<std::complex<double>, 2> hill(const Eigen::VectorXd& y,
                                             const LogDet* jacobian = nullptr) const;

    const WellBounds& bounds() const { return m_bounds; }

private:
    /// Samples f and K on the orbit of y and K's Fourier sums; memoized on y.
    bool sample(const Eigen::VectorXd& y) const;
    /// scale × the Galerkin matrix of the sampled K: periodic basis (N × N) or antiperiodic
    /// basis (N+1 × N+1), into the top-left corner of G.
    void galerkin(Eigen::Ref<Eigen::MatrixXd> G, double scale, bool antiperiodic) const;

    /// z / L at the samples of y's orbit, in scratch space (the memoized orbit untouched).
    const Eigen::VectorXd& scaledSamples(const Eigen::VectorXd& y) const;

    /// F and K at q inside the well bounds.
    void forceStiffness(double q, double& f, double& k) const;

    const Model* m_model;
    const ForceField* m_field;
    WellBounds m_bounds;
    int m_H, m_N, m_Ns;
    bool m_force;
    double m_qOp, m_fOp, m_A, m_c, m_K0;
    double m_drive; ///< Y (base) or F0 (force)
    double m_wRef, m_h, m_L, m_S;
    Eigen::MatrixXd m_E;        ///< synthesis, Ns × N: z = E x
    Eigen::MatrixXd m_analysis; ///< Ns × N: x = analysisᵀ z (weights 1/Ns, 2/Ns)
    Eigen::MatrixXd m_trig;     ///< Ns × 2(2H+2): cos nτ_j / Ns, then sin nτ_j / Ns, n ≤ 2H+1

    // The last orbit sampled and scratch space (no allocation per call).
    mutable Eigen::VectorXd m_lastY, m_z, m_f, m_k;
    mutable Eigen::VectorXd m_zScratch; ///< scaledSamples()' z / L, apart from the memo
    mutable Eigen::VectorXd m_CS; ///< K's Fourier sums C_n, then S_n (n ≤ 2H+1)
    mutable Eigen::VectorXd m_qc, m_F, m_K; ///< clamped samples, F and K there
    mutable bool m_sampled = false, m_sampleOk = false;
    double m_logHalfFactorial4 = 0; ///< 4 Σ_{h≤H+1} log(h − ½), the antiperiodic rows' norm
    double m_logFactorial4 = 0;     ///< 4 Σ_{h≤H} log h, the periodic rows' norm
    mutable Eigen::MatrixXd m_Jp, m_Ja;
    mutable SmallLu m_luP, m_luA;
};

} // namespace isolab::detail
