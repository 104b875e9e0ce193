// Series elements: two springs (k1 k2/(k1 + k2)), a nonlinear pair against an independent
// node solve, nesting, and an unstable massless node.
#include "ElementTestSupport.h"
#include "support/Designs.h"

using namespace isolab;
using namespace isolab::elementtest;
using isolab::test::fixedSpring;

namespace {

/// A series element of two children.
ElementData seriesOf(const ElementData& a, const ElementData& b) {
    ElementData s;
    s.type = "series";
    s.children = {a, b};
    return s;
}

/// A polynomial element U = ½ k1 q² + ⅓ k2 q³ + ¼ k3 q⁴ (k5 = 0).
ElementData polynomial(double k1, double k2, double k3) {
    ElementData b = defaultElement("polynomial");
    b.numbers = {{"k1", k1}, {"k2", k2}, {"k3", k3}, {"k5", 0}};
    return b;
}

} // namespace

class TestElementsSeries : public QObject {
    Q_OBJECT
private slots:
    void seriesOfTwoSprings() {
        ElementData s = seriesOf(fixedSpring(1000), fixedSpring(3000));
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
        const ElementData b = polynomial(500, 3e4, 4e6);
        const ElementData s = seriesOf(fixedSpring(2000), b);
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
        d.original.push_back(seriesOf(fixedSpring(100), polynomial(-120, 0, 1e5)));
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
};

QTEST_APPLESS_MAIN(TestElementsSeries)
#include "test_elements_series.moc"
