// The model against closed forms: the driver seat of SPEC §2 and the oblique-spring stiffness.
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
Design driverSeat() {
    Design d;
    d.payload.mass = 80;
    d.gravity = 9.81;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = 9128;
    d.original.push_back(s);
    ElementData o = defaultElement("oblique_springs");
    o.numbers = {{"count", 2}, {"stiffness", 2000}, {"free_length", 0.15}, {"span", 0.0602}};
    d.added.push_back(o);
    d.range = {-0.06, 0.06};
    return d;
}
} // namespace

class TestModelBasic : public QObject {
    Q_OBJECT
private slots:
    void balancedPreloadCarriesTheWeight() {
        const Model m = Model::build(driverSeat());
        QVERIFY(m.balanced().has_value());
        QCOMPARE(QString::fromStdString(m.balanced()->first), QString("original[0].preload"));
        QVERIFY(std::abs(m.balanced()->second - 80 * 9.81) < 1e-9);
        QVERIFY(std::abs(m.eval(Group::Total, 0.0).F) < 1e-9);
    }
    void obliqueStiffnessAtZero() {
        const Model m = Model::build(driverSeat());
        const double k0 = 2 * 2000 * (1 - 0.15 / 0.0602);
        QVERIFY(std::abs(m.eval(Group::Added, 0.0).K - k0) < 1e-9 * std::abs(k0));
        const double kt = m.eval(Group::Total, 0.0).K;
        QVERIFY(std::abs(kt - (9128 + k0)) < 1e-9 * 9128);
        const double fn = std::sqrt(kt / m.inertia(0.0)) / (2 * std::numbers::pi);
        QVERIFY(std::abs(fn - 1.0) < 0.01); // the seat's 1.7 Hz lowered to about 1.0 Hz
    }
    void badValuesNameThePath() {
        Design d = driverSeat();
        d.added[0].numbers["stiffness"] = -1;
        try {
            Model::build(d);
            QFAIL("expected DesignError");
        } catch (const DesignError& e) {
            QCOMPARE(QString::fromStdString(e.path()), QString("added[0].stiffness"));
        }
        d = driverSeat();
        d.payload.mass = std::nan("");
        QVERIFY_THROWS_EXCEPTION(DesignError, Model::build(d));
        d = driverSeat();
        d.operatingPoint = 0.1;
        QVERIFY_THROWS_EXCEPTION(DesignError, Model::build(d));
    }
    void balanceByPathRoundTrips() {
        Design d = driverSeat();
        QVERIFY(isBalanced(d, "original[0].preload"));
        setParameter(d, "original[0].preload", 700.0);
        QVERIFY(!isBalanced(d, "original[0].preload"));
        QCOMPARE(getParameter(d, "original[0].preload"), 700.0);
        setBalance(d, "original[0].preload");
        QVERIFY(isBalanced(d, "original[0].preload"));
        QVERIFY(std::abs(Model::build(d).eval(Group::Total, 0.0).F) < 1e-9);
        // Not every parameter may be solved.
        QVERIFY_THROWS_EXCEPTION(DesignError, setBalance(d, "added[0].stiffness"));
        QVERIFY_THROWS_EXCEPTION(DesignError, setBalance(d, "payload.mass"));
    }
};

QTEST_APPLESS_MAIN(TestModelBasic)
#include "test_model_basic.moc"
