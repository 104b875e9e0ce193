// The operating point that follows its well (analyzeStatics with `follow`): on a symmetric
// bistable driver seat the well holding the followed point is the one taken, checked against
// the roots of F found here by bisection.
#include "analysis/Statics.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <cmath>

using namespace isolab;

namespace {

/// driver-seat with stiffer oblique springs: q = 0 is a barrier between two symmetric wells.
Design bistableSeat() { return test::driverSeat(4000); }

/// The root of the total force in [a, b] by plain bisection (F changes sign there).
double root(const Model& m, double a, double b) {
    double fa = m.eval(Group::Total, a).F;
    for (int i = 0; i < 200; ++i) {
        const double c = 0.5 * (a + b), fc = m.eval(Group::Total, c).F;
        if ((fc < 0) == (fa < 0)) {
            a = c;
            fa = fc;
        } else {
            b = c;
        }
    }
    return 0.5 * (a + b);
}

} // namespace

class TestStaticsFollow : public QObject {
    Q_OBJECT
private slots:
    void followKeepsTheWell() {
        const Model m = Model::build(bistableSeat());
        const Curves c = computeCurves(m, 601);
        // The wells: where F crosses zero upward, away from the barrier at 0.
        const double right = root(m, 1e-4, 0.059), left = root(m, -0.059, -1e-4);
        QVERIFY(right > 0.005 && left < -0.005);
        QVERIFY(m.eval(Group::Total, right).K > 0 && m.eval(Group::Total, left).K > 0);
        QVERIFY(std::abs(right + left) < 1e-9); // symmetric: "nearest q0" is a coin toss

        const StaticResult plain = analyzeStatics(m, c);
        QCOMPARE(plain.stability, StabilityClass::Bistable);

        struct Case {
            double follow, expected;
        };
        for (const Case& k : {Case{0.001, right}, Case{-0.001, left}, Case{0.0595, right},
                              Case{-0.0595, left}, Case{right, right}, Case{left, left}}) {
            const StaticResult r = analyzeStatics(m, c, k.follow);
            QVERIFY(r.operatingPoint);
            QVERIFY2(std::abs(r.operatingPoint->q - k.expected) < 1e-9,
                     qPrintable(QString("follow %1: q_op %2, well at %3")
                                    .arg(k.follow)
                                    .arg(r.operatingPoint->q)
                                    .arg(k.expected)));
            // Everything that hangs on the operating point is of that well.
            QVERIFY(r.well);
            QVERIFY(std::abs(r.well->barrierQ) < 1e-6 || std::abs(r.well->barrierQ) >= 0.06 - 1e-12);
        }
        // Without `follow` (or following nothing near a well) the design's operating point rules.
        const StaticResult none = analyzeStatics(m, c, std::nullopt);
        QCOMPARE(none.operatingPoint->q, plain.operatingPoint->q);
    }

    void followOnAMonostableDesignChangesNothing() {
        Design d = bistableSeat();
        d.added[0].numbers["stiffness"] = 2000;
        const Model m = Model::build(d);
        const Curves c = computeCurves(m, 601);
        const StaticResult plain = analyzeStatics(m, c);
        for (double f : {-0.05, -0.01, 0.0, 0.02, 0.05}) {
            const StaticResult r = analyzeStatics(m, c, f);
            QVERIFY(r.operatingPoint);
            QCOMPARE(r.operatingPoint->q, plain.operatingPoint->q);
            QCOMPARE(r.operatingPoint->fnHz, plain.operatingPoint->fnHz);
        }
    }
};

QTEST_MAIN(TestStaticsFollow)
#include "test_statics_follow.moc"
