// Oblique springs, the Carrella three-spring QZS and the air spring against closed forms.
#include "ElementTestSupport.h"

using namespace isolab;
using namespace isolab::elementtest;

class TestElementsSprings : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(TestElementsSprings)
#include "test_elements_springs.moc"
