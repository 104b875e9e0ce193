// The period integral where the motion does not span its turning points (issue 14, found
// while testing series children): a series chain of a spring and attracting magnets has
// branches of its internal node, and E − U(q) ≤ 0 somewhere between the turning points of
// larger amplitudes. The quadrature refined such an integrand to its deepest level on every
// amplitude: fnVsAmplitude took over 10 minutes in the GUI thread (CTest's timeout fails it).
#include "analysis/Period.hpp"
#include "analysis/Statics.hpp"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

class TestPeriodSeriesMagnets : public QObject {
    Q_OBJECT
    // The chain of a 50 N/m spring and attracting magnets (K(0) = −15.4 N/m).
    static Design design() { return test::springOverSeriesChain(test::magnetPair(1.0, 0.05, "attract")); }
private slots:
    void endsAndAgreesWithTheLinearLimit() {
        const Model model = Model::build(design());
        const StaticResult st = analyzeStatics(model);
        const auto amplitudes = defaultAmplitudes(model, st, 40);
        const FrequencyCurve c = fnVsAmplitude(model, st, amplitudes, 1e-7);
        QCOMPARE(c.points.size(), amplitudes.size());
        // The smallest amplitude: the linear natural frequency √(K/A)/2π at the operating point.
        const PointValue v = model.eval(Group::Total, 0.0);
        const double fLinear = std::sqrt(v.K / model.inertia(0.0)) / (2 * std::numbers::pi);
        const FrequencyCurve small = fnVsAmplitude(model, st, {1e-5}, 1e-9);
        QVERIFY(!small.points[0].escapes);
        QVERIFY(std::abs(small.points[0].fnHz / fLinear - 1) < 1e-6);
        // Every point either has a period or escapes; none is half of each.
        int escaping = 0;
        for (const auto& p : c.points) {
            if (p.escapes) {
                ++escaping;
                QCOMPARE(p.fnHz, 0.0);
            } else {
                QVERIFY(p.fnHz > 0 && std::isfinite(p.periodS));
            }
        }
        QVERIFY(escaping > 0); // the larger amplitudes do leave this well
    }
};

QTEST_APPLESS_MAIN(TestPeriodSeriesMagnets)
#include "test_period_series_magnets.moc"
