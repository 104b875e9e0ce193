// The harmonic-balance branch walked from both ends of the frequency range (the default)
// against the single walk from f_min (FrfOptions::hbTwoEnds = false), and the two walks on two
// threads against the same two one after the other. The points past the meeting differ by
// construction; the folds, their kinds and the summary must not, and every point must still
// be a solution; running the walks in parallel must not change a single bit.
#include "support/Designs.h"
#include "analysis/Dynamics.hpp"
#include "analysis/HarmonicBalance.hpp"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace isolab;

namespace {

struct Case {
    const char* name;
    Design design;
};

/// The bundled examples the core tests can build, at several drives (the meeting point moves
/// relative to the folds; the largest leave the range), plus a damped driver seat and a
/// linear spring–mass.
std::vector<Case> cases() {
    std::vector<Case> out;
    for (double y : {0.0005, 0.0008, 0.001, 0.0012, 0.0015, 0.002}) {
        Design d = test::carrellaQzs();
        d.excitation.amplitude = y;
        out.push_back({"carrella-qzs", d});
    }
    for (double y : {0.0002, 0.0003, 0.0005, 0.0007, 0.001}) {
        Design d = test::seriesNegativeStiffness();
        d.excitation.amplitude = y;
        out.push_back({"series-negative-stiffness", d});
    }
    out.push_back({"lacoste", test::lacosteExample()});
    Design seat = test::driverSeat(2000, 200);
    seat.excitation = {0.01, 0.2, 10, 200};
    out.push_back({"driver-seat", seat});
    Design lin = test::linearSpringMass(0.05);
    lin.excitation = {0.001, 0.1, 100, 100};
    out.push_back({"linear", lin});
    return out;
}

FrfOptions hbOptions(bool twoEnds, bool parallel) {
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.hbTwoEnds = twoEnds;
    o.parallel = parallel;
    return o;
}

bool samePoints(const HbBranch& a, const HbBranch& b) {
    if (a.points.size() != b.points.size())
        return false;
    for (std::size_t i = 0; i < a.points.size(); ++i)
        if (a.points[i].coefficients != b.points[i].coefficients ||
            a.points[i].frequencyHz != b.points[i].frequencyHz)
            return false;
    return true;
}

QString hz(const std::optional<double>& f) { return f ? QString::number(*f, 'g', 10) : "none"; }

/// Both absent, or both present and within `rel` of each other.
bool agree(const std::optional<double>& a, const std::optional<double>& b, double rel) {
    if (!a || !b)
        return !a && !b;
    return std::abs(*a - *b) <= rel * std::abs(*b);
}

} // namespace

class TestHarmonicBalanceTwoEnds : public QObject {
    Q_OBJECT
private slots:
    void parallelEqualsSerialBitwise() {
        for (const Case& c : cases()) {
            const Model m = Model::build(c.design);
            const StaticResult s = analyzeStatics(m);
            const HbBranch par = traceHarmonicBalance(m, s, hbOptions(true, true));
            const HbBranch ser = traceHarmonicBalance(m, s, hbOptions(true, false));
            QVERIFY2(par.status == ser.status && par.reason == ser.reason, c.name);
            QVERIFY2(samePoints(par, ser), c.name);
            QCOMPARE(par.folds.size(), ser.folds.size());
            for (std::size_t k = 0; k < par.folds.size(); ++k) {
                QCOMPARE(par.folds[k].frequencyHz, ser.folds[k].frequencyHz);
                QCOMPARE(par.folds[k].jumpDown, ser.folds[k].jumpDown);
                QCOMPARE(par.folds[k].before, ser.folds[k].before);
            }
            for (std::size_t i = 0; i < par.points.size(); ++i)
                QCOMPARE(par.points[i].arcLength, ser.points[i].arcLength);
        }
    }

    void twoEndsAgreeWithOneWalk() {
        for (const Case& c : cases()) {
            const Model m = Model::build(c.design);
            const StaticResult s = analyzeStatics(m);
            const HbBranch two = traceHarmonicBalance(m, s, hbOptions(true, true));
            const HbBranch one = traceHarmonicBalance(m, s, hbOptions(false, false));
            QVERIFY2(two.status == one.status && two.reason == one.reason,
                     qPrintable(QString("%1: %2; %3").arg(c.name, QString::fromStdString(two.reason),
                                                          QString::fromStdString(one.reason))));
            if (one.status != Status::Ok) {
                // The walk from f_min ended before the meeting (here: the orbit left the
                // range), so the branch is the single walk's, up to where it ended.
                QVERIFY2(samePoints(two, one), c.name);
                continue;
            }
            // The walks met: had the walk from f_max been dropped, the walk from f_min would
            // have gone on alone and given the single walk's points exactly.
            QVERIFY2(!samePoints(two, one), c.name);
            // One branch from f_min to f_max, in arc-length order, no step much longer than the
            // continuation's largest, 1 along the tangent plus the corrector's move (a gap
            // would mean a piece left out at the join).
            QCOMPARE(two.points.front().frequencyHz, one.points.front().frequencyHz);
            QVERIFY2(std::abs(two.points.back().frequencyHz / one.points.back().frequencyHz - 1) < 1e-12,
                     c.name);
            for (std::size_t i = 1; i < two.points.size(); ++i)
                QVERIFY2(two.points[i].arcLength > two.points[i - 1].arcLength &&
                             two.points[i].arcLength - two.points[i - 1].arcLength <= 1.05,
                         qPrintable(QString("%1: step %2 at point %3").arg(c.name)
                                        .arg(two.points[i].arcLength - two.points[i - 1].arcLength)
                                        .arg(i)));
            QVERIFY2(two.folds.size() == one.folds.size(),
                     qPrintable(QString("%1: %2 folds vs %3").arg(c.name).arg(two.folds.size())
                                    .arg(one.folds.size())));
            for (std::size_t k = 0; k < two.folds.size(); ++k) {
                const FrfFold &a = two.folds[k], &b = one.folds[k];
                QVERIFY2(std::abs(a.frequencyHz / b.frequencyHz - 1) < 1e-6 &&
                             std::abs(a.transmissibility / b.transmissibility - 1) < 1e-6 &&
                             a.jumpDown == b.jumpDown,
                         qPrintable(QString("%1 fold %2: %3 Hz vs %4 Hz").arg(c.name).arg(k)
                                        .arg(a.frequencyHz, 0, 'g', 10).arg(b.frequencyHz, 0, 'g', 10)));
                // `before` indexes the branch's own points: the fold, an extremum of the
                // frequency along the arc, lies at or beyond both neighbours and close to them.
                const double f0 = two.points[a.before].frequencyHz,
                             f1 = two.points[a.before + 1].frequencyHz, f = a.frequencyHz;
                QVERIFY2((f - f0) * (f - f1) >= -1e-12 * f * f && std::abs(f0 / f - 1) < 1e-2 &&
                             std::abs(f1 / f - 1) < 1e-2,
                         qPrintable(QString("%1 fold %2 at %3 Hz between %4 and %5 Hz").arg(c.name)
                                        .arg(k).arg(f, 0, 'g', 10).arg(f0, 0, 'g', 10).arg(f1, 0, 'g', 10)));
            }
            // Stability is a property of the point: a stable point of one branch is stable on
            // the other at the same frequency and amplitude; count-wise the unstable stretch
            // between folds exists on both.
            const auto unstable = [](const HbBranch& b) {
                int n = 0;
                for (const HbPoint& p : b.points)
                    n += p.stable ? 0 : 1;
                return n;
            };
            QCOMPARE(unstable(two) > 0, unstable(one) > 0);

            const FrfResult r2 = computeFrf(m, s, hbOptions(true, true));
            const FrfResult r1 = computeFrf(m, s, hbOptions(false, false));
            const FrfSummary &a = r2.summary, &b = r1.summary;
            QVERIFY2(agree(a.jumpDownHz, b.jumpDownHz, 1e-6) && agree(a.jumpUpHz, b.jumpUpHz, 1e-6),
                     qPrintable(QString("%1: jumps %2, %3 vs %4, %5").arg(c.name).arg(hz(a.jumpDownHz))
                                    .arg(hz(a.jumpUpHz)).arg(hz(b.jumpDownHz)).arg(hz(b.jumpUpHz))));
            QVERIFY2(agree(a.peakTransmissibility, b.peakTransmissibility, 1e-4) &&
                         agree(a.peakFrequencyHz, b.peakFrequencyHz, 1e-4) &&
                         agree(a.isolationOnsetHz, b.isolationOnsetHz, 1e-4),
                     qPrintable(QString("%1: peak %2 at %3, onset %4 vs %5 at %6, %7").arg(c.name)
                                    .arg(hz(a.peakTransmissibility)).arg(hz(a.peakFrequencyHz))
                                    .arg(hz(a.isolationOnsetHz)).arg(hz(b.peakTransmissibility))
                                    .arg(hz(b.peakFrequencyHz)).arg(hz(b.isolationOnsetHz))));
            QVERIFY2(std::abs(r2.truncation.value_or(0) - r1.truncation.value_or(0)) <=
                         1e-3 * r1.truncation.value_or(0) + 1e-14,
                     c.name);
        }
    }

    void meetingOnEitherSideOfAFold() {
        // The walks meet where the walk from f_min reaches the frequency at which the walk
        // from f_max stopped. For the NLvib Duffing oscillator between 0.15 Hz and f_max just
        // above 0.2437 Hz that meeting moves from the upper branch (before the jump-up fold)
        // to the lower one (after it) as f_max grows by a few millionths: the folds, their
        // kinds and the branch's continuity must not notice.
        bool before = false, after = false;
        for (int i = 0; i <= 40; ++i) {
            Design d = test::nlvibDuffing(0.18);
            d.excitation.fMin = 0.15;
            d.excitation.fMax = 0.24370 + 0.0001 * i / 40;
            const Model m = Model::build(d);
            const StaticResult s = analyzeStatics(m);
            const HbBranch two = traceHarmonicBalance(m, s, hbOptions(true, true));
            const HbBranch one = traceHarmonicBalance(m, s, hbOptions(false, false));
            QCOMPARE(two.status, Status::Ok);
            QCOMPARE(one.status, Status::Ok);
            std::size_t first = 0;
            while (first < std::min(two.points.size(), one.points.size()) &&
                   two.points[first].coefficients == one.points[first].coefficients)
                ++first;
            QVERIFY(first > 0 && first < two.points.size());
            QVERIFY(!two.folds.empty());
            QCOMPARE(two.folds.size(), one.folds.size());
            for (std::size_t k = 0; k < two.folds.size(); ++k) {
                QVERIFY2(std::abs(two.folds[k].frequencyHz / one.folds[k].frequencyHz - 1) < 1e-6,
                         qPrintable(QString("f_max = %1 Hz, fold %2: %3 vs %4 Hz")
                                        .arg(d.excitation.fMax, 0, 'g', 10).arg(k)
                                        .arg(two.folds[k].frequencyHz, 0, 'g', 10)
                                        .arg(one.folds[k].frequencyHz, 0, 'g', 10)));
                QCOMPARE(two.folds[k].jumpDown, one.folds[k].jumpDown);
            }
            (first <= two.folds.back().before ? before : after) = true;
            for (std::size_t j = 1; j < two.points.size(); ++j)
                QVERIFY(two.points[j].arcLength - two.points[j - 1].arcLength <= 1.05);
        }
        QVERIFY2(before && after, "the scan no longer moves the meeting across the fold");
    }

    void shortRangeIsOneWalk() {
        // Below sixteen of the largest steps the range is walked from f_min alone.
        Design d = test::linearSpringMass(0.05);
        d.excitation = {0.001, 9.9, 10.1, 5};
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        QVERIFY(samePoints(traceHarmonicBalance(m, s, hbOptions(true, true)),
                           traceHarmonicBalance(m, s, hbOptions(false, false))));
    }
};

QTEST_GUILESS_MAIN(TestHarmonicBalanceTwoEnds)
#include "test_harmonic_balance_two_ends.moc"
