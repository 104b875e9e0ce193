// The fast stepped sine (issue 17) against the exact one: the Chebyshev force fit's error bound
// at random points for every element type that uses it, and the bundled examples' sweeps with
// the fit and the shooting starts against the elements evaluated exactly and every transient
// integrated in full (the path of before): the same jumps (0.1 %) and transmissibilities (1e-4).
#include "support/Designs.h"
#include "analysis/Dynamics.hpp"
#include "analysis/ForceField.hpp"
#include "ProjectFile.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace isolab;

namespace {

Design exampleDesign(const char* name) {
    return ProjectFile::read(QString(ISOLAB_EXAMPLES_DIR "/") + name + ".isolab").design;
}

/// One element (horizontal: no weight), range inside its domain.
Design single(ElementData e, std::array<double, 2> range,
              Coordinate coordinate = Coordinate::Translation) {
    Design d;
    d.payload.mass = 2;
    d.payload.orientation = Orientation::Horizontal;
    d.payload.coordinate = coordinate;
    d.original.push_back(std::move(e));
    d.range = range;
    return d;
}

ElementData element(const char* type, std::map<std::string, double> numbers) {
    ElementData e = defaultElement(type);
    for (const auto& [k, v] : numbers)
        e.numbers[k] = v;
    e.balance.clear();
    return e;
}

/// Worst |fit − exact| at n random points of the fitted interval, relative to the local force
/// scale: the largest of |F| and of the sum Σ|F_i| of the forces that cancel in F, at the point
/// and half a percent of the interval to each side (a pointwise relative error is meaningless
/// where F crosses zero). The fit must be in use.
double worstFitError(const Model& m, int n = 4000) {
    detail::WellBounds b;
    b.lo = m.design().range[0];
    b.hi = m.design().range[1];
    const auto [dlo, dhi] = m.definedInterval();
    b.lo = std::max(b.lo, dlo + 1e-9 * std::max(1.0, std::abs(dlo)));
    b.hi = std::min(b.hi, dhi - 1e-9 * std::max(1.0, std::abs(dhi)));
    const detail::ForceField field(m, b);
    if (!field.approximated())
        return std::numeric_limits<double>::infinity();
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(b.lo, b.hi);
    double worst = 0;
    for (int i = 0; i < n; ++i) {
        const double q = u(rng);
        double mag = 0, scale = 0;
        const double exact = m.force(Group::Total, q, &mag);
        for (const double side : {-1.0, 0.0, 1.0}) {
            const double qs = std::clamp(q + side * 0.005 * (b.hi - b.lo), b.lo, b.hi);
            scale = std::max({scale, std::abs(m.force(Group::Total, qs, &mag)), mag});
        }
        worst = std::max(worst, std::abs(field.force(q) - exact) / scale);
    }
    return worst;
}

struct Agreement {
    double worstT = 0;  ///< relative, over the points both sweeps share
    double worstJump = 0;
    bool sameJumps = true;
};

Agreement compare(const FrfResult& ref, const FrfResult& fast) {
    Agreement a;
    for (auto [r, f] : {std::pair{&ref.up, &fast.up}, std::pair{&ref.down, &fast.down}})
        for (std::size_t i = 0; i < r->frequencyHz.size(); ++i)
            for (std::size_t j = 0; j < f->frequencyHz.size(); ++j)
                if (f->frequencyHz[j] == r->frequencyHz[i])
                    a.worstT = std::max(a.worstT, std::abs(f->transmissibility[j] /
                                                               r->transmissibility[i] - 1));
    for (auto [r, f] : {std::pair{ref.summary.jumpUpHz, fast.summary.jumpUpHz},
                        std::pair{ref.summary.jumpDownHz, fast.summary.jumpDownHz}}) {
        if (r.has_value() != f.has_value())
            a.sameJumps = false;
        else if (r)
            a.worstJump = std::max(a.worstJump, std::abs(*f / *r - 1));
    }
    return a;
}

} // namespace

class TestDynamicsSpeed : public QObject {
    Q_OBJECT
private slots:
    void fitErrorBoundEveryAnalyticElement_data() {
        QTest::addColumn<int>("which");
        const char* names[] = {"linear_spring", "oblique_springs", "pendulum",
                               "inverted_pendulum", "air_spring", "euler_spring", "magnets",
                               "zero_length_spring", "polynomial", "series", "total (example)"};
        for (int i = 0; i < 11; ++i)
            QTest::newRow(names[i]) << i;
    }
    void fitErrorBoundEveryAnalyticElement() {
        QFETCH(int, which);
        std::vector<Design> designs;
        switch (which) {
        case 0:
            designs.push_back(single(element("linear_spring", {{"stiffness", 4000}, {"preload", 3}}), {-0.05, 0.05}));
            break;
        case 1:
            designs.push_back(single(element("oblique_springs", {{"count", 2}, {"stiffness", 5000}, {"free_length", 0.1}, {"span", 0.05}}), {-0.08, 0.08}));
            break;
        case 2: // translation, close to its singularity |q| → l, and rotation
            designs.push_back(single(element("pendulum", {{"length", 1}}), {-0.999, 0.999}));
            designs.push_back(single(element("pendulum", {{"length", 1}}), {-1.5, 1.5}, Coordinate::Rotation));
            break;
        case 3:
            designs.push_back(single(element("inverted_pendulum", {{"mass", 3}, {"length", 0.5}}), {-0.4, 0.4}));
            break;
        case 4:
            designs.push_back(single(element("air_spring", {{"area", 0.01}, {"volume", 0.002}, {"pressure", 4e5}}), {-0.1, 0.1}));
            break;
        case 5: // the balanced example's columns, and a wide stroke
            designs.push_back(single(element("euler_spring", {{"count", 4}, {"length", 0.15}, {"flexural_rigidity", 0.05}, {"precompression", 0.0313}}), {-0.03, 0.03}));
            designs.push_back(single(element("euler_spring", {{"count", 1}, {"length", 0.1}, {"flexural_rigidity", 1}, {"precompression", 0.1}}), {-0.05, 0.09}));
            break;
        case 6:
            designs.push_back(single(test::magnetPair(5, 0.02, "repel"), {-0.015, 0.015}));
            designs.push_back(single(test::magnetPair(5, 0.02, "attract"), {-0.019, 0.019}));
            break;
        case 7:
            designs.push_back(single(element("zero_length_spring", {{"stiffness", 98.1}, {"free_length", 0}, {"anchor_radius", 0.2}, {"anchor_tilt", 0.005}, {"attach_radius", 0.25}}), {-0.3, 0.3}, Coordinate::Rotation));
            designs.push_back(single(element("zero_length_spring", {{"stiffness", 98.1}, {"free_length", 0.02}, {"anchor_radius", 0.2}, {"anchor_tilt", 0.005}, {"attach_radius", 0.25}}), {-0.3, 0.3}, Coordinate::Rotation));
            break;
        case 8:
            designs.push_back(single(element("polynomial", {{"k1", 100}, {"k2", 30}, {"k3", 1e5}, {"k5", 1e7}}), {-0.1, 0.1}));
            break;
        case 9:
            designs.push_back(exampleDesign("series-negative-stiffness"));
            designs.back().original.clear();
            designs.back().payload.orientation = Orientation::Horizontal;
            break;
        default:
            for (const char* n : {"euler-spring", "series-negative-stiffness", "lacoste",
                                  "driver-seat", "carrella-qzs", "horizontal-pendulum",
                                  "negative-stiffness-vertical", "air-spring"})
                designs.push_back(exampleDesign(n));
        }
        for (const Design& d : designs) {
            const Model m = Model::build(d);
            QVERIFY(m.analyticForce());
            const double worst = worstFitError(m);
            qInfo("worst relative error of the fit %.3g", worst);
            QVERIFY(worst < 1e-10);
        }
    }

    void tableAndFormulaStayExact() {
        ElementData t = defaultElement("force_table");
        Design d = single(t, {-0.01, 0.01});
        QVERIFY(!Model::build(d).analyticForce());
    }

    /// Every slow example and every one with jumps, fast against the path of before (exact
/// elements, full transients).
    void examplesAgreeWithExactPath_data() {
        QTest::addColumn<QString>("name");
        for (const char* n : {"euler-spring", "lacoste", "series-negative-stiffness",
                              "horizontal-pendulum", "carrella-qzs", "negative-stiffness-vertical",
                              "machine-mount", "driver-seat", "air-spring"})
            QTest::newRow(n) << QString(n);
    }
    void examplesAgreeWithExactPath() {
        QFETCH(QString, name);
        // 60 frequencies, not the examples' 200: the exact reference costs ~2 min at 200 (more
        // under the sanitizers), and both paths see the same grid either way.
        Design d = exampleDesign(name.toUtf8().constData());
        d.excitation.points = 60;
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        FrfOptions o;
        o.method = FrfMethod::Time;
        FrfOptions exact = o;
        exact.approximateForce = false;
        exact.shootingStart = false;
        // 100 times tighter: at 1e-6 a lightly damped point stops with a residual transient of
        // up to 1e-4 relative (the old up and down sweeps differ by that much at 20 Hz on
        // carrella-qzs), which would hide the comparison.
        exact.steadyTol = 1e-8;
        exact.maxWallSeconds = 600;
        QElapsedTimer timer;
        timer.start();
        const FrfResult ref = timeFrf(m, st, exact);
        const qint64 tRef = timer.restart();
        const FrfResult fast = timeFrf(m, st, o);
        const qint64 tFast = timer.elapsed();
        QCOMPARE(ref.status, Status::Ok);
        QCOMPARE(fast.status, Status::Ok);
        const Agreement a = compare(ref, fast);
        qInfo("%s: exact %lld ms, fast %lld ms; worst T %.2g, worst jump %.2g", qPrintable(name),
              tRef, tFast, a.worstT, a.worstJump);
        QVERIFY(a.sameJumps);
        QVERIFY(a.worstJump < 1e-3);
        QVERIFY(a.worstT < 1e-4);
    }

    /// Shooting starts alone (force law the same): the jumps of the cold sweep.
    void shootingStartsKeepTheJumps() {
        Design d;
        d.payload.mass = 1;
        d.payload.orientation = Orientation::Horizontal;
        const double k1 = 4 * M_PI * M_PI;
        d.original.push_back(element("polynomial", {{"k1", k1}, {"k2", 0}, {"k3", 150 * k1}, {"k5", 0}}));
        d.viscousDamping = 2 * 0.02 * std::sqrt(k1);
        d.range = {-0.5, 0.5};
        d.excitation = {0.002, 0.6, 1.8, 60};
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        FrfOptions o;
        o.method = FrfMethod::Time;
        FrfOptions cold = o;
        cold.shootingStart = false;
        const FrfResult a = timeFrf(m, st, cold), b = timeFrf(m, st, o);
        QVERIFY(a.summary.jumpDownHz && a.summary.jumpUpHz);
        const Agreement g = compare(a, b);
        qInfo("worst T %.2g, worst jump %.2g", g.worstT, g.worstJump);
        QVERIFY(g.sameJumps);
        QVERIFY(g.worstJump < 1e-3);
        QVERIFY(g.worstT < 1e-4);
    }
};

QTEST_GUILESS_MAIN(TestDynamicsSpeed)
#include "test_dynamics_speed.moc"
