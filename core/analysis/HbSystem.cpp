// The harmonic-balance residual, its analytic Jacobian (alternating frequency–time) and the
// Floquet multipliers of a periodic orbit. See HbSystem.hpp for the equations.
#include "analysis/HbSystem.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isolab::detail {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}

HbSystem::HbSystem(const Model& model, const StaticResult& statics, int harmonics, bool force,
                   double drive, double fRef, double logStep)
    : m_model(&model), m_bounds(wellBounds(model, statics)), m_H(std::max(1, harmonics)),
      m_N(2 * m_H + 1),
      // ≥ 4H+1 samples (the cubic term of a polynomial is then alias-free); at least 32 for
      // the non-polynomial elements, whose spectrum does not end at 3H.
      m_Ns(std::max(32, 4 * m_H + 4)), m_force(force), m_qOp(statics.operatingPoint->q),
      m_fOp(model.eval(Group::Total, m_qOp).F), m_A(statics.operatingPoint->inertia),
      m_c(model.design().viscousDamping), m_K0(statics.operatingPoint->stiffness),
      m_drive(drive), m_wRef(kTwoPi * fRef), m_h(logStep) {
    // Scales: amplitudes in units of Y (base) or of the quasi-static deflection F0/(A ω_ref²)
    // (force); residual in units of the inertia force A ω_ref² L.
    m_L = force ? drive / (m_A * m_wRef * m_wRef) : drive;
    m_S = m_A * m_wRef * m_wRef * m_L;
    m_E.resize(m_Ns, m_N);
    m_Einv.resize(m_N, m_Ns);
    for (int j = 0; j < m_Ns; ++j) {
        const double tau = kTwoPi * j / m_Ns;
        m_E(j, 0) = 1;
        m_Einv(0, j) = 1.0 / m_Ns;
        for (int k = 1; k <= m_H; ++k) {
            m_E(j, 2 * k - 1) = std::cos(k * tau);
            m_E(j, 2 * k) = std::sin(k * tau);
            m_Einv(2 * k - 1, j) = 2.0 / m_Ns * std::cos(k * tau);
            m_Einv(2 * k, j) = 2.0 / m_Ns * std::sin(k * tau);
        }
    }
}

double HbSystem::omega(double mu) const { return m_wRef * std::exp(m_h * mu); }
double HbSystem::mu(double omega) const { return std::log(omega / m_wRef) / m_h; }

bool HbSystem::residual(const Eigen::VectorXd& y, Eigen::VectorXd& r, Eigen::MatrixXd* jac) const {
    const Eigen::VectorXd x = y.head(m_N);
    const double w = omega(y[m_N]);
    const Eigen::VectorXd z = m_L * (m_E * x);
    Eigen::VectorXd f(m_Ns), k(m_Ns);
    for (int j = 0; j < m_Ns; ++j) {
        const double q = m_qOp + z[j];
        const double qc = std::clamp(q, m_bounds.lo, m_bounds.hi);
        const PointValue p = m_model->eval(Group::Total, qc);
        // Outside the well (a Newton iterate may overshoot) the force continues linearly.
        f[j] = p.F - m_fOp + p.K * (q - qc);
        k[j] = p.K;
        if (!std::isfinite(f[j]) || !std::isfinite(k[j]))
            return false;
    }
    // Linear part, harmonic by harmonic: D² = −k², D maps (a, b) to (k b, −k a).
    const double wr = w / m_wRef, cr = m_c / (m_A * m_wRef);
    r = m_Einv * f / m_S;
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
        Eigen::MatrixXd& J = *jac;
        J.resize(m_N, m_N + 1);
        J.leftCols(m_N) = m_Einv * (k.asDiagonal() * m_E) * (m_L / m_S);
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
        if (!J.allFinite())
            return false;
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

bool HbSystem::inside(const Eigen::VectorXd& y, double& where) const {
    const Eigen::VectorXd z = m_L * (m_E * y.head(m_N));
    for (int j = 0; j < m_Ns; ++j) {
        const double q = m_qOp + z[j];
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
    const Eigen::VectorXd z = m_L * (m_E * y.head(m_N));
    double fa = 0, fb = 0;
    for (int j = 0; j < m_Ns; ++j) {
        const double q = std::clamp(m_qOp + z[j], m_bounds.lo, m_bounds.hi);
        const double f = m_model->eval(Group::Total, q).F - m_fOp;
        fa += m_Einv(1, j) * f;
        fb += m_Einv(2, j) * f;
    }
    transmissibility = std::hypot(fa + m_c * w * b, fb - m_c * w * a) / m_drive;
}

double HbSystem::truncation(const Eigen::VectorXd& y) const {
    const double c1 = std::hypot(y[1], y[2]);
    const double cH = std::hypot(y[2 * m_H - 1], y[2 * m_H]);
    return c1 > 0 ? cH / c1 : 0.0;
}

double HbSystem::zAt(const Eigen::VectorXd& y, double tau) const {
    double z = y[0];
    for (int k = 1; k <= m_H; ++k)
        z += y[2 * k - 1] * std::cos(k * tau) + y[2 * k] * std::sin(k * tau);
    return m_L * z;
}

std::array<std::complex<double>, 2> HbSystem::floquet(const Eigen::VectorXd& y) const {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<double, 4>; // two columns (ξ, ξ_τ) of the fundamental matrix
    const double w = omega(y[m_N]);
    // In τ = ωt: A ω² ξ_ττ + c ω ξ_τ + K(τ) ξ = 0. RK4 steps of h see K at τ, τ+h/2, τ+h:
    // K is tabulated on the half-step grid. Steps: enough that h·√(K_max/A)/ω ≤ 0.15 (then
    // det M is within 1e-4 of Liouville's exp(−cT/A)).
    double kMax = 0;
    for (int j = 0; j < 64; ++j) {
        const double q = std::clamp(m_qOp + zAt(y, kTwoPi * j / 64), m_bounds.lo, m_bounds.hi);
        kMax = std::max(kMax, std::abs(m_model->eval(Group::Total, q).K));
    }
    const double rate = std::sqrt(kMax / m_A) / w;
    const int M = std::clamp(static_cast<int>(std::ceil(kTwoPi * rate / 0.15)), 48, 8192);
    std::vector<double> kTab(static_cast<std::size_t>(2 * M + 1));
    for (int j = 0; j <= 2 * M; ++j) {
        const double q =
            std::clamp(m_qOp + zAt(y, kTwoPi * j / (2 * M)), m_bounds.lo, m_bounds.hi);
        kTab[static_cast<std::size_t>(j)] = m_model->eval(Group::Total, q).K;
    }
    const double h = kTwoPi / M;
    const double aw2 = m_A * w * w, cw = m_c * w;
    auto sys = [&](const State& s, State& d, double tau) {
        const auto j = static_cast<std::size_t>(std::clamp<long>(std::lround(tau / (0.5 * h)), 0, 2 * M));
        const double K = kTab[j];
        d[0] = s[1];
        d[1] = -(cw * s[1] + K * s[0]) / aw2;
        d[2] = s[3];
        d[3] = -(cw * s[3] + K * s[2]) / aw2;
    };
    State s{1, 0, 0, 1};
    odeint::runge_kutta4_classic<State> stepper;
    for (int i = 0; i < M; ++i)
        stepper.do_step(sys, s, i * h, h);
    const double tr = s[0] + s[3], det = s[0] * s[3] - s[1] * s[2];
    const std::complex<double> disc = std::sqrt(std::complex<double>(0.25 * tr * tr - det));
    return {0.5 * tr + disc, 0.5 * tr - disc};
}

} // namespace isolab::detail
