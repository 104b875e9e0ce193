// The one way to address an element (issue 14): element paths parse, print and resolve, and
// every malformed or missing part is named.
#include "model/Catalogue.hpp"
#include "model/BalanceFix.hpp"
#include "model/ElementPath.hpp"

#include <QtTest>

using namespace isolab;

namespace {
Design twoLevelDesign() {
    Design d;
    d.original.push_back(defaultElement("linear_spring"));
    ElementData s;
    s.type = "series";
    s.children = {defaultElement("linear_spring"), defaultElement("magnets")};
    d.added.push_back(defaultElement("oblique_springs"));
    d.added.push_back(s);
    return d;
}
} // namespace

class TestElementPath : public QObject {
    Q_OBJECT
private slots:
    void splitsAndPrints() {
        const auto p = splitElementPath("added[1].elements[0].stiffness");
        QVERIFY(p);
        QCOMPARE(p->element.added, true);
        QCOMPARE(p->element.index, std::size_t(1));
        QCOMPARE(p->element.children, std::vector<std::size_t>{0});
        QCOMPARE(p->rest, std::string("stiffness"));
        QCOMPARE(p->element.path(), std::string("added[1].elements[0]"));
        const auto q = splitElementPath("original[12]");
        QVERIFY(q);
        QCOMPARE(q->element.added, false);
        QCOMPARE(q->element.index, std::size_t(12));
        QVERIFY(q->rest.empty());
        QCOMPARE(q->element.child(3).path(), std::string("original[12].elements[3]"));
        QVERIFY(!splitElementPath("payload.mass"));
        QVERIFY(!splitElementPath("addedx[0]"));
    }
    void malformedIsNamed() {
        for (const char* bad : {"added[x]", "added[-1]", "added[0", "added[0]x", "added[0].",
                                "original[0].elements[a].k"}) {
            try {
                splitElementPath(bad);
                QFAIL(bad);
            } catch (const DesignError& e) {
                QCOMPARE(e.path(), std::string(bad));
            }
        }
    }
    void resolves() {
        Design d = twoLevelDesign();
        QCOMPARE(elementAt(d, "added[1].elements[1]").type, std::string("magnets"));
        QCOMPARE(&elementAt(d, "added[1].elements[1]"), &d.added[1].children[1]);
        QCOMPARE(&elementAt(d, "original[0]"), &d.original[0]);
        const Design& c = d;
        QCOMPARE(&elementAt(c, "added[0]"), &d.added[0]);
        QVERIFY(!findElement(d, ElementAddress{true, 1, {2}}));
        QVERIFY(!findElement(d, ElementAddress{false, 1, {}}));
    }
    void missingIsNamed_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("message");
        QTest::newRow("index") << "added[2]" << "no element added[2]";
        QTest::newRow("child") << "added[1].elements[2]" << "no series element 2 in added[1]";
        QTest::newRow("not series") << "added[0].elements[0]" << "no series element 0 in added[0]";
        QTest::newRow("parameter") << "added[0].span" << "names a parameter, not an element";
        QTest::newRow("design") << "payload.mass" << "not an element path";
    }
    void missingIsNamed() {
        QFETCH(QString, path);
        QFETCH(QString, message);
        Design d = twoLevelDesign();
        try {
            elementAt(d, path.toStdString());
            QFAIL("no error");
        } catch (const DesignError& e) {
            QCOMPARE(QString::fromStdString(e.path()), path);
            QCOMPARE(QString::fromStdString(e.message()), message);
        }
    }
    // A copied balanced element keeps the solved value; without one, the catalogue's default —
    // never 0 for a positive-only parameter.
    void fixBalanceUsesSolvedThenDefault() {
        ElementData air = defaultElement("air_spring");
        air.balance = {"pressure"};
        air.numbers.erase("pressure");
        ElementData solved = air;
        solved.balance.clear();
        solved.numbers["pressure"] = 2.98e5;
        ElementData a = air;
        fixBalance(a, &solved);
        QVERIFY(a.balance.empty());
        QCOMPARE(a.number("pressure"), 2.98e5);
        ElementData b = air;
        fixBalance(b);
        QCOMPARE(b.number("pressure"), findElementType("air_spring")->param("pressure")->defaultValue);
        QVERIFY(b.number("pressure") > 0);
        // Series children too, each with its own solved counterpart.
        ElementData s;
        s.type = "series";
        s.children = {air, defaultElement("linear_spring")};
        ElementData ss = s;
        ss.children[0] = solved;
        fixBalance(s, &ss);
        QCOMPARE(s.children[0].number("pressure"), 2.98e5);
        QVERIFY(s.children[0].balance.empty());
    }
};

QTEST_APPLESS_MAIN(TestElementPath)
#include "test_element_path.moc"
