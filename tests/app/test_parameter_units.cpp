// A parameter's display unit comes from what it is, not from the coordinate (issue 14): the
// zero-length spring of the LaCoste example is a real spring (N/m, shown in N/mm), while a
// linear spring on a rotation coordinate is a torsion spring (N·m/rad).
#include "ProjectFile.h"
#include "Units.h"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "report/ReportTables.h"

#include <QtTest>

using namespace isolab;

namespace {

/// The report's design-table row of the parameter labelled `label` ("Stiffness").
QString designRow(const Design& d, const QString& label) {
    ReportData data;
    data.design = d;
    const Model m = Model::build(d);
    data.combined.cheap.model = m;
    for (const QString& r : report::designTable(data, 1).rows)
        if (r.contains(QStringLiteral("<td>%1</td>").arg(label)))
            return r;
    return {};
}

} // namespace

class TestParameterUnits : public QObject {
    Q_OBJECT
private slots:
    void catalogueQuantities() {
        // Physical springs between two points: spring rates whatever the coordinate.
        QCOMPARE(findElementType("zero_length_spring")->param("stiffness")->quantity,
                 Quantity::SpringRate);
        QCOMPARE(findElementType("oblique_springs")->param("stiffness")->quantity,
                 Quantity::SpringRate);
        // The linear spring acts along q: a generalized stiffness and force (SPEC §1).
        QCOMPARE(findElementType("linear_spring")->param("stiffness")->quantity,
                 Quantity::Stiffness);
        QCOMPARE(findElementType("linear_spring")->param("preload")->quantity, Quantity::Force);
    }

    void displayUnits() {
        for (const Coordinate c : {Coordinate::Translation, Coordinate::Rotation}) {
            const units::DisplayUnit rate = units::forQuantity(Quantity::SpringRate, c);
            QCOMPARE(rate.symbol, QStringLiteral("N/mm"));
            QCOMPARE(rate.factor, 1e-3);
        }
        QCOMPARE(units::forQuantity(Quantity::Stiffness, Coordinate::Rotation).symbol,
                 QStringLiteral("N·m/rad"));
        QCOMPARE(units::forQuantity(Quantity::Stiffness, Coordinate::Translation).symbol,
                 QStringLiteral("N/mm"));
        QCOMPARE(units::forQuantity(Quantity::Force, Coordinate::Rotation).symbol,
                 QStringLiteral("N·m"));
    }

    void lacosteReportShowsASpringRate() {
        // The example's spring: k = 98.101241189 N/m, shown as 0.09810 N/mm (it showed
        // "98.10 N·m/rad").
        const Design d = ProjectFile::read(QStringLiteral("example:lacoste")).design;
        QCOMPARE(d.payload.coordinate, Coordinate::Rotation);
        const QString row = designRow(d, QStringLiteral("Stiffness"));
        QVERIFY2(row.contains(QStringLiteral("0.09810") + QChar(0x202F) + QStringLiteral("N/mm")),
                 qPrintable(row));
        QVERIFY2(!row.contains(QStringLiteral("rad")), qPrintable(row));
    }

    void torsionSpringReportShowsNewtonMetresPerRadian() {
        Design d;
        d.payload.mass = 2;
        d.payload.coordinate = Coordinate::Rotation;
        d.payload.orientation = Orientation::Horizontal;
        d.payload.arm = 0.3;
        d.range = {-0.3, 0.3};
        ElementData t = defaultElement("linear_spring");
        t.balance.clear();
        t.numbers = {{"stiffness", 40}, {"preload", 0}};
        d.original.push_back(t);
        const QString row = designRow(d, QStringLiteral("Stiffness"));
        QVERIFY2(row.contains(QStringLiteral("40.00") + QChar(0x202F) + QStringLiteral("N·m/rad")),
                 qPrintable(row));
    }
};

QTEST_MAIN(TestParameterUnits)
#include "test_parameter_units.moc"
