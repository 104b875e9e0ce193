// The period integral against closed forms and an independent time integration: the pendulum
// (complete elliptic integral, up to 179°), the same pendulum in translation and rotation
// coordinates (position-dependent inertia), the pure quartic well, an asymmetric polynomial
// well against RK4.
#include "support/StatusCompare.h"
#include "analysis/Period.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double g0 = 9.81;

double rel(double a, double b) { return test::relErr(a, b); }

Design pendulum(Coordinate coord, double l) {
    Design d;
    d.payload.mass = 3;
    d.payload.orientation = Orientation::Horizontal;
    d.payload.coordinate = coord;
    d.payload.arm = l;
    d.gravity = g0;
    ElementData p = defaultElement("pendulum");
    p.numbers["length"] = l;
    d.original.push_back(p);
    d.range = coord == Coordinate::Rotation ? std::array<double, 2>{-3.2, 3.2}
                                            : std::array<double, 2>{-0.999 * l, 0.999 * l};
    return d;
}

double pendulumPeriod(double l, double theta0) {
    return 4 * std::sqrt(l / g0) * boost::math::ellint_1(std::sin(theta0 / 2));
}

Design polynomialWell(double k1, double k2, double k3, double mass) {
    Design d;
    d.payload.mass = mass;
    d.payload.orientation = Orientation::Horizontal;
    ElementData p = defaultElement("polynomial");
    p.numbers = {{"k1", k1}, {"k2", k2}, {"k3", k3}, {"k5", 0}};
    d.original.push_back(p);
    d.range = {-0.05, 0.05};
    return d;
}

/// Period by RK4 of m q'' = −F(q) from rest at q0: time to the next maximum, each event
/// located by re-integrating the last step with a secant on its length.
double rk4Period(const Model& m, double q0, double* qMin) {
    const double mass = m.inertia(q0);
    auto acc = [&](double q) { return -m.eval(Group::Total, q).F / mass; };
    auto step = [&](double& q, double& v, double dt) {
        const double k1q = v, k1v = acc(q);
        const double k2q = v + 0.5 * dt * k1v, k2v = acc(q + 0.5 * dt * k1q);
        const double k3q = v + 0.5 * dt * k2v, k3v = acc(q + 0.5 * dt * k2q);
        const double k4q = v + dt * k3v, k4v = acc(q + dt * k3q);
        q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    };
    const double dt = 2e-5;
    double q = q0, v = 0, t = 0;
    int crossings = 0;
    *qMin = q0;
    while (t < 100) {
        const double qs = q, vs = v;
        step(q, v, dt);
        *qMin = std::min(*qMin, q);
        if ((vs < 0 && v >= 0) || (vs > 0 && v <= 0)) {
            // v = 0 inside this step: secant on the sub-step length.
            auto vAt = [&](double h) {
                double qq = qs, vv = vs;
                step(qq, vv, h);
                return vv;
            };
            double a = 0, b = dt, fa = vs, fb = v;
            for (int i = 0; i < 60 && std::abs(b - a) > 1e-16; ++i) {
                const double c = b - fb * (b - a) / (fb - fa);
                a = b;
                fa = fb;
                b = c;
                fb = vAt(b);
            }
            if (++crossings == 2)
                return t + b;
        }
        t += dt;
    }
    return -1;
}
} // namespace

class TestPeriod : public QObject {
    Q_OBJECT
private slots:
    void pendulum_rotation_ellipticIntegral() {
        const double l = 0.8;
        const Model m = Model::build(pendulum(Coordinate::Rotation, l));
        const StaticResult s = analyzeStatics(m);
        QVERIFY(s.operatingPoint && s.well);
        QVERIFY(std::abs(s.well->escapeAmplitude - pi) < 1e-12);
        std::vector<double> amps;
        for (double deg : {30.0, 90.0, 150.0, 179.0, 179.9})
            amps.push_back(deg * pi / 180);
        const FrequencyCurve c = fnVsAmplitude(m, s, amps);
        QCOMPARE(c.status, Status::Ok);
        for (std::size_t i = 0; i < amps.size(); ++i) {
            const double t = pendulumPeriod(l, amps[i]);
            QVERIFY2(rel(c.points[i].periodS, t) < 1e-9,
                     qPrintable(QString("theta0 %1: %2 vs %3")
                                    .arg(amps[i] * 180 / pi)
                                    .arg(c.points[i].periodS, 0, 'g', 15)
                                    .arg(t, 0, 'g', 15)));
            QVERIFY(rel(c.points[i].fnHz, 1 / t) < 1e-9);
            QVERIFY(std::abs(c.points[i].lowerTurningPoint + amps[i]) < 1e-12);
            QVERIFY(!c.points[i].escapes);
        }
        // Beyond the separatrix: escapes.
        const FrequencyCurve e = fnVsAmplitude(m, s, {3.15});
        QVERIFY(e.points[0].escapes && std::isinf(e.points[0].periodS) && e.points[0].fnHz == 0);
    }

    void pendulum_translationEqualsRotation() {
        const double l = 0.8;
        const Model mt = Model::build(pendulum(Coordinate::Translation, l));
        const Model mr = Model::build(pendulum(Coordinate::Rotation, l));
        const StaticResult st = analyzeStatics(mt);
        QVERIFY(st.operatingPoint);
        // Linear limit: A = m at q = 0, K = m g / l.
        QVERIFY(rel(st.operatingPoint->fnHz, std::sqrt(g0 / l) / (2 * pi)) < 1e-12);
        for (double deg : {10.0, 30.0, 60.0, 85.0}) {
            const double th = deg * pi / 180;
            const double tt = periodAtAmplitude(mt, 0, l * std::sin(th));
            const double tr = periodAtAmplitude(mr, 0, th);
            QVERIFY2(rel(tt, tr) < 1e-9,
                     qPrintable(QString("%1: %2 vs %3").arg(deg).arg(tt).arg(tr)));
            QVERIFY(rel(tr, pendulumPeriod(l, th)) < 1e-9);
        }
    }

    void quarticWell_constant() {
        // ∫0^1 dx/√(1−x⁴) = Γ(1/4)²/(4√(2π)); ω = 2π/(4·√2·that) · √ε · a.
        const double integral = std::pow(boost::math::tgamma(0.25), 2) / (4 * std::sqrt(2 * pi));
        const double constant = 2 * pi / (4 * std::sqrt(2.0) * integral);
        QVERIFY(std::abs(constant - 0.8472130848) < 1e-10);
        const double eps = 4e6;
        const Model m = Model::build(polynomialWell(0, 0, eps, 1.0));
        const StaticResult s = analyzeStatics(m);
        QVERIFY(s.operatingPoint && s.operatingPoint->fnHz == 0);
        const std::vector<double> amps{1e-6, 1e-4, 1e-3, 0.01, 0.04};
        const FrequencyCurve c = fnVsAmplitude(m, s, amps);
        for (std::size_t i = 0; i < amps.size(); ++i) {
            const double fn = constant * std::sqrt(eps) * amps[i] / (2 * pi);
            QVERIFY2(
                rel(c.points[i].fnHz, fn) < 1e-9,
                qPrintable(QString("a %1: %2 vs %3").arg(amps[i]).arg(c.points[i].fnHz).arg(fn)));
        }
        // fn → 0 as a → 0, and the a = 0 point is the linear limit 0.
        const FrequencyCurve z = fnVsAmplitude(m, s, {0.0});
        QCOMPARE(z.points[0].fnHz, 0.0);
        QVERIFY(std::isinf(z.points[0].periodS));
    }

    void asymmetricWell_againstRk4() {
        // F = k1 q + k2 q² + k3 q³ with k2² < 4 k1 k3: one equilibrium, a lopsided well.
        Design d = polynomialWell(1000, 1.5e4, 1e5, 2.0);
        d.range = {-0.1, 0.1}; // q− of the largest amplitude lies beyond −0.05
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        QVERIFY(s.operatingPoint);
        for (double a : {0.005, 0.02, 0.045}) {
            double qMinus = 0;
            const double t = periodAtAmplitude(m, 0, a, 1e-10, &qMinus);
            double qMinRk = 0;
            const double tRk = rk4Period(m, a, &qMinRk);
            QVERIFY2(rel(t, tRk) < 1e-9,
                     qPrintable(
                         QString("a %1: %2 vs %3").arg(a).arg(t, 0, 'g', 12).arg(tRk, 0, 'g', 12)));
            QVERIFY(std::abs(qMinus - qMinRk) < 1e-6 * a);
            QVERIFY(qMinus < -a); // k2 > 0: softer for q < 0, so the well reaches farther out there
            const FrequencyCurve c = fnVsAmplitude(m, s, {a});
            QVERIFY(rel(c.points[0].periodS, t) < 1e-9);
        }
    }

    void escapeAndBadInput() {
        // Bistable oblique springs: beyond the escape amplitude the motion leaves the well.
        Design d = test::horizontalOnSpring(1, 1000);
        ElementData o = defaultElement("oblique_springs");
        o.numbers = {{"count", 2}, {"stiffness", 2000}, {"free_length", 0.15}, {"span", 0.1}};
        d.added.push_back(o);
        d.range = {-0.1, 0.1};
        d.operatingPoint = 0.05;
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        QVERIFY(st.well);
        const double esc = st.well->escapeAmplitude;
        const FrequencyCurve c = fnVsAmplitude(m, st, {0.5 * esc, 0.999 * esc, 1.001 * esc});
        QVERIFY(!c.points[0].escapes && c.points[0].fnHz > 0);
        QVERIFY(!c.points[1].escapes && c.points[1].fnHz < c.points[0].fnHz);
        QVERIFY(c.points[2].escapes && c.points[2].fnHz == 0);
        QVERIFY(std::isinf(periodAtAmplitude(m, st.operatingPoint->q, 1.001 * esc)));
        QVERIFY_THROWS_EXCEPTION(std::domain_error, periodAtAmplitude(m, 0.05, 0.0));
        const FrequencyCurve bad = fnVsAmplitude(m, st, {-1.0});
        QCOMPARE(bad.status, Status::BadAmplitude);

        const std::vector<double> def = defaultAmplitudes(m, st, 40);
        QCOMPARE(def.size(), std::size_t(40));
        QVERIFY(def.back() < esc && def.back() > 0.9 * esc && def.front() > 0);
    }

    void noOperatingPoint_status() {
        const Model m = Model::build(polynomialWell(-100, 0, 0, 1.0));
        const StaticResult s = analyzeStatics(m);
        const FrequencyCurve c = fnVsAmplitude(m, s, {0.01});
        QVERIFY(c.status != Status::Ok && !c.reason.empty() && c.points.empty());
        QVERIFY(defaultAmplitudes(m, s).empty());
    }
};

QTEST_APPLESS_MAIN(TestPeriod)
#include "test_period.moc"
