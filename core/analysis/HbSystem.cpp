// The harmonic-balance residual, its analytic Jacobian (alternating frequency–time) and the
// Floquet multipliers of a periodic orbit. See HbSystem.hpp for the equations.
#include "analysis/HbSystem.hpp"
#include "numerics/DenseKernels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>


namespace isolab::detail {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kPi = std::numbers::pi;

/// ∏_{h = first, first+1, …} [(1 − κ/h²)² + g²/h²]: the constant-coefficient modes above the
/// truncation (|p(ih)|²/h⁴ of p(λ) = λ² + gλ + κ). Explicit factors while κ/h² is not small,
/// then Σ log(1 + a/h² + κ²/h⁴) ≈ a/h² + (κ² − a²/2)/h⁴, a = g² − 2κ, summed in closed form.
double tailProduct(double kappa, double g, double first) {
    const int n = static_cast<int>(std::min(20000.0, 32 + 10 * std::ceil(std::sqrt(std::abs(kappa)))));
    // Factors multiplied in groups of 8 (each within [g²/h², max(1, κ²/h⁴)]) between logs.
    double logT = 0, group = 1, h = first;
    for (int i = 0; i < n; ++i, h += 1) {
        const double u = 1 - kappa / (h * h);
        group *= u * u + g * g / (h * h);
        if (i % 8 == 7) {
            logT += std::log(group);
            group = 1;
        }
    }
    logT += std::log(group);
    const double a = g * g - 2 * kappa, x = h - 0.5; // Σ_{j≥0} (h+j)^−p ≈ ∫_{h−½}^∞ x^−p dx
    logT += a / x + (kappa * kappa - 0.5 * a * a) / (3 * x * x * x);
    return std::exp(logT);
}

/// Adds the linear operator D² + g D of one frequency m (rows ia = cos, ib = sin). The rows are
/// not divided by m² (which makes det(L0) tend to a finite limit as the truncation grows): the
/// determinant's log is corrected instead, by 4 Σ log m (a constant of the system), which
/// saves two strided row scalings per frequency.
void addLinear(Eigen::MatrixXd& J, int ia, int ib, double m, double g) {
    J(ia, ia) -= m * m;
    J(ib, ib) -= m * m;
    J(ia, ib) += g * m;
    J(ib, ia) -= g * m;
}
} // namespace

HbSystem::HbSystem(const Model& model, const StaticResult& statics, int harmonics, bool force,
                   double drive, double fRef, double logStep, const ForceField* field)
    : m_model(&model), m_field(field),
      m_bounds(field ? field->bounds() : wellBounds(model, statics)), m_H(std::max(1, harmonics)),
      m_N(2 * m_H + 1),
      // ≥ 4H+1 samples (the cubic term of a polynomial is then alias-free); at least 32 for
      // the non-polynomial elements, whose spectrum does not end at 3H.
      m_Ns(std::max(32, 4 * m_H + 4)), m_force(force), m_qOp(statics.operatingPoint->q),
      m_fOp(field ? field->force(m_qOp) : model.eval(Group::Total, m_qOp).F), m_A(statics.operatingPoint->inertia),
      m_c(model.design().viscousDamping), m_K0(statics.operatingPoint->stiffness),
      m_drive(drive), m_wRef(kTwoPi * fRef), m_h(logStep) {
    // Scales: amplitudes in units of Y (base) or of the quasi-static deflection F0/(A ω_ref²)
    // (force); residual in units of the inertia force A ω_ref² L.
    m_L = force ? drive / (m_A * m_wRef * m_wRef) : drive;
    m_S = m_A * m_wRef * m_wRef * m_L;
    // Column-major tables, one sampled function per column (numerics/DenseKernels.hpp):
    // synthesis E (z = E x), analysis Eᵀ-weighted (r = Aᵀ f) and the Fourier sums of K.
    const int nT = 2 * m_H + 2;
    m_E.resize(m_Ns, m_N);
    m_analysis.resize(m_Ns, m_N);
    m_trig.resize(m_Ns, 2 * nT);
    for (int j = 0; j < m_Ns; ++j) {
        const double tau = kTwoPi * j / m_Ns;
        for (int n = 0; n < nT; ++n) {
            m_trig(j, n) = std::cos(n * tau) / m_Ns;
            m_trig(j, nT + n) = std::sin(n * tau) / m_Ns;
        }
        m_E(j, 0) = 1;
        m_analysis(j, 0) = 1.0 / m_Ns;
        for (int k = 1; k <= m_H; ++k) {
            m_E(j, 2 * k - 1) = std::cos(k * tau);
            m_E(j, 2 * k) = std::sin(k * tau);
            m_analysis(j, 2 * k - 1) = 2.0 / m_Ns * std::cos(k * tau);
            m_analysis(j, 2 * k) = 2.0 / m_Ns * std::sin(k * tau);
        }
    }
    m_lastY.resize(m_N + 1);
    m_z.resize(m_Ns);
    m_zScratch.resize(m_Ns);
    m_qc.resize(m_Ns);
    m_F.resize(m_Ns);
    m_K.resize(m_Ns);
    m_f.resize(m_Ns);
    m_k.resize(m_Ns);
    m_CS.resize(2 * nT);
    m_logHalfFactorial4 = 4 * (std::lgamma(m_H + 1.5) - std::lgamma(0.5));
    m_logFactorial4 = 4 * std::lgamma(m_H + 1.0);
    m_Jp.resize(m_N, m_N);
    m_Ja.resize(m_N + 1, m_N + 1);
}

void HbSystem::forceStiffness(double q, double& f, double& k) const {
    if (m_field) {
        m_field->forceStiffness(q, f, k);
        return;
    }
    const PointValue p = m_model->eval(Group::Total, q);
    f = p.F;
    k = p.K;
}

double HbSystem::omega(double mu) const { return m_wRef * std::exp(m_h * mu); }
double HbSystem::mu(double omega) const { return std::log(omega / m_wRef) / m_h; }

bool HbSystem::sample(const Eigen::VectorXd& y) const {
    if (m_sampled && y.size() == m_lastY.size() && y == m_lastY)
        return m_sampleOk;
    m_lastY = y;
    m_sampled = true;
    m_sampleOk = false;
    matVec(m_E.data(), m_Ns, m_N, y.data(), m_z.data());
    for (int j = 0; j < m_Ns; ++j)
        m_qc[j] = std::clamp(m_qOp + m_L * m_z[j], m_bounds.lo, m_bounds.hi);
    if (m_field) // all samples at once: the fit's batch runs eight recurrences side by side
        m_field->forceStiffness(m_qc.data(), m_F.data(), m_K.data(),
                                static_cast<std::size_t>(m_Ns));
    else
        for (int j = 0; j < m_Ns; ++j)
            forceStiffness(m_qc[j], m_F[j], m_K[j]);
    for (int j = 0; j < m_Ns; ++j) {
        const double q = m_qOp + m_L * m_z[j];
        const double qc = m_qc[j], F = m_F[j], K = m_K[j];
        // Outside the well (a Newton iterate may overshoot) the force continues linearly.
        m_f[j] = F - m_fOp + K * (q - qc);
        m_k[j] = K;
        if (!std::isfinite(m_f[j]) || !std::isfinite(m_k[j]))
            return false;
    }
    matTVec(m_trig.data(), m_Ns, static_cast<int>(m_trig.cols()), m_k.data(), m_CS.data());
    m_sampleOk = true;
    return true;
}

void HbSystem::galerkin(Eigen::Ref<Eigen::MatrixXd> G, double scale, bool antiperiodic) const {
    // (1/Ns) Σ K cos nτ = C_n, (1/Ns) Σ K sin nτ = S_n, C_−n = C_n, S_−n = −S_n.
    const double* Cn = m_CS.data();
    const double* Sn = m_CS.data() + m_CS.size() / 2;
    auto C = [&](int n) { return scale * Cn[std::abs(n)]; };
    auto S = [&](int n) { return n < 0 ? -scale * Sn[-n] : scale * Sn[n]; };
    if (!antiperiodic) {
        // Basis 1, cos hτ, sin hτ; analysis weights 1/Ns (mean) and 2/Ns.
        G(0, 0) = C(0);
        for (int l = 1; l <= m_H; ++l) {
            G(0, 2 * l - 1) = C(l);
            G(0, 2 * l) = S(l);
            G(2 * l - 1, 0) = 2 * C(l);
            G(2 * l, 0) = 2 * S(l);
        }
        for (int h = 1; h <= m_H; ++h)
            for (int l = 1; l <= m_H; ++l) {
                G(2 * h - 1, 2 * l - 1) = C(h - l) + C(h + l);
                G(2 * h - 1, 2 * l) = S(l + h) + S(l - h);
                G(2 * h, 2 * l - 1) = S(h + l) + S(h - l);
                G(2 * h, 2 * l) = C(h - l) - C(h + l);
            }
        return;
    }
    // Basis cos, sin((h−½)τ), h = 1 … H+1: the sum of two frequencies is h + l − 1.
    for (int h = 1; h <= m_H + 1; ++h)
        for (int l = 1; l <= m_H + 1; ++l) {
            G(2 * h - 2, 2 * l - 2) = C(h - l) + C(h + l - 1);
            G(2 * h - 2, 2 * l - 1) = S(h + l - 1) + S(l - h);
            G(2 * h - 1, 2 * l - 2) = S(h + l - 1) + S(h - l);
            G(2 * h - 1, 2 * l - 1) = C(h - l) - C(h + l - 1);
        }
}

bool HbSystem::residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, Eigen::MatrixXd* jac) const {
    if (!jac)
        return residual(y, r, nullptr, 0);
    jac->resize(m_N, m_N + 1);
    return residual(y, r, jac->data(), m_N);
}

bool HbSystem::residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, double* jac,
                        Eigen::Index stride) const {
    if (!sample(y))
        return false;
    const auto x = y.head(m_N);
    const double w = omega(y[m_N]);
    // Linear part, harmonic by harmonic: D² = −k², D maps (a, b) to (k b, −k a).
    const double wr = w / m_wRef, cr = m_c / (m_A * m_wRef);
    r.resize(m_N);
    matTVec(m_analysis.data(), m_Ns, m_N, m_f.data(), r.data());
    r /= m_S;
    for (int h = 1; h <= m_H; ++h) {
        const double a = x[2 * h - 1], b = x[2 * h];
        r[2 * h - 1] += -h * h * wr * wr * a + cr * wr * h * b;
        r[2 * h] += -h * h * wr * wr * b - cr * wr * h * a;
    }
    const double P = m_force ? m_drive : m_A * w * w * m_drive;
    r[2] -= P / m_S;
    if (!r.allFinite())
        return false;
    if (jac) {
        Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> J(jac, m_N, m_N + 1,
                                                                Eigen::OuterStride<>(stride));
        galerkin(J.leftCols(m_N), m_L / m_S, false);
        J.col(m_N).setZero();
        const double dwr = wr * m_h; // d(ω/ω_ref)/dμ
        for (int h = 1; h <= m_H; ++h) {
            const int ia = 2 * h - 1, ib = 2 * h;
            J(ia, ia) += -h * h * wr * wr;
            J(ia, ib) += cr * wr * h;
            J(ib, ib) += -h * h * wr * wr;
            J(ib, ia) += -cr * wr * h;
            const double a = x[ia], b = x[ib];
            J(ia, m_N) = (-2.0 * h * h * wr * a + cr * h * b) * dwr;
            J(ib, m_N) = (-2.0 * h * h * wr * b - cr * h * a) * dwr;
        }
        if (!m_force) // d(A Y ω²)/dμ = 2 A Y ω² h
            J(2, m_N) -= 2 * m_A * w * w * m_drive * m_h / m_S;
        // J is finite: sample() checked every K, and r (finite) holds every x and ω linearly.
    }
    return true;
}

Eigen::VectorXd HbSystem::linearSolution(double w) const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m_N);
    const double P = m_force ? m_drive : m_A * w * w * m_drive;
    const std::complex<double> Z = P / std::complex<double>(m_K0 - m_A * w * w, m_c * w);
    // z = Im(Z e^{iωt}) = Im Z cos ωt + Re Z sin ωt.
    if (std::isfinite(Z.real()) && std::isfinite(Z.imag())) {
        x[1] = Z.imag() / m_L;
        x[2] = Z.real() / m_L;
    }
    return x;
}

const Eigen::VectorXd& HbSystem::scaledSamples(const Eigen::VectorXd& y) const {
    // Into its own scratch: m_z holds the samples of the last orbit (memoized on m_lastY).
    matVec(m_E.data(), m_Ns, m_N, y.data(), m_zScratch.data());
    return m_zScratch;
}

bool HbSystem::inside(const Eigen::VectorXd& y, double& where) const {
    const Eigen::VectorXd& z = scaledSamples(y);
    for (int j = 0; j < m_Ns; ++j) {
        const double q = m_qOp + m_L * z[j];
        if (!m_bounds.inside(q) || !std::isfinite(q)) {
            where = q;
            return false;
        }
    }
    return true;
}

void HbSystem::outputs(const Eigen::VectorXd& y, double& transmissibility, double& amplitude) const {
    const double a = y[1] * m_L, b = y[2] * m_L;
    amplitude = std::hypot(a, b);
    if (!m_force) {
        transmissibility = std::hypot(a, b + m_drive) / m_drive; // x = z + Y sin ωt
        return;
    }
    // F_T = f(z) + c z': its fundamental from the samples, plus c ω (b, −a).
    const double w = omega(y[m_N]);
    const Eigen::VectorXd& z = scaledSamples(y);
    double fa = 0, fb = 0;
    for (int j = 0; j < m_Ns; ++j) {
        const double q = std::clamp(m_qOp + m_L * z[j], m_bounds.lo, m_bounds.hi);
        double f, k;
        forceStiffness(q, f, k);
        f -= m_fOp;
        fa += m_analysis(j, 1) * f;
        fb += m_analysis(j, 2) * f;
    }
    transmissibility = std::hypot(fa + m_c * w * b, fb - m_c * w * a) / m_drive;
}

double HbSystem::truncation(const Eigen::VectorXd& y) const {
    const double c1 = std::hypot(y[1], y[2]);
    const double cH = std::hypot(y[2 * m_H - 1], y[2 * m_H]);
    return c1 > 0 ? cH / c1 : 0.0;
}

std::array<std::complex<double>, 2> HbSystem::hill(const Eigen::VectorXd& y,
                                                   const LogDet* jacobian) const {
    const bool near = m_sampled && m_sampleOk && y.size() == m_lastY.size() &&
                      (y - m_lastY).lpNorm<Eigen::Infinity>() <=
                          1e-6 * std::max(1.0, y.head(m_N).lpNorm<Eigen::Infinity>());
    if (!near && !sample(y))
        return {std::complex<double>(0), std::complex<double>(0)};
    const double w = omega(m_lastY[m_N]);
    const double g = m_c / (m_A * w), scale = 1 / (m_A * w * w);
    const double kBar = scale * m_CS[0];
    LogDet per;
    if (near && jacobian) {
        // ∂R/∂x = (ω/ω_ref)² × the τ-form operator; the normalization divides by ∏ h⁴.
        per = *jacobian;
        per.logAbs -= 2 * m_N * m_h * m_lastY[m_N] + m_logFactorial4; // log(ω/ω_ref) = h μ
    } else {
        galerkin(m_Jp, scale, false);
        for (int h = 1; h <= m_H; ++h)
            addLinear(m_Jp, 2 * h - 1, 2 * h, h, g);
        m_luP.compute(m_Jp);
        per = m_luP.logDet();
        per.logAbs -= m_logFactorial4;
    }
    // det(I − M0) = 4 e^{−πg} |sinh πλ|² = 4π² e^{−πg} κ̄ ∏_{h≥1} [(1 − κ̄/h²)² + g²/h²]
    // (λ a root of λ² + gλ + κ̄); the factors h ≤ H are the normalized det(L0_per), so the
    // ratio leaves the tail. Likewise det(I + M0) = 4 e^{−πg} |cosh πλ|², half-integer h.
    const double e = std::exp(-kPi * g), d = e * e;
    const double P = per.sign * std::exp(per.logAbs) * 4 * kPi * kPi * e * tailProduct(kBar, g, m_H + 1);
    const double trP = 1 + d - P;
    double tr = trP;
    // Complex multipliers have |μ| = √d whatever tr is: only (nearly) real ones need the
    // antiperiodic determinant too. Each estimate of tr is exact where its determinant
    // vanishes (a multiplier at +1 or −1), so each is weighted by the other's size.
    if (trP * trP > 3.2 * d) {
        galerkin(m_Ja, scale, true);
        for (int h = 1; h <= m_H + 1; ++h)
            addLinear(m_Ja, 2 * h - 2, 2 * h - 1, h - 0.5, g);
        m_luA.compute(m_Ja);
        LogDet anti = m_luA.logDet();
        anti.logAbs -= m_logHalfFactorial4; // Σ_{h≤H+1} log (h − ½)⁴
        const double Q = anti.sign * std::exp(anti.logAbs) * 4 * e * tailProduct(kBar, g, m_H + 1.5);
        const double trQ = Q - 1 - d, wP = std::abs(Q), wQ = std::abs(P);
        tr = wP + wQ > 0 ? (wP * trP + wQ * trQ) / (wP + wQ) : trP;
    }
    const std::complex<double> disc = std::sqrt(std::complex<double>(0.25 * tr * tr - d));
    return {0.5 * tr + disc, 0.5 * tr - disc};
}

} // namespace isolab::detail
