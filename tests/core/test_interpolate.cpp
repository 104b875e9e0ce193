// The interpolation helper (core/numerics/Interpolate.hpp) against closed forms: a straight line
// and a power law are reproduced exactly between the points, a curve's chord in between, the
// table's own values at the points; outside the table the end value (Clamp) or none (None).
#include "numerics/Interpolate.hpp"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace isolab;

namespace {

bool near(double got, double want, double rel = 1e-13) {
    return std::abs(got - want) <= rel * std::max(1.0, std::abs(want));
}

} // namespace

class TestInterpolate : public QObject {
    Q_OBJECT
private slots:
    void lerpIsTheStraightLine() {
        // y = 3x − 2 through (1, 1) and (4, 10).
        QCOMPARE(lerp(1, 1, 4, 10, 1), 1.0);
        QCOMPARE(lerp(1, 1, 4, 10, 4), 10.0);
        QVERIFY(near(lerp(1, 1, 4, 10, 2.5), 3 * 2.5 - 2));
        // Beyond the two points it extrapolates along the same line (both sides).
        QVERIFY(near(lerp(1, 1, 4, 10, 7), 3 * 7.0 - 2));
        QVERIFY(near(lerp(1, 1, 4, 10, -2), 3 * -2.0 - 2));
        // A zero-width segment: the first value, not NaN.
        QCOMPARE(lerp(2, 5, 2, 9, 2), 5.0);
    }

    void logLerpIsThePowerLaw() {
        // S = 5 f^−1.5 through f = 0.5 and 8: the same law everywhere on that segment.
        const auto s = [](double f) { return 5 * std::pow(f, -1.5); };
        QCOMPARE(logLerp(0.5, s(0.5), 8, s(8), 0.5), s(0.5));
        QCOMPARE(logLerp(0.5, s(0.5), 8, s(8), 8), s(8));
        for (double f : {0.7, 1.0, 2.2, 5.0})
            QVERIFY2(near(logLerp(0.5, s(0.5), 8, s(8), f), s(f)), qPrintable(QString::number(f)));
        QCOMPARE(logLerp(3, 2, 3, 7, 3), 2.0);
    }

    void tableLinearInside() {
        // A non-uniform grid of y = x²: the table's values at the points, the chord between.
        const std::vector<double> xs{-1, 0, 0.5, 2, 5};
        std::vector<double> ys;
        for (double x : xs)
            ys.push_back(x * x);
        for (std::size_t i = 0; i < xs.size(); ++i)
            QCOMPARE(*interpolate(xs, ys, xs[i], Outside::None), ys[i]);
        const auto chord = [&](double x0, double x1, double x) {
            return (x0 * x0 * (x1 - x) + x1 * x1 * (x - x0)) / (x1 - x0);
        };
        for (double x : {-0.9, -0.2, 0.3, 1.1, 1.99, 3.7})
            for (std::size_t i = 1; i < xs.size(); ++i)
                if (x > xs[i - 1] && x < xs[i])
                    QVERIFY2(near(*interpolate(xs, ys, x, Outside::None), chord(xs[i - 1], xs[i], x)),
                             qPrintable(QString::number(x)));
        // A straight line is reproduced exactly whatever the grid.
        std::vector<double> line;
        for (double x : xs)
            line.push_back(-4 * x + 0.25);
        for (double x : {-0.75, 0.01, 1.3, 4.99})
            QVERIFY(near(*interpolate(xs, line, x, Outside::Clamp), -4 * x + 0.25));
    }

    void tableOutside() {
        const std::vector<double> xs{1, 2, 4}, ys{10, 20, 0};
        // Clamp: the end values, however far out (no extrapolation of the end slopes).
        QCOMPARE(*interpolate(xs, ys, 0.5, Outside::Clamp), 10.0);
        QCOMPARE(*interpolate(xs, ys, -100, Outside::Clamp), 10.0);
        QCOMPARE(*interpolate(xs, ys, 4.5, Outside::Clamp), 0.0);
        QCOMPARE(*interpolate(xs, ys, 1e9, Outside::Clamp), 0.0);
        // None: nothing outside, but the ends themselves are inside.
        QVERIFY(!interpolate(xs, ys, 0.999, Outside::None));
        QVERIFY(!interpolate(xs, ys, 4.001, Outside::None));
        QCOMPARE(*interpolate(xs, ys, 1, Outside::None), 10.0);
        QCOMPARE(*interpolate(xs, ys, 4, Outside::None), 0.0);
        QVERIFY(near(*interpolate(xs, ys, 3, Outside::None), 10.0));
    }

    void tableLogLog() {
        const auto s = [](double f) { return 0.02 * std::pow(f, 2.5); };
        const std::vector<double> f{0.1, 1, 10, 100};
        std::vector<double> v;
        for (double x : f)
            v.push_back(s(x));
        for (double x : {0.15, 0.9, 3.3, 42.0})
            QVERIFY2(near(*interpolate(f, v, x, Outside::None, Scale::LogLog), s(x), 1e-12),
                     qPrintable(QString::number(x)));
        // The same table joined linearly is not the power law (the scale is used).
        QVERIFY(!near(*interpolate(f, v, 3.3, Outside::None), s(3.3), 1e-3));
    }

    void degenerateTables() {
        const std::vector<double> none;
        QVERIFY(!interpolate(none, none, 1, Outside::Clamp));
        const std::vector<double> one{2}, oneY{7};
        QCOMPARE(*interpolate(one, oneY, 2, Outside::None), 7.0);
        QCOMPARE(*interpolate(one, oneY, 3, Outside::Clamp), 7.0);
        QVERIFY(!interpolate(one, oneY, 3, Outside::None));
        const std::vector<double> xs{0, 1}, shorter{1};
        QVERIFY(!interpolate(xs, shorter, 0.5, Outside::Clamp));
        QVERIFY(!interpolate(xs, std::vector<double>{0, 1}, std::nan(""), Outside::Clamp));
        // A repeated x (a step): the segment before it up to the step, the one after beyond.
        const std::vector<double> sx{0, 1, 1, 2}, sy{0, 1, 5, 6};
        QCOMPARE(*interpolate(sx, sy, 1, Outside::None), 1.0);
        QVERIFY(near(*interpolate(sx, sy, 0.5, Outside::None), 0.5));
        QVERIFY(near(*interpolate(sx, sy, 1.5, Outside::None), 5.5));
    }
};

QTEST_APPLESS_MAIN(TestInterpolate)
#include "test_interpolate.moc"
