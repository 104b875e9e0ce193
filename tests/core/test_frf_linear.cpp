// Linear FRF against the r, ζ closed form and a brute-force search for the peak.
#include "support/StatusCompare.h"
#include "analysis/Dynamics.hpp"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
constexpr double kMass = 10, kStiff = 4000, kDamp = 40;

Design linearDesign() {
    Design d;
    d.payload.mass = kMass;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = kStiff;
    d.original.push_back(s);
    d.viscousDamping = kDamp;
    d.range = {-0.05, 0.05};
    d.excitation = {0.001, 0.1, 100.0, 61};
    return d;
}

// Built by hand so the test does not depend on analyzeStatics.
StaticResult handStatics(const Model& m) {
    StaticResult s;
    OperatingPoint op;
    op.q = 0;
    op.stiffness = m.eval(Group::Total, 0).K;
    op.inertia = m.inertia(0);
    op.fnHz = std::sqrt(op.stiffness / op.inertia) / (2 * std::numbers::pi);
    s.operatingPoint = op;
    return s;
}

double closedForm(double r, double zeta) {
    const double a = 2 * zeta * r;
    return std::sqrt((1 + a * a) / ((1 - r * r) * (1 - r * r) + a * a));
}
} // namespace

class TestFrfLinear : public QObject {
    Q_OBJECT
private slots:
    void gridIsLogSpaced() {
        const auto f = frequencyGrid(linearDesign());
        QCOMPARE(int(f.size()), 61);
        QCOMPARE(f.front(), 0.1);
        QCOMPARE(f.back(), 100.0);
        QVERIFY(std::abs(f[20] - 1.0) < 1e-12); // three decades over 60 intervals
        for (std::size_t i = 1; i + 1 < f.size(); ++i)
            QVERIFY(std::abs(f[i] * f[i] - f[i - 1] * f[i + 1]) < 1e-10 * f[i] * f[i]);
    }
    void matchesClosedForm() {
        const Model m = Model::build(linearDesign());
        const FrfResult r = linearFrf(m, handStatics(m), {});
        QCOMPARE(r.status, Status::Ok);
        const double fn = std::sqrt(kStiff / kMass) / (2 * std::numbers::pi);
        const double zeta = kDamp / (2 * std::sqrt(kStiff * kMass));
        QCOMPARE(r.up.frequencyHz.size(), r.up.transmissibility.size());
        for (std::size_t i = 0; i < r.up.frequencyHz.size(); ++i) {
            const double t = closedForm(r.up.frequencyHz[i] / fn, zeta);
            QVERIFY(std::abs(r.up.transmissibility[i] - t) < 1e-12 * t);
        }
        QVERIFY(!r.summary.jumpUpHz && !r.summary.jumpDownHz);
    }
    void summaryIsExact() {
        const Model m = Model::build(linearDesign());
        const FrfResult r = linearFrf(m, handStatics(m), {});
        const double fn = std::sqrt(kStiff / kMass) / (2 * std::numbers::pi);
        const double zeta = kDamp / (2 * std::sqrt(kStiff * kMass));
        // Golden-section search for the maximum of T(r): independent of the formula used.
        double a = 0.5, b = 1.0;
        const double g = (std::sqrt(5.0) - 1) / 2;
        for (int i = 0; i < 200; ++i) {
            const double c = b - g * (b - a), d = a + g * (b - a);
            if (closedForm(c, zeta) > closedForm(d, zeta))
                b = d;
            else
                a = c;
        }
        const double rp = 0.5 * (a + b);
        QVERIFY(r.summary.peakFrequencyHz && r.summary.peakTransmissibility);
        QVERIFY(std::abs(*r.summary.peakFrequencyHz - rp * fn) < 1e-7 * fn);
        QVERIFY(std::abs(*r.summary.peakTransmissibility - closedForm(rp, zeta)) < 1e-12 * closedForm(rp, zeta));
        QVERIFY(r.summary.isolationOnsetHz);
        QVERIFY(std::abs(closedForm(*r.summary.isolationOnsetHz / fn, zeta) - 1) < 1e-12);
    }
    void explicitFrequencies() {
        const Model m = Model::build(linearDesign());
        FrfOptions o;
        o.frequenciesHz = {1, 2, 3};
        const FrfResult r = computeFrf(m, handStatics(m), o);
        QCOMPARE(int(r.up.transmissibility.size()), 3);
        QVERIFY(r.hasUp && !r.hasDown);
    }
    void noOperatingPointIsUnstable() {
        const Model m = Model::build(linearDesign());
        StaticResult s;
        s.operatingPointReason = "no stable equilibrium in range";
        const FrfResult r = linearFrf(m, s, {});
        QCOMPARE(r.status, Status::Unstable);
        QCOMPARE(QString::fromStdString(r.reason), QString("no stable equilibrium in range"));
    }
};

QTEST_APPLESS_MAIN(TestFrfLinear)
#include "test_frf_linear.moc"
