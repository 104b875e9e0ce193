#include "analysis/ForceField.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace isolab::detail {

ForceField::ForceField(const Model& model, const WellBounds& bounds, bool approximate)
    : m_model(&model), m_bounds(bounds) {
    if (!approximate || !model.analyticForce() || !(bounds.hi > bounds.lo) ||
        !std::isfinite(bounds.lo) || !std::isfinite(bounds.hi))
        return;
    // The fit asks for f(x) and then noise(x) at the same x: one model pass gives both.
    double lastQ = std::numeric_limits<double>::quiet_NaN(), lastMag = 0;
    auto f = [&](double q) {
        lastQ = q;
        return model.force(Group::Total, q, &lastMag);
    };
    auto noise = [&](double q) {
        if (q != lastQ)
            model.force(Group::Total, q, &lastMag);
        lastQ = q;
        return lastMag;
    };
    PiecewiseChebyshev::Options opt;
    opt.tol = kFitTol;
    m_fit = PiecewiseChebyshev(f, bounds.lo, bounds.hi, opt, noise);
    if (m_fit.exactPieces() == m_fit.pieces())
        m_fit = PiecewiseChebyshev(); // nothing gained
}

void ForceField::exact(double q, double& f, double& k) const {
    const PointValue p = m_model->eval(Group::Total, q);
    f = p.F;
    k = p.K;
}

double ForceField::force(double q) const {
    if (q > m_bounds.lo && q < m_bounds.hi) {
        double f;
        if (!m_fit.empty() && m_fit.value(q, f))
            return f;
        f = m_model->eval(Group::Total, q).F;
        return std::isfinite(f) ? f : 0.0;
    }
    double f, k;
    forceStiffness(q, f, k);
    return f;
}

void ForceField::forceStiffness(double q, double& f, double& k) const {
    const double qc = std::clamp(q, m_bounds.lo, m_bounds.hi);
    if (m_fit.empty() || !m_fit.valueAndDerivative(qc, f, k))
        exact(qc, f, k);
    if (qc != q)
        f += k * (q - qc);
    if (!std::isfinite(f))
        f = 0.0;
    if (!std::isfinite(k))
        k = 0.0;
}

} // namespace isolab::detail

namespace isolab::detail {

void ForceField::forceStiffness(const double* q, double* f, double* k, std::size_t n) const {
    constexpr std::size_t kChunk = 64;
    std::array<double, kChunk> qc;
    std::array<bool, kChunk> ok;
    for (std::size_t i0 = 0; i0 < n; i0 += kChunk) {
        const std::size_t m = std::min(kChunk, n - i0);
        for (std::size_t i = 0; i < m; ++i)
            qc[i] = std::clamp(q[i0 + i], m_bounds.lo, m_bounds.hi);
        if (m_fit.empty())
            ok.fill(false);
        else
            m_fit.valueAndDerivative(qc.data(), f + i0, k + i0, ok.data(), m);
        // Then exactly what the one-point forceStiffness does with the fit's answer.
        for (std::size_t i = 0; i < m; ++i) {
            double& fi = f[i0 + i];
            double& ki = k[i0 + i];
            if (!ok[i])
                exact(qc[i], fi, ki);
            if (qc[i] != q[i0 + i])
                fi += ki * (q[i0 + i] - qc[i]);
            if (!std::isfinite(fi))
                fi = 0.0;
            if (!std::isfinite(ki))
                ki = 0.0;
        }
    }
}

} // namespace isolab::detail
