// series: two elements a and b in series through a massless internal node (SPEC §1.1, thesis
// ch. 6). With s the node's coordinate (element a spans 0 → s, element b spans s → q):
//   U(q) = U_a(s*) + U_b(q − s*),  s* where G(s) = U_a'(s) − U_b'(q − s) = 0.
// By the envelope theorem F = dU/dq = U_b'(q − s*) and K = ka kb / (ka + kb) with ka, kb the
// children's stiffnesses at the node. The node is a static equilibrium of its own; it is
// stable only where ka + kb > 0 (internalInstability reports the other case, where the
// condensed stiffness may still look positive).
//
// A child's `center` is its own zero: a sees s − center_a, b sees (q − s) − center_b.
// The chain is massless: the children's inertia is ignored (a pendulum or inverted pendulum
// inside a series chain contributes its potential only).
#include "elements/Elements.hpp"
#include "numerics/Format.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace isolab::elements {
namespace {

std::string fmt(double v) { return formatNumber(v, 6); }

class Series : public Element {
public:
    Series(ElementPtr a, double ca, ElementPtr b, double cb, std::string path, std::string unit)
        : m_a(std::move(a)), m_b(std::move(b)), m_ca(ca), m_cb(cb), m_path(std::move(path)),
          m_unit(std::move(unit)) {
        // Reference solution at x = 0 and the linear predictor s ≈ s0 + r x around it.
        m_s0 = solve(0.0, 0.0, true);
        const double ka = stiffA(m_s0), kb = stiffB(-m_s0);
        m_ratio = (std::isfinite(ka) && std::isfinite(kb) && ka + kb != 0.0) ? kb / (ka + kb)
                                                                             : 0.5;
        if (!std::isfinite(m_ratio))
            m_ratio = 0.5;
    }

    double energy(double x) const override {
        const double s = node(x);
        return m_a->energy(s - m_ca) + m_b->energy(x - s - m_cb);
    }
    Jet2 energy(const Jet2& x) const override { return jetEnergy(x); }
    Jet6 energy(const Jet6& x) const override { return jetEnergy(x); }

    std::optional<std::string> internalInstability(double x) const override {
        const double s = node(x);
        const double ka = stiffA(s), kb = stiffB(x - s);
        if (!(ka + kb > 0.0))
            return "massless internal node unstable (ka + kb = " + fmt(ka + kb) + " " + m_unit +
                   " < 0)";
        if (auto r = m_a->internalInstability(s - m_ca))
            return "elements[0]: " + *r;
        if (auto r = m_b->internalInstability(x - s - m_cb))
            return "elements[1]: " + *r;
        return {};
    }

    bool analytic() const override { return m_a->analytic() && m_b->analytic(); }

private:
    double forceA(double s) const { return m_a->energy(Jet2::variable(s - m_ca)).c[1]; }
    double stiffA(double s) const { return 2.0 * m_a->energy(Jet2::variable(s - m_ca)).c[2]; }
    double stiffB(double y) const { return 2.0 * m_b->energy(Jet2::variable(y - m_cb)).c[2]; }

    /// The node position s* for payload coordinate x (throws DesignError when none is found).
    double node(double x) const {
        return solve(x, m_s0 + m_ratio * x, false);
    }

    /// Newton on G(s) = U_a'(s) − U_b'(x − s) from `start`; a bracketed search around it if
    /// Newton does not converge. `initial` marks the construction-time call.
    double solve(double x, double start, bool initial) const {
        auto G = [&](double s, double& dG) {
            const Jet2 ja = m_a->energy(Jet2::variable(s - m_ca));
            const Jet2 jb = m_b->energy(Jet2::variable(x - s - m_cb));
            dG = 2.0 * ja.c[2] + 2.0 * jb.c[2];
            return ja.c[1] - jb.c[1];
        };
        // Force scale for the convergence test.
        double dG0 = 0;
        const double g0 = G(start, dG0);
        double scale = std::abs(forceA(start)) + std::abs(g0);
        double s = start;
        double g = g0, dG = dG0;
        for (int it = 0; it < 60 && std::isfinite(g) && std::isfinite(dG); ++it) {
            if (dG == 0.0)
                break;
            double step = g / dG;
            // Damped: halve the step while |G| does not decrease.
            double sn = s - step, dGn = 0, gn = G(sn, dGn);
            for (int h = 0; h < 30 && !(std::abs(gn) < std::abs(g)) && std::abs(g) > 0; ++h) {
                step *= 0.5;
                sn = s - step;
                gn = G(sn, dGn);
            }
            if (!std::isfinite(gn))
                break;
            const bool small = std::abs(step) <= 1e-15 * (std::abs(sn) + std::abs(x) + 1e-300);
            s = sn;
            g = gn;
            dG = dGn;
            scale = std::max(scale, std::abs(forceA(s)));
            if (g == 0.0 || small || std::abs(g) <= 1e-14 * scale) {
                // One more plain Newton step polishes the last digits.
                if (g != 0.0 && dG != 0.0 && std::isfinite(dG)) {
                    const double sp = s - g / dG;
                    double dGp = 0;
                    const double gp = G(sp, dGp);
                    if (std::isfinite(gp) && std::abs(gp) <= std::abs(g))
                        s = sp;
                }
                return s;
            }
        }
        // Fallback: look outwards from the start for a sign change of G, then TOMS 748.
        double width = std::max({std::abs(x), std::abs(start), 1e-6});
        double dummy = 0;
        const double gs = G(start, dummy);
        for (int i = 0; i < 80 && std::isfinite(gs); ++i, width *= 1.5) {
            for (const double side : {+1.0, -1.0}) {
                const double other = start + side * width;
                const double go = G(other, dummy);
                if (!std::isfinite(go) || (go > 0) == (gs > 0))
                    continue;
                double lo = std::min(start, other), hi = std::max(start, other);
                auto f = [&](double v) {
                    double d = 0;
                    return G(v, d);
                };
                boost::uintmax_t iters = 200;
                const auto r = boost::math::tools::toms748_solve(
                    f, lo, hi, boost::math::tools::eps_tolerance<double>(52), iters);
                return 0.5 * (r.first + r.second);
            }
        }
        throw DesignError(m_path, std::string("no position of the series chain's internal node "
                                              "balances its two elements") +
                                      (initial ? " at q = center" : " at q − center = " + fmt(x)));
    }

    template <int N> Jet<N> jetEnergy(const Jet<N>& xin) const {
        const double x0 = xin.c[0];
        const double s0 = node(x0);
        // Taylor series of both children about the node, in their own local coordinates.
        const Jet<N> A = m_a->energy(Jet<N>::variable(s0 - m_ca));
        const Jet<N> B = m_b->energy(Jet<N>::variable(x0 - s0 - m_cb));
        const Jet<N> dA = differentiate(A); // U_a'(s0 + σ), valid to order N − 1
        const Jet<N> dB = differentiate(B);
        const double kab = dA.c[1] + dB.c[1];
        if (!(kab != 0.0) || !std::isfinite(kab)) {
            Jet<N> nan;
            nan.c.fill(std::numeric_limits<double>::quiet_NaN());
            nan.c[0] = A.c[0] + B.c[0];
            return nan;
        }
        // σ(τ) = s(x0 + τ) − s0 from G(σ) = U_a'(s0 + σ) − U_b'(x0 − s0 + τ − σ) = 0,
        // Newton on jets with the constant slope ka + kb: one more order per step.
        const Jet<N> tau = Jet<N>::variable(0.0);
        Jet<N> sigma;
        for (int it = 0; it <= N; ++it) {
            Jet<N> g = compose(dA, sigma) - compose(dB, tau - sigma);
            g.c[0] = 0.0;
            sigma += g * (-1.0 / kab);
            sigma.c[0] = 0.0;
        }
        // Envelope theorem: F(x0 + τ) = U_b'(x0 − s0 + τ − σ); U's coefficients integrate F.
        const Jet<N> F = compose(dB, tau - sigma);
        Jet<N> u;
        u.c[0] = A.c[0] + B.c[0];
        for (int k = 1; k <= N; ++k)
            u.c[k] = F.c[k - 1] / k;
        // The series above is in x about x0; the caller's jet may be any function of its own
        // variable.
        return compose(u, xin);
    }

    ElementPtr m_a, m_b;
    double m_ca, m_cb;
    std::string m_path;
    std::string m_unit;
    double m_s0 = 0;    ///< node position at x = 0
    double m_ratio = 0; ///< ds/dx at x = 0: kb / (ka + kb)
};

} // namespace

ElementPtr makeSeries(const ElementData& e, const ElementContext& ctx, const std::string& path) {
    if (e.children.size() != 2)
        throw DesignError(path + ".elements", "a series chain needs exactly two elements, got " +
                                                  std::to_string(e.children.size()));
    ElementPtr a = makeElement(e.children[0], ctx, path + ".elements[0]");
    ElementPtr b = makeElement(e.children[1], ctx, path + ".elements[1]");
    const std::string unit = ctx.coordinate == Coordinate::Rotation ? "N·m/rad" : "N/m";
    return std::make_shared<Series>(std::move(a), e.children[0].center, std::move(b),
                                    e.children[1].center, path, unit);
}

} // namespace isolab::elements
