// Magnets (dipole closed form) and the force table (cubic law, monotone interpolation).
#include "ElementTestSupport.h"

using namespace isolab;
using namespace isolab::elementtest;

class TestElementsMagnetsTable : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(TestElementsMagnetsTable)
#include "test_elements_magnets_table.moc"
