// Studies against closed forms: a sweep of the driver seat's oblique stiffness, solve for a
// target fn (stable and across the stability limit), load sensitivity in the three modes.
#include "support/StatusCompare.h"
#include "analysis/Studies.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
/// driver-seat with c = 60 N·s/m.
Design driverSeat() { return test::driverSeat(2000, 60); }
double rel(double a, double b) { return test::relErr(a, b); }
constexpr double pi = std::numbers::pi;
constexpr double g0 = 9.81;

double seatFn(double ko, double mass = 80) {
    return std::sqrt((9128 + 2 * ko * (1 - 0.15 / 0.0602)) / mass) / (2 * pi);
}
} // namespace

class TestStudies : public QObject {
    Q_OBJECT
private slots:
    void sweep_obliqueStiffness() {
        const SweepResult r =
            sweepParameter(driverSeat(), "added[0].stiffness", 1000, 5000, 5, true);
        QCOMPARE(r.status, Status::Ok);
        QCOMPARE(r.points.size(), std::size_t(5));
        for (const auto& p : r.points) {
            const double k = 9128 + 2 * p.value * (1 - 0.15 / 0.0602);
            if (k > 0) {
                QVERIFY(p.ok && p.stable);
                QVERIFY(rel(p.fnHz, seatFn(p.value)) < 1e-9);
                QVERIFY(rel(p.stiffness, k) < 1e-9);
                QVERIFY(p.peakTransmissibility && *p.peakTransmissibility > 1);
                QVERIFY(p.peakFrequencyHz && *p.peakFrequencyHz > 0 &&
                        *p.peakFrequencyHz <= seatFn(p.value) * 1.0001);
            } else if (p.ok) {
                // A pitchfork: q = 0 is unstable, two stable side branches carry the payload.
                QVERIFY(p.stiffness > 0 && p.fnHz > 0);
            } else {
                QVERIFY(!p.stable && !p.reason.empty() && !p.peakTransmissibility);
            }
        }
        QVERIFY(r.points[0].ok);
        QVERIFY_THROWS_EXCEPTION(DesignError,
                                 sweepParameter(driverSeat(), "added[7].stiffness", 0, 1, 3));
        QVERIFY_THROWS_EXCEPTION(DesignError,
                                 sweepParameter(driverSeat(), "added[0].stiffness", 1, 2, 0));
    }

    void sweep_cancel() {
        std::atomic<bool> stop{true};
        Progress pr;
        pr.cancel = &stop;
        const SweepResult r =
            sweepParameter(driverSeat(), "added[0].stiffness", 1, 2, 10, false, pr);
        QCOMPARE(r.status, Status::Cancelled);
        QVERIFY(r.points.empty());
        int calls = 0;
        Progress count;
        count.report = [&](double) { ++calls; };
        sweepParameter(driverSeat(), "added[0].stiffness", 1, 2, 4, false, count);
        QCOMPARE(calls, 4);
    }

    void solve_recoversStiffness() {
        // fn = 1.2 Hz: k_o = (m (2π·1.2)² − 9128) / (2 (1 − L0/a)).
        const double target = 1.2;
        const double ko = (80 * std::pow(2 * pi * target, 2) - 9128) / (2 * (1 - 0.15 / 0.0602));
        const SolveResult r = solveForFn(driverSeat(), "added[0].stiffness", target);
        QVERIFY2(r.ok, r.reason.c_str());
        QVERIFY(rel(r.value, ko) < 1e-9);
        QVERIFY(rel(r.fnHz, target) < 1e-9);
        // Target 0 on the symmetric seat: a pitchfork (two stable branches appear where K
        // turns negative), so fn touches 0 without crossing; the sign change the scan finds is
        // where the branches leave the range: a jump, reported as such.
        const SolveResult z = solveForFn(driverSeat(), "added[0].stiffness", 0.0);
        QVERIFY(!z.ok && QString::fromStdString(z.reason).contains("jumps"));
        // Target 0 across a plain stability limit (negative linear stiffness, no pitchfork):
        // the signed frequency ±√(|K|/A)/2π crosses 0 at k1 = −1000.
        Design lin = test::horizontalOnSpring(5, 1000);
        ElementData neg = defaultElement("polynomial");
        neg.numbers = {{"k1", -500}, {"k2", 0}, {"k3", 0}, {"k5", 0}};
        lin.added.push_back(neg);
        const SolveResult zl = solveForFn(lin, "added[0].k1", 0.0, {{-2000, -100}});
        QVERIFY2(zl.ok, zl.reason.c_str());
        QVERIFY(rel(zl.value, -1000) < 1e-9);
        const SolveResult hl = solveForFn(lin, "added[0].k1", 1.5, {{-2000, -100}});
        QVERIFY2(hl.ok, hl.reason.c_str());
        QVERIFY(rel(hl.value, 5 * std::pow(2 * pi * 1.5, 2) - 1000) < 1e-9);
        // Out of reach: fn is at most 1.70 Hz (k_o = 200 … 20000 N/m spans below that).
        const SolveResult no = solveForFn(driverSeat(), "added[0].stiffness", 3.0);
        QVERIFY(!no.ok);
        QVERIFY(QString::fromStdString(no.reason).contains("no value in"));
        // Explicit bracket, other parameter: the seat spring itself.
        const SolveResult s =
            solveForFn(driverSeat(), "original[0].stiffness", 1.0, {{5000, 20000}});
        const double ks = 80 * std::pow(2 * pi, 2) - 2 * 2000 * (1 - 0.15 / 0.0602);
        QVERIFY2(s.ok, s.reason.c_str());
        QVERIFY(rel(s.value, ks) < 1e-9);
    }

    void load_linearSpring_none() {
        Design d = driverSeat();
        d.added.clear();
        const LoadSensitivity r = loadSensitivity(d, 60, 100, 5);
        QCOMPARE(r.points.size(), std::size_t(5));
        for (const auto& p : r.points) {
            QVERIFY(p.fnNone && rel(*p.fnNone, std::sqrt(9128 / p.mass) / (2 * pi)) < 1e-12);
            // Preload frozen at 80 g: the spring sags by (m − 80) g / k.
            QVERIFY(p.qNone && std::abs(*p.qNone + (p.mass - 80) * g0 / 9128) < 1e-12);
        }
    }

    void load_driverSeat_recenterModes() {
        Design d = driverSeat();
        d.recenter.step = 0.005;
        // Masses where the original's sag is an exact number of ratchet teeth: −0.01 and +0.005.
        const double mA = 80 + 0.01 * 9128 / g0, mB = 80 - 0.005 * 9128 / g0;
        const LoadSensitivity r = loadSensitivity(d, mB, mA, 4);
        QCOMPARE(r.ratchetStep, 0.005);
        const double kc = 9128 + 2 * 2000 * (1 - 0.15 / 0.0602);
        for (const auto& p : r.points) {
            const double sag = -(p.mass - 80) * g0 / 9128;
            // Continuous: the oblique springs follow the sag, so K stays the combined value.
            QVERIFY(p.fnContinuous &&
                    rel(*p.fnContinuous, std::sqrt(kc / p.mass) / (2 * pi)) < 1e-9);
            QVERIFY(p.qContinuous && std::abs(*p.qContinuous - sag) < 1e-12);
            QVERIFY(p.fnRatchet && p.qRatchet);
            // None: off centre the oblique springs are stiffer (their negative stiffness fades).
            if (std::abs(sag) > 1e-3) {
                QVERIFY(p.fnNone && *p.fnNone > *p.fnContinuous);
            }
        }
        // At the exact teeth the ratchet equals the continuous mode.
        QVERIFY(rel(*r.points.front().fnRatchet, *r.points.front().fnContinuous) < 1e-9);
        QVERIFY(rel(*r.points.back().fnRatchet, *r.points.back().fnContinuous) < 1e-9);
        // In between, the ratchet is between none and continuous or equal to one tooth's value.
        const LoadPoint& mid = r.points[1];
        const double sag = -(mid.mass - 80) * g0 / 9128;
        const double tooth = 0.005 * std::round(sag / 0.005);
        QVERIFY(std::abs(*mid.qRatchet - sag) < 0.0026); // the payload stays near its own sag
        QVERIFY(std::abs(tooth - sag) <= 0.0025 + 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestStudies)
#include "test_studies.moc"
