// The Euler spring against the elliptic-integral elastica and an independent RK4 elastica,
// and a balanced Euler spring carrying its load.
#include "ElementTestSupport.h"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <array>

using namespace isolab;
using namespace isolab::elementtest;

namespace {

/// One column of the pinned-pinned elastica by RK4, independent of elliptic integrals:
/// θ'' = −sin θ in σ = λs from the pin (θ = α, θ' = 0) to the midpoint θ = 0 at σ*; then
/// λ = 2σ*/L, P = EI λ², Δ = L − (2/λ)∫cos θ dσ, bending energy EI λ ∫θ'² dσ.
struct Elastica {
    double load, shortening, energy;
};
Elastica elasticaRk4(double alpha, double l, double ei) {
    // State: θ, ω = dθ/dσ, C = ∫cos θ, W = ∫ω².
    using State = std::array<double, 4>;
    auto rhs = [](const State& s) { return State{s[1], -std::sin(s[0]), std::cos(s[0]), s[1] * s[1]}; };
    auto step = [&](const State& s, double h) {
        auto add = [](const State& a, const State& b, double f) {
            return State{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2], a[3] + f * b[3]};
        };
        const State k1 = rhs(s), k2 = rhs(add(s, k1, h / 2)), k3 = rhs(add(s, k2, h / 2)),
                    k4 = rhs(add(s, k3, h));
        State r;
        for (int i = 0; i < 4; ++i)
            r[i] = s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        return r;
    };
    State s{alpha, 0, 0, 0};
    const double h = 1e-4;
    double sigma = 0;
    while (true) {
        const State n = step(s, h);
        if (n[0] <= 0) {
            // Locate θ = 0 inside the last step by bisection on the step length.
            double lo = 0, hi = h;
            for (int i = 0; i < 60; ++i) {
                const double mid = 0.5 * (lo + hi);
                (step(s, mid)[0] > 0 ? lo : hi) = mid;
            }
            const double last = 0.5 * (lo + hi);
            s = step(s, last);
            sigma += last;
            break;
        }
        s = n;
        sigma += h;
    }
    const double lambda = 2 * sigma / l;
    return {ei * lambda * lambda, l - 2 / lambda * s[2], ei * lambda * s[3]};
}

ElementPtr euler(double l, double ei, double delta0, int n = 1) {
    ElementData e = defaultElement("euler_spring");
    e.numbers = {{"count", n}, {"length", l}, {"flexural_rigidity", ei}, {"precompression", delta0}};
    return makeElement(e, translation(), "original[0]");
}

} // namespace

class TestElementsEuler : public QObject {
    Q_OBJECT
private slots:
    void eulerSpringElasticFormulas() {
        const double l = 0.2, ei = 0.8, pcr = kPi * kPi * ei / (l * l);
        // At modulus k: Δ and P from the elliptic integrals; the element set to that Δ0 must
        // give F = −P, and dUc/dΔ = P numerically along the parametrization in k.
        for (double k : {0.05, 0.3, 0.6, 0.8, 0.95}) {
            const double K = boost::math::ellint_1(k), E = boost::math::ellint_2(k);
            const double delta = l * (2 - 2 * E / K);
            const double p = 4 * K * K * ei / (l * l);
            const ElementPtr el = euler(l, ei, delta, 2);
            const Jet2 j = el->energy(Jet2::variable(0.0));
            QVERIFY2(near(j.c[1], -2 * p, 1e-11 * p),
                     qPrintable("k = " + num(k) + ": F = " + num(j.c[1]) + ", −nP = " +
                                num(-2 * p)));
            auto uc = [&](double kk) {
                const double KK = boost::math::ellint_1(kk), EE = boost::math::ellint_2(kk);
                return 8 * ei * KK * (EE - (1 - kk * kk) * KK) / l;
            };
            auto dl = [&](double kk) {
                return l * (2 - 2 * boost::math::ellint_2(kk) / boost::math::ellint_1(kk));
            };
            const double dudk = derivative(uc, k, 1e-3), dddk = derivative(dl, k, 1e-3);
            QVERIFY2(near(dudk / dddk, p, 1e-8 * p),
                     qPrintable("dUc/dΔ = " + num(dudk / dddk) + ", P = " + num(p)));
            // The element's own energy: U(Δ0 − x) − U(Δ0) with U(Δ = 0) = 0.
            QVERIFY(near(-el->energy(delta), 2 * uc(k), 1e-11 * uc(k) + 1e-300));
            // Stiffness K = n dP/dΔ = n (dP/dk)/(dΔ/dk).
            auto pk = [&](double kk) {
                const double KK = boost::math::ellint_1(kk);
                return 4 * KK * KK * ei / (l * l);
            };
            const double kk = 2 * derivative(pk, k, 1e-3) / dddk;
            QVERIFY2(near(2 * j.c[2], kk, 1e-7 * kk),
                     qPrintable("K = " + num(2 * j.c[2]) + " vs " + num(kk)));
        }
        // Δ → 0: load → P_cr and stiffness → P_cr/(2L), finite at the straight column.
        for (double ratio : {1e-3, 1e-6, 1e-10}) {
            const ElementPtr el = euler(l, ei, ratio * l);
            const Jet6 j = el->energy(Jet6::variable(0.0));
            QVERIFY2(near(-j.c[1], pcr * (1 + ratio / 2), pcr * (2 * ratio * ratio + 1e-14)),
                     qPrintable(num(-j.c[1] / pcr - 1)));
            QVERIFY2(near(2 * j.c[2], pcr / (2 * l), pcr / (2 * l) * 3 * ratio),
                     qPrintable(num(2 * j.c[2] / (pcr / (2 * l)) - 1)));
            QVERIFY(std::isfinite(j.c[6]));
        }
        const ElementPtr el = euler(l, ei, 0.01);
        const Jet2 straight = el->energy(Jet2::variable(0.01)); // exactly straight
        QVERIFY(near(-straight.c[1], pcr, 1e-12 * pcr));
        QVERIFY(near(2 * straight.c[2], pcr / (2 * l), 1e-12 * pcr / l));
    }

    void eulerSpringAgainstRk4Elastica() {
        const double l = 0.15, ei = 0.3;
        for (double alphaDeg : {10.0, 40.0, 80.0, 120.0, 150.0}) {
            const double alpha = alphaDeg * kPi / 180;
            const Elastica e = elasticaRk4(alpha, l, ei);
            const ElementPtr el = euler(l, ei, e.shortening);
            const Jet2 j = el->energy(Jet2::variable(0.0));
            QVERIFY2(near(-j.c[1], e.load, 1e-9 * e.load),
                     qPrintable("α = " + num(alphaDeg) + ": P = " + num(-j.c[1]) + ", RK4 " +
                                num(e.load)));
            QVERIFY2(near(-el->energy(e.shortening), e.energy, 1e-8 * e.energy),
                     qPrintable("α = " + num(alphaDeg) + ": U = " + num(-el->energy(e.shortening)) +
                                ", RK4 " + num(e.energy)));
            // Stiffness against the RK4 secant between neighbouring shapes.
            const Elastica a = elasticaRk4(alpha - 1e-3, l, ei), b = elasticaRk4(alpha + 1e-3, l, ei);
            const double kNum = (b.load - a.load) / (b.shortening - a.shortening);
            QVERIFY2(near(2 * j.c[2], kNum, 1e-5 * std::abs(kNum)),
                     qPrintable("K = " + num(2 * j.c[2]) + ", RK4 secant " + num(kNum)));
        }
        // The small-Δ series P ≈ P_cr (1 + Δ/(2L) + 9/32 (Δ/L)²) (from the elliptic expansions).
        const double pcr = kPi * kPi * ei / (l * l);
        for (double r : {1e-3, 1e-2}) {
            const ElementPtr el = euler(l, ei, r * l);
            const double p = -el->energy(Jet2::variable(0.0)).c[1];
            QVERIFY2(near(p, pcr * (1 + r / 2 + 9.0 / 32 * r * r), pcr * r * r * r),
                     qPrintable(num(p / pcr - 1 - r / 2)));
        }
        // Both Taylor-series regimes (m ≤ ½ by power series, m > ½ by recurrence) and their
        // seam: the jets against numerical derivatives.
        for (double d0 : {0.01 * l, 0.5 * l, 0.55 * l, 0.6 * l, 1.0 * l, 1.6 * l}) {
            const ElementPtr el2 = euler(l, ei, d0, 3);
            checkDerivatives(*el2, points(-0.01 * l, 0.01 * l), 3e-5 * l,
                             "euler Δ0/L = " + num(d0 / l));
        }
    }

    void eulerSpringBalanceCarriesTheLoad() {
        Design d = baseDesign(52);
        d.range = {-0.002, 0.002};
        ElementData e = defaultElement("euler_spring");
        e.numbers = {{"count", 1}, {"length", 0.1}, {"flexural_rigidity", 0.5}};
        e.balance.insert("precompression");
        d.original.push_back(e);
        const Model m = Model::build(d);
        QVERIFY(m.balanced().has_value());
        QVERIFY(near(m.eval(Group::Total, 0.0).F, 0.0, 1e-9 * 52 * 9.81));
        const double delta0 = m.balanced()->second;
        QVERIFY(delta0 > 0.002 && delta0 < 0.02);
        // fn from K = dP/dΔ ≈ P_cr/(2L)(…): low compared with the load.
        const double k = m.eval(Group::Total, 0.0).K;
        QVERIFY(k > 0 && k < 52 * 9.81 / 0.1);
    }
};

QTEST_APPLESS_MAIN(TestElementsEuler)
#include "test_elements_euler.moc"
