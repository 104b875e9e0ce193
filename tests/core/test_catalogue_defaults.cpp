// The catalogue owns defaults (issue 14): an omitted optional parameter means the same value in
// the physics (Model::build), the parameter panel (getParameter) and the report (the table's
// defaultValue), and factories read only keys the table has.
#include "elements/ParamValues.hpp"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace isolab;

namespace {

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }
QString num(double v) { return QString::number(v, 'g', 15); }

/// What the panel shows for an element parameter: getParameter on the design (the report
/// prints the table default for an omitted optional parameter, the same number).
double shown(const Design& d, const std::string& path) { return getParameter(d, path); }

/// 10 kg on 1000 N/m (preload "balance"), undamped, range ±0.05 m, operating point 0.01 m.
Design springDesign() {
    Design d = test::linearSpringMass(0, 1000);
    d.operatingPoint = 0.01;
    return d;
}

} // namespace

class TestCatalogueDefaults : public QObject {
    Q_OBJECT
private slots:
    void omittedPolynomialCoefficientsAreWhatIsShown() {
        // The new user's design of issue 14: {"type": "polynomial", "k3": 1000} beside a
        // 1000 N/m spring. The stiffness at the operating point is the closed form
        // K = k + k1 + 2 k2 q + 3 k3 q² + 5 k5 q⁴ with the coefficients the panel shows.
        Design d = springDesign();
        ElementData poly;
        poly.type = "polynomial";
        poly.numbers["k3"] = 1000;
        d.original.push_back(poly);
        const double q = d.operatingPoint;
        const double k1 = shown(d, "original[1].k1"), k2 = shown(d, "original[1].k2"),
                     k3 = shown(d, "original[1].k3"), k5 = shown(d, "original[1].k5");
        QCOMPARE(k3, 1000.0);
        QCOMPARE(k1, findElementType("polynomial")->param("k1")->defaultValue);
        const double closed = 1000 + k1 + 2 * k2 * q + 3 * k3 * q * q + 5 * k5 * q * q * q * q;
        const double k = Model::build(d).eval(Group::Total, q).K;
        QVERIFY2(near(k, closed, 1e-12 * closed), qPrintable(num(k) + " vs " + num(closed)));
        // An omitted coefficient is an absent term: the spring alone plus the cubic.
        QVERIFY2(near(k, 1000 + 3 * 1000 * q * q, 1e-9), qPrintable(num(k)));
        // A new polynomial from the palette still starts as a visible 1000 N/m spring.
        QCOMPARE(defaultElement("polynomial").numbers.at("k1"), 1000.0);
    }

    void omittedAirSpringPressureIsWhatIsShown() {
        // Horizontal: no weight to carry, so the spring's own stiffness is the total's.
        Design d;
        d.payload.mass = 10;
        d.payload.orientation = Orientation::Horizontal;
        d.range = {-0.05, 0.05};
        ElementData air;
        air.type = "air_spring";
        air.numbers = {{"area", 0.01}, {"volume", 0.005}};
        d.original.push_back(air);
        const double p0 = shown(d, "original[0].pressure"), pa = shown(d, "original[0].ambient"),
                     n = shown(d, "original[0].polytropic");
        QCOMPARE(p0, findElementType("air_spring")->param("pressure")->defaultValue);
        QVERIFY(p0 > 0);
        const Model m = Model::build(d);
        const double k0 = n * p0 * 0.01 * 0.01 / 0.005; // K(0) = n p0 Ae²/V0
        QVERIFY2(near(m.eval(Group::Total, 0.0).K, k0, 1e-12 * k0),
                 qPrintable(num(m.eval(Group::Total, 0.0).K) + " vs " + num(k0)));
        // The force at 0 is −(p0 − pa) Ae: the gas pushes the payload up.
        QVERIFY(near(m.eval(Group::Total, 0.0).F, -(p0 - pa) * 0.01, 1e-9 * p0 * 0.01));
    }

    void everyOmittedValueEqualsItsDefaultWrittenOut() {
        // For every type: the element with all optional parameters and choices omitted builds
        // the same potential as the one with each written out as its table default.
        for (const ElementType& t : elementCatalogue()) {
            ElementData full = defaultElement(t.type);
            full.balance.clear();
            ElementData sparse = full;
            for (const ParamSpec& p : t.params) {
                if (!p.optional)
                    continue;
                full.numbers[p.key] = p.defaultValue;
                sparse.numbers.erase(p.key);
            }
            for (const ChoiceSpec& c : t.choices) {
                full.choices[c.key] = c.defaultValue;
                sparse.choices.erase(c.key);
            }
            QCOMPARE(withDefaults(sparse), withDefaults(full));
            QCOMPARE(withDefaults(sparse), full);
            ElementContext ctx;
            if (t.type == "zero_length_spring")
                ctx.coordinate = Coordinate::Rotation;
            const ElementPtr a = makeElement(sparse, ctx, "original[0]");
            const ElementPtr b = makeElement(full, ctx, "original[0]");
            for (double x : {-0.004, 0.0, 0.003}) {
                const Jet2 ja = a->energy(Jet2::variable(x)), jb = b->energy(Jet2::variable(x));
                for (int k = 0; k <= 2; ++k)
                    QVERIFY2(ja.c[k] == jb.c[k] ||
                                 (std::isnan(ja.c[k]) && std::isnan(jb.c[k])),
                             qPrintable(QString::fromStdString(t.type) + " coefficient " +
                                        QString::number(k)));
            }
        }
    }

    void factoriesReadOnlyKeysTheTableHas() {
        ElementData e = withDefaults(defaultElement("polynomial"));
        const elements::ParamValues p(e);
        QCOMPARE(p["k1"], 1000.0);
        QVERIFY_THROWS_EXCEPTION(std::logic_error, (void)p["k4"]);
        QVERIFY_THROWS_EXCEPTION(std::logic_error, (void)p.choice("arrangement"));
        e.numbers.erase("k2"); // not filled: a factory bypassing makeElement
        const elements::ParamValues unfilled(e);
        QVERIFY_THROWS_EXCEPTION(std::logic_error, (void)unfilled["k2"]);
        ElementData unknown;
        unknown.type = "no_such_type";
        QVERIFY_THROWS_EXCEPTION(std::logic_error, elements::ParamValues{unknown});
    }

    void balanceIsNotFilled() {
        // A "balance" parameter is solved, not defaulted: withDefaults leaves it out.
        ElementData s = defaultElement("linear_spring");
        QVERIFY(s.balance.count("preload"));
        QVERIFY(!withDefaults(s).numbers.count("preload"));
    }

    void defaultElementsHoldNoNumberBesideBalance() {
        // A number beside "balance" is not saved (the file says "balance"), so a new element
        // that had one came back from its file as another design (the monkey, seed 13).
        std::function<void(const ElementData&, const std::string&)> check =
            [&](const ElementData& e, const std::string& where) {
                for (const auto& key : e.balance)
                    QVERIFY2(!e.numbers.count(key), (where + "." + key).c_str());
                for (std::size_t i = 0; i < e.children.size(); ++i)
                    check(e.children[i], where + ".elements[" + std::to_string(i) + "]");
            };
        int balanced = 0;
        for (const ElementType& t : elementCatalogue()) {
            const ElementData e = defaultElement(t.type);
            balanced += static_cast<int>(e.balance.size());
            check(e, t.type);
        }
        QVERIFY(balanced >= 1); // linear_spring's preload at least
    }
};

QTEST_APPLESS_MAIN(TestCatalogueDefaults)
#include "test_catalogue_defaults.moc"
