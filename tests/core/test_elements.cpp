// Every element of SPEC §1.1 against closed forms or an independent computation: derivatives of
// every type against numerical differences of its own energy, jets against doubles, and the
// textbook results (Carrella QZS, air spring, LaCoste, Euler elastica, series stiffness,
// magnets), plus bad input naming element and parameter.
#include "model/Catalogue.hpp"
#include "model/Model.hpp"

#include <QtTest>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>
#include <vector>

using namespace isolab;

namespace {

constexpr double kPi = std::numbers::pi;

/// Ridders' extrapolated central difference (Numerical Recipes dfridr): an independent,
/// accurate numerical derivative (relative error ~1e-10 for smooth functions).
double derivative(const std::function<double(double)>& f, double x, double h) {
    constexpr int ntab = 10;
    constexpr double con = 1.4, con2 = con * con;
    double a[ntab][ntab];
    a[0][0] = (f(x + h) - f(x - h)) / (2 * h);
    double best = a[0][0], err = 1e300;
    for (int i = 1; i < ntab; ++i) {
        h /= con;
        a[0][i] = (f(x + h) - f(x - h)) / (2 * h);
        double fac = con2;
        for (int j = 1; j <= i; ++j) {
            a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1);
            fac *= con2;
            const double e =
                std::max(std::abs(a[j][i] - a[j - 1][i]), std::abs(a[j][i] - a[j - 1][i - 1]));
            if (e <= err) {
                err = e;
                best = a[j][i];
            }
        }
        if (std::abs(a[i][i] - a[i - 1][i - 1]) >= 2 * err)
            break;
    }
    return best;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

QString num(double v) { return QString::number(v, 'g', 15); }

ElementContext translation(double mass = 10) {
    ElementContext c;
    c.mass = mass;
    return c;
}
ElementContext rotation(double mass = 10, double arm = 0.3) {
    ElementContext c;
    c.mass = mass;
    c.coordinate = Coordinate::Rotation;
    c.arm = arm;
    return c;
}

/// A default element of the type, made buildable (no "balance").
ElementData buildable(const std::string& type) {
    ElementData e = defaultElement(type);
    if (type == "linear_spring") {
        e.balance.clear();
        e.numbers["preload"] = 50;
    }
    return e;
}

/// Checks, at every point: U from double, Jet2 and Jet6 agree; F = dU/dx and K = dF/dx
/// numerically; Jet6's third and fourth coefficients against differences of K (unless
/// `numericalElement`, whose own derivatives are differences); a non-trivial input jet is
/// composed correctly.
void checkDerivatives(const Element& el, const std::vector<double>& xs, double h,
                      const QString& what, bool numericalElement = false) {
    double uScale = 0, fScale = 0, kScale = 0, k1Scale = 0, k2Scale = 0;
    for (double x : xs) {
        const Jet6 j = el.energy(Jet6::variable(x));
        uScale = std::max(uScale, std::abs(j.c[0]));
        fScale = std::max(fScale, std::abs(j.c[1]));
        kScale = std::max(kScale, std::abs(2 * j.c[2]));
        k1Scale = std::max(k1Scale, std::abs(6 * j.c[3]));
        k2Scale = std::max(k2Scale, std::abs(24 * j.c[4]));
    }
    const double span = xs.back() - xs.front();
    fScale += uScale / span + 1e-300;
    kScale += fScale / span;
    k1Scale += kScale / span;
    k2Scale += k1Scale / span;
    for (double x : xs) {
        const double u = el.energy(x);
        const Jet2 j2 = el.energy(Jet2::variable(x));
        const Jet6 j6 = el.energy(Jet6::variable(x));
        const QString at = what + " at x = " + num(x);
        QVERIFY2(std::isfinite(u) && std::isfinite(j2.c[2]) && std::isfinite(j6.c[4]),
                 qPrintable(at + ": not finite"));
        QVERIFY2(near(u, j2.c[0], 1e-12 * uScale + 1e-300) && near(u, j6.c[0], 1e-12 * uScale),
                 qPrintable(at + ": U double/Jet2/Jet6 " + num(u) + " " + num(j2.c[0]) + " " +
                            num(j6.c[0])));
        QVERIFY2(near(j2.c[1], j6.c[1], 1e-10 * fScale),
                 qPrintable(at + ": F Jet2/Jet6 " + num(j2.c[1]) + " " + num(j6.c[1])));
        QVERIFY2(near(j2.c[2], j6.c[2], 1e-10 * kScale),
                 qPrintable(at + ": K Jet2/Jet6 " + num(2 * j2.c[2]) + " " + num(2 * j6.c[2])));

        const double fNum = derivative([&](double v) { return el.energy(v); }, x, h);
        QVERIFY2(near(j2.c[1], fNum, 1e-7 * fScale),
                 qPrintable(at + ": F = " + num(j2.c[1]) + ", numerical dU/dx = " + num(fNum)));
        const double kNum =
            derivative([&](double v) { return el.energy(Jet2::variable(v)).c[1]; }, x, h);
        QVERIFY2(near(2 * j2.c[2], kNum, 1e-7 * kScale),
                 qPrintable(at + ": K = " + num(2 * j2.c[2]) + ", numerical dF/dx = " +
                            num(kNum)));
        if (!numericalElement) {
            const double k1Num = derivative(
                [&](double v) { return 2 * el.energy(Jet2::variable(v)).c[2]; }, x, h);
            QVERIFY2(near(6 * j6.c[3], k1Num, 1e-6 * k1Scale),
                     qPrintable(at + ": U''' = " + num(6 * j6.c[3]) + ", numerical " +
                                num(k1Num)));
            const double k2Num = derivative(
                [&](double v) { return 6 * el.energy(Jet6::variable(v)).c[3]; }, x, h);
            QVERIFY2(near(24 * j6.c[4], k2Num, 1e-5 * k2Scale),
                     qPrintable(at + ": U'''' = " + num(24 * j6.c[4]) + ", numerical " +
                                num(k2Num)));
        }
        // A general input jet (x0 + t + 0.3 t² − 0.2 t³) is the composition of the series.
        Jet6 in = Jet6::variable(x);
        in.c[2] = 0.3;
        in.c[3] = -0.2;
        const Jet6 general = el.energy(in);
        const Jet6 composed = compose(j6, in);
        for (int k = 0; k <= 6; ++k) {
            const double tol = 1e-9 * (uScale + fScale + kScale + k1Scale + k2Scale);
            QVERIFY2(near(general.c[k], composed.c[k], numericalElement ? 1e3 * tol : tol),
                     qPrintable(at + ": general jet coefficient " + QString::number(k)));
        }
    }
}

/// 13 points spread over [a, b], off any round grid.
std::vector<double> points(double a, double b) {
    std::vector<double> xs;
    for (int i = 0; i < 13; ++i)
        xs.push_back(a + (i + 0.37) * (b - a) / 13.0);
    return xs;
}

Design baseDesign(double mass = 10) {
    Design d;
    d.payload.mass = mass;
    d.range = {-0.02, 0.02};
    return d;
}

/// Expects Model::build to throw a DesignError whose path is `path`.
void expectError(const Design& d, const QString& path) {
    try {
        (void)Model::build(d);
        QFAIL(qPrintable("expected DesignError at " + path));
    } catch (const DesignError& e) {
        QVERIFY2(QString::fromStdString(e.path()) == path,
                 qPrintable("expected path " + path + ", got " + QString::fromStdString(e.path()) +
                            " (" + QString::fromStdString(e.message()) + ")"));
        QVERIFY(!e.message().empty());
    }
}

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

class TestElements : public QObject {
    Q_OBJECT
private slots:
    void everyTypeDerivativesAgree() {
        QCOMPARE(elementCatalogue().size(), std::size_t(12));
        for (const auto& type : elementCatalogue()) {
            const bool rot = type.type == "zero_length_spring";
            const ElementContext ctx = rot ? rotation() : translation();
            const ElementPtr el = makeElement(buildable(type.type), ctx, "original[0]");
            const Domain dom = el->domain();
            const double r = rot ? 0.5 : 0.03;
            const double a = std::max(-r, dom.lo), b = std::min(r, dom.hi);
            const double w = b - a;
            checkDerivatives(*el, points(a + 0.1 * w, b - 0.1 * w), r * 3e-3,
                             QString::fromStdString(type.type), type.type == "expression");
        }
        // The same in rotation for the elements that change form there.
        for (const char* t : {"pendulum", "inverted_pendulum", "linear_spring"}) {
            const ElementPtr el = makeElement(buildable(t), rotation(), "original[0]");
            checkDerivatives(*el, points(-0.8, 0.8), 1e-3, QString(t) + " (rotation)");
        }
    }

    void obliqueSpringsStiffnessAtZero() {
        ElementData e = defaultElement("oblique_springs");
        e.numbers = {{"count", 3}, {"stiffness", 1500}, {"free_length", 0.12}, {"span", 0.05}};
        const ElementPtr el = makeElement(e, translation(), "added[0]");
        const double k0 = 3 * 1500 * (1 - 0.12 / 0.05);
        QVERIFY(near(2 * el->energy(Jet2::variable(0.0)).c[2], k0, 1e-12 * std::abs(k0)));
        // Away from 0: F = n k q (1 − L0/√(q² + a²)) from the geometry.
        const double q = 0.021;
        const double f = 3 * 1500 * q * (1 - 0.12 / std::hypot(q, 0.05));
        QVERIFY(near(el->energy(Jet2::variable(q)).c[1], f, 1e-12 * std::abs(f)));
    }

    void carrellaThreeSpringQzs() {
        // Vertical spring kv and two oblique springs ko, horizontal at q = 0 with length a and
        // free length L0: K(0) = kv + 2 ko (1 − L0/a) = 0 ⇔ ko/kv = γ/(2(1 − γ)), γ = a/L0.
        const double kv = 5000, l0 = 0.1, a = 0.07, gamma = a / l0;
        const double ko = kv * gamma / (2 * (1 - gamma));
        Design d = baseDesign(20);
        d.range = {-0.04, 0.04};
        ElementData s = defaultElement("linear_spring");
        s.numbers["stiffness"] = kv;
        d.original.push_back(s);
        ElementData o = defaultElement("oblique_springs");
        o.numbers = {{"count", 2}, {"stiffness", ko}, {"free_length", l0}, {"span", a}};
        d.added.push_back(o);
        const Model m = Model::build(d);
        QVERIFY(near(m.eval(Group::Total, 0.0).F, 0.0, 1e-9 * 20 * 9.81));
        QVERIFY2(std::abs(m.eval(Group::Total, 0.0).K) < 1e-9 * kv,
                 qPrintable(num(m.eval(Group::Total, 0.0).K)));
        // Carrella's non-dimensional force f = x̂ + 2α x̂ (1 − 1/√(x̂² + γ²)), x̂ = q/L0,
        // α = ko/kv, in units of kv L0 (weight carried by the preload): hardening, quartic well.
        for (double q : {-0.03, -0.01, 0.005, 0.02, 0.035}) {
            const double xh = q / l0, alpha = ko / kv;
            const double f = kv * l0 * (xh + 2 * alpha * xh * (1 - 1 / std::hypot(xh, gamma)));
            const PointValue v = m.eval(Group::Total, q);
            QVERIFY2(near(v.F, f, 1e-10 * kv * l0), qPrintable(num(v.F) + " vs " + num(f)));
            QVERIFY(v.K > 0);
        }
        const Jet6 j = m.jet(Group::Total, 0.0);
        QVERIFY(std::abs(j.c[3]) < 1e-6 * kv / l0); // symmetric
        QVERIFY(j.c[4] > 0);                        // stable quartic well
    }

    void airSpringStiffnessAtZero() {
        ElementData e = defaultElement("air_spring");
        e.numbers = {{"area", 0.012}, {"volume", 0.004}, {"pressure", 4e5}, {"ambient", 101325},
                     {"polytropic", 1.3}};
        const ElementPtr el = makeElement(e, translation(), "original[0]");
        const double k0 = 1.3 * 4e5 * 0.012 * 0.012 / 0.004;
        QVERIFY(near(2 * el->energy(Jet2::variable(0.0)).c[2], k0, 1e-12 * k0));
        // Up-force (p0 (V0/V)^n − pa) Ae = −F.
        const double q = 0.03;
        const double up = (4e5 * std::pow(0.004 / (0.004 + 0.012 * q), 1.3) - 101325) * 0.012;
        QVERIFY(near(-el->energy(Jet2::variable(q)).c[1], up, 1e-12 * up));
        // Isothermal n = 1 (the logarithmic branch).
        e.numbers["polytropic"] = 1.0;
        const ElementPtr iso = makeElement(e, translation(), "original[0]");
        QVERIFY(near(2 * iso->energy(Jet2::variable(0.0)).c[2], 4e5 * 0.012 * 0.012 / 0.004,
                     1e-9 * k0));
    }

    void invertedPendulumWithTorsionSpring() {
        // Rotation, horizontal orientation: only the inverted pendulum's weight acts.
        // K = kt − mp g l, A = M arm² + mp l²; with the bob as the only mass (M → the payload
        // itself at the pendulum's end, mp = M, arm = l) ω² = (kt − m g l)/(2 m l²) would double
        // count, so the general form is checked with separate payload and bob.
        const double m = 3, mp = 2, l = 0.4, arm = 0.25, g = 9.81, kt = 40;
        Design d = baseDesign(m);
        d.payload.coordinate = Coordinate::Rotation;
        d.payload.orientation = Orientation::Horizontal;
        d.payload.arm = arm;
        d.range = {-0.3, 0.3};
        ElementData t = defaultElement("linear_spring");
        t.balance.clear();
        t.numbers = {{"stiffness", kt}, {"preload", 0}};
        d.original.push_back(t);
        ElementData ip = defaultElement("inverted_pendulum");
        ip.numbers = {{"mass", mp}, {"length", l}};
        d.added.push_back(ip);
        const Model model = Model::build(d);
        const double k = model.eval(Group::Total, 0.0).K;
        QVERIFY(near(k, kt - mp * g * l, 1e-12 * kt));
        const double omega2 = k / model.inertia(0.0);
        QVERIFY(near(omega2, (kt - mp * g * l) / (m * arm * arm + mp * l * l), 1e-12 * omega2));
        // The bob is the payload: tiny payload mass, the formula of the brief.
        d.payload.mass = 1e-12;
        const Model bob = Model::build(d);
        const double w2 = bob.eval(Group::Total, 0.0).K / bob.inertia(0.0);
        QVERIFY(near(w2, (kt - mp * g * l) / (mp * l * l), 1e-9 * w2));
        // Exact potential at an angle: U = ½ kt θ² − mp g l (1 − cos θ).
        const double th = 0.2;
        QVERIFY(near(model.energy(Group::Total, th),
                     0.5 * kt * th * th - mp * g * l * (1 - std::cos(th)), 1e-12));
    }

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

    void lacosteNeutralAndTilted() {
        const double mass = 2, arm = 0.3, g = 9.81, a = 0.25, b = 0.2;
        const double k = mass * g * arm / (a * b);
        Design d = baseDesign(mass);
        d.payload.coordinate = Coordinate::Rotation;
        d.payload.orientation = Orientation::Vertical;
        d.payload.arm = arm;
        d.range = {-0.6, 0.6};
        ElementData z = defaultElement("zero_length_spring");
        z.numbers = {{"stiffness", k}, {"free_length", 0}, {"anchor_radius", a},
                     {"anchor_tilt", 0}, {"attach_radius", b}};
        d.original.push_back(z);
        const Model neutral = Model::build(d);
        for (double th = -0.55; th <= 0.55; th += 0.05) {
            const PointValue v = neutral.eval(Group::Total, th);
            QVERIFY2(std::abs(v.F) < 1e-12 * mass * g * arm, qPrintable(num(v.F)));
            QVERIFY(std::abs(v.K) < 1e-12 * mass * g * arm);
        }
        // Small tilt β and a slightly stiffer spring: equilibrium θe by bisection on the total
        // force, then ω² = g sin β / (l cos(θe + β)).
        const double beta = 0.03;
        z.numbers["anchor_tilt"] = beta;
        z.numbers["stiffness"] = 1.01 * k;
        d.original[0] = z;
        const Model tilted = Model::build(d);
        double lo = -0.55, hi = 0.55;
        const double flo = tilted.eval(Group::Total, lo).F;
        QVERIFY(flo * tilted.eval(Group::Total, hi).F < 0);
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            ((tilted.eval(Group::Total, mid).F > 0) == (flo > 0) ? lo : hi) = mid;
        }
        const double te = 0.5 * (lo + hi);
        // Independent: cos θ = 1.01 cos(θ + β), i.e. tan θe = (1.01 cos β − 1)/(1.01 sin β).
        QVERIFY(near(te, std::atan((1.01 * std::cos(beta) - 1) / (1.01 * std::sin(beta))), 1e-12));
        const double omega2 = tilted.eval(Group::Total, te).K / tilted.inertia(te);
        const double expect = g * std::sin(beta) / (arm * std::cos(te + beta));
        QVERIFY2(near(omega2, expect, 1e-9 * expect),
                 qPrintable(num(omega2) + " vs " + num(expect)));
        QVERIFY(omega2 > 0);
    }

    void seriesOfTwoSprings() {
        ElementData s;
        s.type = "series";
        ElementData a = defaultElement("linear_spring"), b = a;
        a.balance.clear();
        b.balance.clear();
        a.numbers = {{"stiffness", 1000}, {"preload", 0}};
        b.numbers = {{"stiffness", 3000}, {"preload", 0}};
        s.children = {a, b};
        const ElementPtr el = makeElement(s, translation(), "original[0]");
        for (double q : {-0.02, 0.0, 0.013}) {
            const Jet6 j = el->energy(Jet6::variable(q));
            QVERIFY(near(j.c[0], 0.5 * 750 * q * q, 1e-12));
            QVERIFY(near(j.c[1], 750 * q, 1e-10));
            QVERIFY(near(2 * j.c[2], 750, 1e-9));
            QVERIFY(std::abs(j.c[3]) < 1e-9 && std::abs(j.c[6]) < 1e-9);
            QVERIFY(!el->internalInstability(q));
        }
        // With preloads the node still balances: F = k(q − q_rest), k = k1 k2/(k1 + k2), where
        // each spring's free position shifts by P/k.
        s.children[0].numbers["preload"] = 30;  // spring a rests at s = 0.03
        s.children[1].numbers["preload"] = -15; // spring b rests at y = −0.005
        const ElementPtr pre = makeElement(s, translation(), "original[0]");
        const double rest = 0.03 - 0.005;
        for (double q : {-0.01, 0.02, 0.04})
            QVERIFY(near(pre->energy(Jet2::variable(q)).c[1], 750 * (q - rest), 1e-9));
    }

    void seriesNonlinearAgainstIndependentSolve() {
        // Spring a (k = 2000) in series with a hardening polynomial b: solve the node by
        // bisection here and compare U, F and K = ka kb/(ka + kb).
        ElementData s;
        s.type = "series";
        ElementData a = defaultElement("linear_spring");
        a.balance.clear();
        a.numbers = {{"stiffness", 2000}, {"preload", 0}};
        ElementData b = defaultElement("polynomial");
        b.numbers = {{"k1", 500}, {"k2", 3e4}, {"k3", 4e6}, {"k5", 0}};
        s.children = {a, b};
        const ElementPtr el = makeElement(s, translation(), "original[0]");
        auto fb = [](double y) { return 500 * y + 3e4 * y * y + 4e6 * y * y * y; };
        auto kb = [](double y) { return 500 + 6e4 * y + 12e6 * y * y; };
        for (double q : {-0.03, -0.004, 0.011, 0.05}) {
            double lo = -1, hi = 1; // G(s) = 2000 s − fb(q − s), increasing in s
            for (int i = 0; i < 200; ++i) {
                const double mid = 0.5 * (lo + hi);
                (2000 * mid - fb(q - mid) < 0 ? lo : hi) = mid;
            }
            const double sn = 0.5 * (lo + hi), y = q - sn;
            const double u = 1000 * sn * sn + 250 * y * y + 1e4 * y * y * y + 1e6 * y * y * y * y;
            const double k = 2000 * kb(y) / (2000 + kb(y));
            const Jet2 j = el->energy(Jet2::variable(q));
            QVERIFY(near(j.c[0], u, 1e-12 * (std::abs(u) + 1e-3)));
            QVERIFY(near(j.c[1], fb(y), 1e-10 * (std::abs(fb(y)) + 1)));
            QVERIFY2(near(2 * j.c[2], k, 1e-10 * k), qPrintable(num(2 * j.c[2]) + " vs " + num(k)));
        }
        checkDerivatives(*el, points(-0.05, 0.05), 1e-4, "series (hardening)");
        // Nested: a series whose second element is itself a series.
        ElementData outer;
        outer.type = "series";
        outer.children = {b, s};
        const ElementPtr nested = makeElement(outer, translation(), "original[0]");
        checkDerivatives(*nested, points(-0.04, 0.04), 1e-4, "series (nested)");
    }

    void seriesUnstableInternalNode() {
        // Spring ka = 100 in series with a negative-stiffness polynomial kb = −120 (+ hardening):
        // ka + kb < 0, the condensed stiffness ka kb/(ka + kb) = 600 is positive, but the
        // massless node is unstable and must be reported.
        Design d = baseDesign(1);
        d.payload.orientation = Orientation::Horizontal;
        ElementData s;
        s.type = "series";
        ElementData a = defaultElement("linear_spring");
        a.balance.clear();
        a.numbers = {{"stiffness", 100}, {"preload", 0}};
        ElementData b = defaultElement("polynomial");
        b.numbers = {{"k1", -120}, {"k2", 0}, {"k3", 1e5}, {"k5", 0}};
        s.children = {a, b};
        d.original.push_back(s);
        const Model m = Model::build(d);
        const PointValue v = m.eval(Group::Total, 0.0);
        QVERIFY2(near(v.K, 600, 1e-9 * 600), qPrintable(num(v.K)));
        const auto reason = m.internalInstability(0.0);
        QVERIFY(reason.has_value());
        QVERIFY2(reason->find("original[0]") != std::string::npos &&
                     reason->find("unstable") != std::string::npos &&
                     reason->find("-20") != std::string::npos,
                 reason->c_str());
        // A stiff spring in series with the same element: ka + kb > 0, condensed negative.
        d.original[0].children[0].numbers["stiffness"] = 1000;
        const Model stiff = Model::build(d);
        QVERIFY(near(stiff.eval(Group::Total, 0.0).K, 1000.0 * -120 / 880, 1e-9 * 136));
        QVERIFY(!stiff.internalInstability(0.0));
        QVERIFY(stiff.eval(Group::Total, 0.0).K < 0);
    }

    void magnetsStiffnessAtZero() {
        const double m1 = 2.5, m2 = 4, g = 0.025;
        const double c = 1.25663706212e-6 * m1 * m2 / (2 * kPi);
        ElementData e = defaultElement("magnets");
        e.numbers = {{"moment_payload", m1}, {"moment_fixed", m2}, {"gap", g}};
        e.choices["arrangement"] = "attract";
        const ElementPtr attract = makeElement(e, translation(), "added[0]");
        e.choices["arrangement"] = "repel";
        const ElementPtr repel = makeElement(e, translation(), "added[0]");
        const double k0 = -24 * c / std::pow(g, 5);
        QVERIFY(near(2 * attract->energy(Jet2::variable(0.0)).c[2], k0, 1e-12 * std::abs(k0)));
        QVERIFY(near(2 * repel->energy(Jet2::variable(0.0)).c[2], -k0, 1e-12 * std::abs(k0)));
        // Force at an offset: attract pulls the payload towards the nearer magnet.
        const double q = 0.01;
        const double f = -3 * c * (1 / std::pow(g - q, 4) - 1 / std::pow(g + q, 4));
        QVERIFY(near(attract->energy(Jet2::variable(q)).c[1], f, 1e-12 * std::abs(f)));
        QVERIFY(attract->energy(Jet2::variable(q)).c[1] < 0);
    }

    void forceTableCubicLaw() {
        auto law = [](double q) { return 1000 * q + 2e6 * q * q * q; };
        ElementData e;
        e.type = "force_table";
        for (int i = -6; i <= 6; ++i)
            e.points.push_back({0.01 * i, law(0.01 * i)});
        const ElementPtr el = makeElement(e, translation(), "added[0]");
        for (const auto& p : e.points)
            QVERIFY(near(el->energy(Jet2::variable(p[0])).c[1], p[1], 1e-12 * 1000));
        QVERIFY(near(el->energy(0.0), 0.0, 1e-18)); // U(0) = 0
        double prev = -1e300;
        double worst = 0;
        for (double q = -0.06; q <= 0.06; q += 1e-4) {
            const Jet2 j = el->energy(Jet2::variable(q));
            QVERIFY(j.c[1] >= prev - 1e-12); // monotone
            QVERIFY(j.c[2] >= 0);            // K = F' ≥ 0
            prev = j.c[1];
            worst = std::max(worst, std::abs(j.c[1] - law(q)));
        }
        QVERIFY2(worst < 0.02 * law(0.06), qPrintable(num(worst)));
        // U = ∫F: the exact quartic integral over one interval (Simpson is exact for cubics).
        const double x0 = 0.013, x1 = 0.019;
        auto f = [&](double q) { return el->energy(Jet2::variable(q)).c[1]; };
        const double simpson = (x1 - x0) / 6 * (f(x0) + 4 * f(0.5 * (x0 + x1)) + f(x1));
        QVERIFY(near(el->energy(x1) - el->energy(x0), simpson, 1e-14));
        // Non-monotone data does not overshoot: a step stays inside [0, 1] and flat on the flats.
        ElementData step;
        step.type = "force_table";
        step.points = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}};
        const ElementPtr st = makeElement(step, translation(), "added[0]");
        for (double q = 0; q <= 4; q += 0.01) {
            const double v = st->energy(Jet2::variable(q)).c[1];
            QVERIFY(v >= -1e-15 && v <= 1 + 1e-15);
            if (q < 1 || q > 2)
                QVERIFY(std::abs(v - (q < 1 ? 0 : 1)) < 1e-15);
        }
        // A steep rise between two flat-ish stretches: an arithmetic mean of the secants
        // would overshoot; the harmonic-mean (Fritsch–Carlson) slopes keep F monotone.
        ElementData steep;
        steep.type = "force_table";
        steep.points = {{0, 0}, {1, 0.01}, {2, 1}, {3, 1.01}, {4, 1.02}};
        const ElementPtr sp = makeElement(steep, translation(), "added[0]");
        double last = -1;
        for (double q = 0; q <= 4; q += 0.001) {
            const Jet2 j = sp->energy(Jet2::variable(q));
            QVERIFY2(j.c[1] >= last - 1e-15 && j.c[2] >= -1e-12, qPrintable(num(q)));
            last = j.c[1];
        }
        // U(first) = 0 when the table does not contain 0.
        ElementData off = step;
        for (auto& p : off.points)
            p[0] += 1;
        const ElementPtr of = makeElement(off, translation(), "added[0]");
        QVERIFY(near(of->energy(1.0), 0.0, 1e-15));
        QVERIFY(of->domain().lo < 1.0 && of->domain().lo > 1.0 - 1e-6);
        QVERIFY(of->domain().hi > 5.0 && of->domain().hi < 5.0 + 1e-6);
    }

    void expressionQuadratic() {
        ElementData e;
        e.type = "expression";
        e.expression = "0.5*k*q^2";
        e.constants = {{"k", 1234.5}};
        const ElementPtr el = makeElement(e, translation(), "added[0]");
        for (double q : {-0.05, -0.003, 0.0, 0.02, 0.3}) {
            const Jet6 j = el->energy(Jet6::variable(q));
            QVERIFY(near(j.c[0], 0.5 * 1234.5 * q * q, 1e-12));
            QVERIFY2(near(j.c[1], 1234.5 * q, 1e-8 * 1234.5 * (std::abs(q) + 0.01)),
                     qPrintable(num(j.c[1])));
            QVERIFY2(near(2 * j.c[2], 1234.5, 1e-7 * 1234.5), qPrintable(num(2 * j.c[2])));
            QVERIFY(std::abs(j.c[3]) < 1e-3 && std::abs(j.c[4]) < 1e-1);
            QVERIFY(j.c[5] == 0 && j.c[6] == 0);
        }
        // A quartic: U'''' = 24 c from the differences.
        e.expression = "c*q^4 + sin(q)";
        e.constants = {{"c", 5e5}};
        const ElementPtr quartic = makeElement(e, translation(), "added[0]");
        const Jet6 j = quartic->energy(Jet6::variable(0.004));
        QVERIFY2(near(24 * j.c[4], 24 * 5e5 + std::sin(0.004), 1e-4 * 24 * 5e5),
                 qPrintable(num(24 * j.c[4])));
        QVERIFY(near(6 * j.c[3], 24 * 5e5 * 0.004 - std::cos(0.004), 1e-5 * 5e4));
    }

    void expressionSmoothAccuracy() {
        // U = A exp(q/s): U^(k) = U / s^k, a non-polynomial check of every difference step.
        ElementData e;
        e.type = "expression";
        e.expression = "A*exp(q/s)";
        e.constants = {{"A", 3.0}, {"s", 0.02}};
        const ElementPtr el = makeElement(e, translation(), "added[0]");
        for (double q : {-0.03, 0.0, 0.011}) {
            const Jet6 j = el->energy(Jet6::variable(q));
            const double u = 3.0 * std::exp(q / 0.02);
            const double tol[] = {1e-15, 1e-10, 1e-8, 1e-6, 1e-4};
            for (int k = 0; k <= 4; ++k) {
                const double exact = u / std::pow(0.02, k);
                QVERIFY2(near(j.derivative(k), exact, tol[k] * exact),
                         qPrintable("U^(" + QString::number(k) + ") = " + num(j.derivative(k)) +
                                    " vs " + num(exact)));
            }
        }
    }

    void expressionThreads() {
        // Several threads evaluating the same element (and a second one) at once.
        ElementData e;
        e.type = "expression";
        e.expression = "0.5*k*q^2 + a*q^4";
        e.constants = {{"k", 800}, {"a", 1e6}};
        const ElementPtr el = makeElement(e, translation(), "added[0]");
        e.constants["k"] = 900;
        const ElementPtr el2 = makeElement(e, translation(), "added[1]");
        // Reference values from this thread; the others must reproduce them bit for bit.
        auto qAt = [](int i, int t) { return 0.0001 * ((i * 7 + t) % 400 - 200); };
        std::vector<double> ref1(400), ref2(400), refK(400);
        for (int i = 0; i < 400; ++i) {
            const double q = qAt(i, 0);
            ref1[i] = el->energy(q);
            ref2[i] = el2->energy(q);
            refK[i] = 2 * el->energy(Jet2::variable(q)).c[2];
            QVERIFY(near(ref1[i], 0.5 * 800 * q * q + 1e6 * q * q * q * q, 1e-15));
            QVERIFY(near(refK[i], 800 + 12e6 * q * q, 1e-6 * (800 + 12e6 * q * q)));
        }
        std::atomic<int> bad{0}, ready{0};
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([&, t] {
                ++ready;
                while (ready.load() < 4) // start together, so the evaluations overlap
                    std::this_thread::yield();
                for (int i = 0; i < 20000; ++i) {
                    const int slot = (i * 7 + t) % 400;
                    const double q = qAt(slot, 0);
                    if (el->energy(q) != ref1[slot] || el2->energy(q) != ref2[slot] ||
                        2 * el->energy(Jet2::variable(q)).c[2] != refK[slot])
                        ++bad;
                }
            });
        for (auto& th : threads)
            th.join();
        QCOMPARE(bad.load(), 0);
    }

    void expressionBadInput() {
        Design d = baseDesign();
        d.original.push_back(buildable("linear_spring"));
        ElementData e;
        e.type = "expression";
        e.constants = {{"k", 1}};
        for (const char* bad : {"0.5*k*q^", "0.5*z*q^2", "sin(q", "", "q q"}) {
            e.expression = bad;
            d.added = {e};
            expectError(d, "added[0].energy");
        }
        e.expression = "k*q";
        e.constants = {{"q", 1}};
        d.added = {e};
        expectError(d, "added[0].constants.q");
        e.constants = {{"k", std::nan("")}};
        d.added = {e};
        expectError(d, "added[0].constants.k");
    }

    void badInputNamesElementAndParameter() {
        // A fixed preload: with a "balance" parameter the model's balance search would report
        // its own failure instead of the element's error.
        Design d = baseDesign();
        ElementData spring = buildable("linear_spring");
        d.original.push_back(spring);
        auto with = [&](ElementData e) {
            Design r = d;
            r.added = {e};
            return r;
        };
        // Non-physical parameters.
        ElementData ip = defaultElement("inverted_pendulum");
        ip.numbers["length"] = 0;
        expectError(with(ip), "added[0].length");
        ip = defaultElement("inverted_pendulum");
        ip.numbers["mass"] = -1;
        expectError(with(ip), "added[0].mass");
        ElementData ob = defaultElement("oblique_springs");
        ob.numbers["stiffness"] = std::nan("");
        expectError(with(ob), "added[0].stiffness");
        ElementData eu = defaultElement("euler_spring");
        eu.numbers["flexural_rigidity"] = -0.5;
        expectError(with(eu), "added[0].flexural_rigidity");
        eu = defaultElement("euler_spring");
        eu.numbers["length"] = 0.01;
        eu.numbers["precompression"] = 0.05; // beyond 2L
        expectError(with(eu), "added[0].precompression");
        // A range reaching a singularity.
        ElementData pe = defaultElement("pendulum");
        pe.numbers["length"] = 0.015; // |q| reaches l inside ±0.02
        {
            Design r = d;
            r.payload.orientation = Orientation::Horizontal;
            r.original = {pe};
            expectError(r, "original[0].length");
        }
        ElementData mg = defaultElement("magnets");
        mg.numbers["gap"] = 0.015;
        expectError(with(mg), "added[0].gap");
        eu = defaultElement("euler_spring");
        eu.numbers["precompression"] = 0.01; // the column straightens at q = 0.01 < 0.02
        expectError(with(eu), "added[0].precompression");
        // Tables.
        ElementData ft;
        ft.type = "force_table";
        ft.points = {{-0.05, -1}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.05, -1}, {0.0, 0}, {0.0, 0.5}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.05, -1}, {0.0, std::nan("")}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.01, -1}, {0.0, 0}, {0.01, 1}};
        expectError(with(ft), "added[0].points"); // range ±0.02 outside the table
        // Series: child count and a child's parameter.
        ElementData se = defaultElement("series");
        se.children.pop_back();
        expectError(with(se), "added[0].elements");
        se = defaultElement("series");
        se.children[1] = defaultElement("oblique_springs");
        se.children[1].numbers["span"] = -0.06;
        expectError(with(se), "added[0].elements[1].span");
        // LaCoste needs a rotation coordinate.
        expectError(with(defaultElement("zero_length_spring")), "added[0].type");
    }
};

QTEST_APPLESS_MAIN(TestElements)
#include "test_elements.moc"
