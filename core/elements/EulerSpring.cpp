// euler_spring: n pin-ended columns in the post-buckled regime, exact elastica (SPEC §1.1).
//
// With the elliptic modulus k of the deflected column (sin(α/2) = k, α the end slope) and
// m = k², K(m), E(m) the complete elliptic integrals and D(m) = (K − E)/m:
//   axial load          P(m)  = 4 K² EI / L²
//   end shortening      Δ(m)  = L (2 − 2E/K) = 2 L m D / K
//   bending energy      Uc(m) = 8 EI K (E − (1 − m) K) / L = 8 EI K m (K − D) / L
// Everything is written with D so that nothing cancels as m → 0 (Δ → 0): there K → π/2,
// D → π/4, P → P_cr = π² EI / L² and dP/dΔ → P_cr / (2L).
//
// The payload sits on top: local end shortening Δ = Δ0 − x, U(x) = n (Uc(Δ) − Uc(Δ0)), so
// F = dU/dx = −n P(Δ) (the columns push the payload up) and K = n dP/dΔ.
//
// Jets: for a point x0 we solve m* with Δ(m*) = Δ0 − x0 (TOMS 748), take the Taylor series of
// K(m), D(m) about m* (hypergeometric power series for m* ≤ ½, where it converges fast and has
// no cancellation; the exact coefficient recurrence of the Legendre ODEs above ½, where the
// division by m(1 − m) is harmless), invert Δ(m) as a jet by Newton on jets, compose P with
// it and integrate once: U's coefficients come from F's, so F = −nP holds to the last digit.
#include "elements/Elements.hpp"
#include "numerics/Format.hpp"
#include "elements/ParamValues.hpp"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <boost/math/special_functions/ellint_d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace isolab::elements {
namespace {

/// Largest parameter m = k² used: K(m) is still finite in double precision and Δ/L ≈ 1.89.
constexpr double kMaxM = 1.0 - 1e-15;
/// Below this m the power series about 0 is used for the Taylor coefficients.
constexpr double kSeriesLimit = 0.5;

// Carlson's integrals in double precision: Boost's default promotes them to long double (x87),
// which made the elliptic integrals most of an Euler spring's cost (the statics of the
// euler-spring example spent 57 % of its time there) for digits beyond double's anyway.
using DoublePolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;

struct EllipticKD {
    double K, D;
};

EllipticKD ellipticKD(double m) {
    if (m <= 0.0)
        return {std::numbers::pi / 2, std::numbers::pi / 4};
    const double k = std::sqrt(m);
    return {boost::math::ellint_1(k, DoublePolicy()), boost::math::ellint_d(k, DoublePolicy())};
}

/// Δ/L as a function of m.
double shorteningRatio(const EllipticKD& e, double m) { return 2.0 * m * e.D / e.K; }
double shorteningRatio(double m) { return shorteningRatio(ellipticKD(m), m); }

/// d(Δ/L)/dm. With E = K − mD, K' = (K − D)/(2(1 − m)) and E' = −D/2 (Legendre), Δ/L =
/// 2(1 − E/K) has the derivative [DK + (K − mD)(K − D)/(1 − m)]/K²: a sum of positive terms,
/// 1 at m = 0.
double shorteningSlope(const EllipticKD& e, double m) {
    return (e.D * e.K + (e.K - m * e.D) * (e.K - e.D) / (1.0 - m)) / (e.K * e.K);
}

/// Taylor coefficients of K(m0 + t) and D(m0 + t) in t.
template <int N> void ellipticSeries(double m0, Jet<N>& K, Jet<N>& D) {
    K = Jet<N>();
    D = Jet<N>();
    if (m0 <= kSeriesLimit) {
        // K = π/2 Σ a_n mⁿ, a_n = ((½)_n / n!)²; D = π/4 Σ d_n mⁿ, d_n = (3/2)_n (½)_n /
        // ((2)_n n!) (D = π/4 ₂F₁(3/2, ½; 2; m)). The coefficient of t^j of f(m0 + t) is
        // Σ_n f_n C(n, j) m0^(n−j); b[j] carries C(n, j) m0^(n−j) from n to n + 1.
        std::array<double, N + 1> b{};
        b[0] = 1.0;
        double a = 1.0, d = 1.0;
        for (int n = 0; n < 2000; ++n) {
            double largest = 0.0;
            for (int j = 0; j <= N; ++j) {
                K.c[j] += a * b[j];
                D.c[j] += d * b[j];
                // Every coefficient of both series is positive: relative size of the terms.
                largest = std::max({largest, a * b[j] / (K.c[j] + 1e-300),
                                    d * b[j] / (D.c[j] + 1e-300)});
            }
            if (n > N && largest < 1e-18)
                break;
            for (int j = N; j >= 1; --j)
                b[j] = m0 * b[j] + b[j - 1];
            b[0] *= m0;
            const double nn = n;
            a *= ((nn + 0.5) / (nn + 1.0)) * ((nn + 0.5) / (nn + 1.0));
            d *= (nn + 1.5) * (nn + 0.5) / ((nn + 2.0) * (nn + 1.0));
        }
        K *= std::numbers::pi / 2;
        D *= std::numbers::pi / 4;
        return;
    }
    // Legendre's equations 2m E' = E − K and 2m(1 − m) K' = E − (1 − m) K, coefficient by
    // coefficient with m = m0 + t (m(1 − m) = A + B t − t²).
    const double k = std::sqrt(m0);
    Jet<N> E;
    K.c[0] = boost::math::ellint_1(k, DoublePolicy());
    E.c[0] = boost::math::ellint_2(k, DoublePolicy());
    const double A = m0 * (1.0 - m0), B = 1.0 - 2.0 * m0;
    for (int j = 0; j < N; ++j) {
        const double km1 = j >= 1 ? K.c[j - 1] : 0.0;
        E.c[j + 1] = ((1.0 - 2.0 * j) * E.c[j] - K.c[j]) / (2.0 * m0 * (j + 1));
        K.c[j + 1] = (E.c[j] - (1.0 - m0) * K.c[j] + km1 - 2.0 * B * j * K.c[j] +
                      2.0 * (j - 1) * km1) /
                     (2.0 * A * (j + 1));
    }
    D = (K - E) / (Jet<N>::variable(m0));
}

std::string fmt(double v) { return formatNumber(v); }

class EulerSpring : public Element {
public:
    EulerSpring(int n, double l, double ei, double delta0)
        : m_n(n), m_l(l), m_ei(ei), m_delta0(delta0), m_maxDelta(l * shorteningRatio(kMaxM)) {
        m_u0 = columnEnergy(solveM(delta0));
    }

    double energy(double x) const override {
        const double delta = m_delta0 - x;
        if (!(delta >= 0.0 && delta < m_maxDelta))
            return std::numeric_limits<double>::quiet_NaN();
        return m_n * (columnEnergy(solveM(delta)) - m_u0);
    }
    Jet2 energy(const Jet2& x) const override { return jetEnergy(x); }
    Jet6 energy(const Jet6& x) const override { return jetEnergy(x); }

    Domain domain() const override {
        return {m_delta0 - m_maxDelta, m_delta0, "precompression",
                "the column end shortening (precompression − (q − center)) must stay between 0 "
                "(straight column) and about 2·length (folded)"};
    }

private:
    /// m with Δ(m) = delta (0 ≤ delta < m_maxDelta). Newton on Δ/L(m) with its exact slope,
    /// safeguarded (rtsafe): a bisection of the bracket instead of any step that would leave it
    /// or would not halve the previous one. Δ/L ≈ m + m²/8 for small m and 2 − 2/K(m) with
    /// K ≈ ½ ln(16/(1 − m)) near m = 1, which give the start: 3–5 evaluations where the
    /// bracketing solver took ~10.
    double solveM(double delta) const {
        if (delta <= 0.0)
            return 0.0;
        const double target = delta / m_l;
        double lo = 0.0, hi = kMaxM;
        double m = target <= 1.0 ? target / (1.0 + target / 8.0)
                                 : 1.0 - 16.0 * std::exp(-4.0 / std::max(2.0 - target, 1e-3));
        m = std::clamp(m, 0.0, kMaxM);
        double dx = hi - lo, dxOld = dx;
        for (int it = 0; it < 200; ++it) {
            const EllipticKD e = ellipticKD(m);
            const double g = shorteningRatio(e, m) - target, slope = shorteningSlope(e, m);
            if (g == 0.0)
                return m;
            (g < 0.0 ? lo : hi) = m;
            const bool outside = ((m - hi) * slope - g) * ((m - lo) * slope - g) > 0.0;
            if (outside || std::abs(2.0 * g) > std::abs(dxOld * slope)) {
                dxOld = dx;
                dx = 0.5 * (hi - lo);
                m = lo + dx;
            } else {
                dxOld = dx;
                dx = g / slope;
                m -= dx;
            }
            if (std::abs(dx) <= 2 * std::numeric_limits<double>::epsilon() * m || !(hi > lo))
                return m;
        }
        return m;
    }

    /// Uc(m) of one column.
    double columnEnergy(double m) const {
        const EllipticKD e = ellipticKD(m);
        return 8.0 * m_ei * e.K * m * (e.K - e.D) / m_l;
    }

    template <int N> Jet<N> jetEnergy(const Jet<N>& x) const {
        const double delta = m_delta0 - x.c[0];
        if (!(delta >= 0.0 && delta < m_maxDelta)) {
            Jet<N> nan;
            nan.c.fill(std::numeric_limits<double>::quiet_NaN());
            return nan;
        }
        const double m0 = solveM(delta);
        Jet<N> K, D;
        ellipticSeries(m0, K, D);
        const Jet<N> m = Jet<N>::variable(m0);
        const Jet<N> deltaOfM = 2.0 * m_l * m * D / K;
        const Jet<N> loadOfM = (4.0 * m_ei / (m_l * m_l)) * K * K;

        // Invert Δ(m0 + t) = Δ0 − x for t(τ): Newton on jets with the constant slope Δ'(m0)
        // gains one order per step.
        const Jet<N> target = m_delta0 - x; // its constant term is delta, ignored below
        const double slope = deltaOfM.c[1];
        Jet<N> t;
        for (int it = 0; it <= N; ++it) {
            Jet<N> r = compose(deltaOfM, t) - target;
            r.c[0] = 0.0;
            t -= r * (1.0 / slope);
            t.c[0] = 0.0;
        }
        // dU/dτ = −n P · dx/dτ, then integrate term by term.
        const Jet<N> dudtau = (-static_cast<double>(m_n)) * compose(loadOfM, t) * differentiate(x);
        Jet<N> u;
        u.c[0] = m_n * (columnEnergy(m0) - m_u0);
        for (int k = 1; k <= N; ++k)
            u.c[k] = dudtau.c[k - 1] / k;
        return u;
    }

    int m_n;
    double m_l, m_ei, m_delta0;
    double m_maxDelta; ///< largest end shortening representable (≈ 1.89 L)
    double m_u0 = 0;   ///< Uc(Δ0), so that U(0) = 0
};

} // namespace

ElementPtr makeEulerSpring(const ElementData& e, const ElementContext&, const std::string& path) {
    const ParamValues p(e);
    const double l = p["length"];
    const double delta0 = p["precompression"];
    const double maxDelta = l * shorteningRatio(kMaxM);
    if (!(delta0 < maxDelta))
        throw DesignError(path + ".precompression",
                          "must stay below about 2·length (" + fmt(maxDelta) +
                              " m, the column folded flat), got " + fmt(delta0));
    return std::make_shared<EulerSpring>(p.integer("count"), l, p["flexural_rigidity"], delta0);
}

} // namespace isolab::elements
