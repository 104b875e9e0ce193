// DesignText::displayError: a core message in the words and display units a person reads. The
// range message names the pair ("range: … got [a, b]"), whose field the design-field table
// knows; both numbers must come out in the coordinate's display unit (mm, or degrees for a
// rotation), computed here from the SI numbers of the core's own message.
#include "DesignText.h"
#include "model/DesignFields.hpp"
#include "support/Designs.h"

#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {

/// The core's message about the design (what the window would be given).
QString coreError(const Design& d) {
    try {
        validateDesignValues(d);
    } catch (const DesignError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

/// The two numbers and units of "got [a U, b U]" in a displayed message.
struct Pair {
    double a = NAN, b = NAN;
    QString unitA, unitB;
};
Pair gotPair(const QString& text) {
    // A number, then the unit after a narrow no-break space (or directly: "°").
    static const QRegularExpression re(
        QStringLiteral(R"(got \[([-+0-9.eE]+)\x{202F}?([^,\]]*), ([-+0-9.eE]+)\x{202F}?([^\]]*)\])"));
    const auto m = re.match(text);
    if (!m.hasMatch())
        return {};
    return {m.captured(1).toDouble(), m.captured(3).toDouble(), m.captured(2), m.captured(4)};
}

} // namespace

class TestDesignText : public QObject {
    Q_OBJECT
private slots:
    void reversedRangeInMillimetres() {
        Design d = test::driverSeat();
        d.range = {0.06, -0.045};
        const QString core = coreError(d);
        QVERIFY2(core.startsWith(QStringLiteral("range: ")), qPrintable(core));
        QVERIFY2(core.contains(QStringLiteral("got [0.06, -0.045]")), qPrintable(core));
        const QString shown = DesignText::displayError(core, d);
        const Pair p = gotPair(shown);
        QVERIFY2(std::isfinite(p.a) && std::isfinite(p.b), qPrintable(shown));
        QCOMPARE(p.unitA, QStringLiteral("mm"));
        QCOMPARE(p.unitB, QStringLiteral("mm"));
        QVERIFY2(std::abs(p.a - 60.0) < 0.01 && std::abs(p.b + 45.0) < 0.01, qPrintable(shown));
        QVERIFY2(shown.startsWith(QStringLiteral("range: ")), qPrintable(shown));
    }

    void reversedRangeInDegrees() {
        // A rotation: the pair in degrees, not mm, not radians.
        Design d = test::driverSeat();
        d.payload.coordinate = Coordinate::Rotation;
        d.payload.arm = 0.5;
        d.range = {0.2, -0.1};
        const QString core = coreError(d);
        QVERIFY2(core.startsWith(QStringLiteral("range: ")), qPrintable(core));
        const QString shown = DesignText::displayError(core, d);
        const Pair p = gotPair(shown);
        QCOMPARE(p.unitA, QStringLiteral("°"));
        QCOMPARE(p.unitB, QStringLiteral("°"));
        const double deg = 180.0 / std::numbers::pi;
        QVERIFY2(std::abs(p.a - 0.2 * deg) < 0.01 && std::abs(p.b + 0.1 * deg) < 0.01,
                 qPrintable(shown));
    }

    void rangePathComesFromTheFieldTable() {
        // The path the message names is the table's: a renamed relation path would leave the
        // numbers in SI, which the tests above catch; here the table itself says "range".
        const DesignField& end = designField("range[1]");
        QCOMPARE(QString::fromLatin1(end.relationPath), QStringLiteral("range"));
        QVERIFY(end.inQUnits);
        // A message about another path keeps a bracketed pair as it is.
        Design d = test::driverSeat();
        const QString other = DesignText::displayError(QStringLiteral("title: got [1, 2]"), d);
        QVERIFY2(other.contains(QStringLiteral("got [1, 2]")), qPrintable(other));
    }
};

QTEST_MAIN(TestDesignText)
#include "test_design_text.moc"
