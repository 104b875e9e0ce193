#pragma once
// Helpers of the element tests (tests/core/test_elements_*.cpp): an independent numerical
// derivative, the derivative check every element type passes, element contexts, a base design,
// the expected-DesignError check and the expression element of the expression tests.
#include "model/Catalogue.hpp"
#include "model/Model.hpp"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace isolab::elementtest {

inline constexpr double kPi = std::numbers::pi;

/// Ridders' extrapolated central difference (Numerical Recipes dfridr): an independent,
/// accurate numerical derivative (relative error ~1e-10 for smooth functions).
inline double derivative(const std::function<double(double)>& f, double x, double h) {
    constexpr int ntab = 10;
    constexpr double con = 1.4, con2 = con * con;
    double a[ntab][ntab];
    a[0][0] = (f(x + h) - f(x - h)) / (2 * h);
    double best = a[0][0], err = 1e300;
    for (int i = 1; i < ntab; ++i) {
        h /= con;
        a[0][i] = (f(x + h) - f(x - h)) / (2 * h);
        double fac = con2;
        for (int j = 1; j <= i; ++j) {
            a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1);
            fac *= con2;
            const double e =
                std::max(std::abs(a[j][i] - a[j - 1][i]), std::abs(a[j][i] - a[j - 1][i - 1]));
            if (e <= err) {
                err = e;
                best = a[j][i];
            }
        }
        if (std::abs(a[i][i] - a[i - 1][i - 1]) >= 2 * err)
            break;
    }
    return best;
}

inline bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

inline QString num(double v) { return QString::number(v, 'g', 15); }

inline ElementContext translation(double mass = 10) {
    ElementContext c;
    c.mass = mass;
    return c;
}
inline ElementContext rotation(double mass = 10, double arm = 0.3) {
    ElementContext c;
    c.mass = mass;
    c.coordinate = Coordinate::Rotation;
    c.arm = arm;
    return c;
}

/// A default element of the type, made buildable (no "balance").
inline ElementData buildable(const std::string& type) {
    ElementData e = defaultElement(type);
    if (type == "linear_spring") {
        e.balance.clear();
        e.numbers["preload"] = 50;
    }
    return e;
}

/// Checks, at every point: U from double, Jet2 and Jet6 agree; F = dU/dx and K = dF/dx
/// numerically; Jet6's third and fourth coefficients against differences of K (unless
/// `numericalElement`, whose own derivatives are differences); a non-trivial input jet is
/// composed correctly.
inline void checkDerivatives(const Element& el, const std::vector<double>& xs, double h,
                      const QString& what, bool numericalElement = false) {
    double uScale = 0, fScale = 0, kScale = 0, k1Scale = 0, k2Scale = 0;
    for (double x : xs) {
        const Jet6 j = el.energy(Jet6::variable(x));
        uScale = std::max(uScale, std::abs(j.c[0]));
        fScale = std::max(fScale, std::abs(j.c[1]));
        kScale = std::max(kScale, std::abs(2 * j.c[2]));
        k1Scale = std::max(k1Scale, std::abs(6 * j.c[3]));
        k2Scale = std::max(k2Scale, std::abs(24 * j.c[4]));
    }
    const double span = xs.back() - xs.front();
    fScale += uScale / span + 1e-300;
    kScale += fScale / span;
    k1Scale += kScale / span;
    k2Scale += k1Scale / span;
    for (double x : xs) {
        const double u = el.energy(x);
        const Jet2 j2 = el.energy(Jet2::variable(x));
        const Jet6 j6 = el.energy(Jet6::variable(x));
        const QString at = what + " at x = " + num(x);
        QVERIFY2(std::isfinite(u) && std::isfinite(j2.c[2]) && std::isfinite(j6.c[4]),
                 qPrintable(at + ": not finite"));
        QVERIFY2(near(u, j2.c[0], 1e-12 * uScale + 1e-300) && near(u, j6.c[0], 1e-12 * uScale),
                 qPrintable(at + ": U double/Jet2/Jet6 " + num(u) + " " + num(j2.c[0]) + " " +
                            num(j6.c[0])));
        QVERIFY2(near(j2.c[1], j6.c[1], 1e-10 * fScale),
                 qPrintable(at + ": F Jet2/Jet6 " + num(j2.c[1]) + " " + num(j6.c[1])));
        QVERIFY2(near(j2.c[2], j6.c[2], 1e-10 * kScale),
                 qPrintable(at + ": K Jet2/Jet6 " + num(2 * j2.c[2]) + " " + num(2 * j6.c[2])));

        const double fNum = derivative([&](double v) { return el.energy(v); }, x, h);
        QVERIFY2(near(j2.c[1], fNum, 1e-7 * fScale),
                 qPrintable(at + ": F = " + num(j2.c[1]) + ", numerical dU/dx = " + num(fNum)));
        const double kNum =
            derivative([&](double v) { return el.energy(Jet2::variable(v)).c[1]; }, x, h);
        QVERIFY2(near(2 * j2.c[2], kNum, 1e-7 * kScale),
                 qPrintable(at + ": K = " + num(2 * j2.c[2]) + ", numerical dF/dx = " +
                            num(kNum)));
        if (!numericalElement) {
            const double k1Num = derivative(
                [&](double v) { return 2 * el.energy(Jet2::variable(v)).c[2]; }, x, h);
            QVERIFY2(near(6 * j6.c[3], k1Num, 1e-6 * k1Scale),
                     qPrintable(at + ": U''' = " + num(6 * j6.c[3]) + ", numerical " +
                                num(k1Num)));
            const double k2Num = derivative(
                [&](double v) { return 6 * el.energy(Jet6::variable(v)).c[3]; }, x, h);
            QVERIFY2(near(24 * j6.c[4], k2Num, 1e-5 * k2Scale),
                     qPrintable(at + ": U'''' = " + num(24 * j6.c[4]) + ", numerical " +
                                num(k2Num)));
        }
        // A general input jet (x0 + t + 0.3 t² − 0.2 t³) is the composition of the series.
        Jet6 in = Jet6::variable(x);
        in.c[2] = 0.3;
        in.c[3] = -0.2;
        const Jet6 general = el.energy(in);
        const Jet6 composed = compose(j6, in);
        for (int k = 0; k <= 6; ++k) {
            const double tol = 1e-9 * (uScale + fScale + kScale + k1Scale + k2Scale);
            QVERIFY2(near(general.c[k], composed.c[k], numericalElement ? 1e3 * tol : tol),
                     qPrintable(at + ": general jet coefficient " + QString::number(k)));
        }
    }
}

/// 13 points spread over [a, b], off any round grid.
inline std::vector<double> points(double a, double b) {
    std::vector<double> xs;
    for (int i = 0; i < 13; ++i)
        xs.push_back(a + (i + 0.37) * (b - a) / 13.0);
    return xs;
}

inline Design baseDesign(double mass = 10) {
    Design d;
    d.payload.mass = mass;
    d.range = {-0.02, 0.02};
    return d;
}

/// Expects Model::build to throw a DesignError whose path is `path`.
inline void expectError(const Design& d, const QString& path) {
    try {
        (void)Model::build(d);
        QFAIL(qPrintable("expected DesignError at " + path));
    } catch (const DesignError& e) {
        QVERIFY2(QString::fromStdString(e.path()) == path,
                 qPrintable("expected path " + path + ", got " + QString::fromStdString(e.path()) +
                            " (" + QString::fromStdString(e.message()) + ")"));
        QVERIFY(!e.message().empty());
    }
}

/// An expression element's data: energy `expression` in q with named `constants`.
inline ElementData expressionData(const std::string& expression,
                                  const std::map<std::string, double>& constants) {
    ElementData e;
    e.type = "expression";
    e.expression = expression;
    e.constants = constants;
    return e;
}

/// expressionData() made an element of a translation coordinate at `path`.
inline ElementPtr expressionElement(const std::string& expression,
                                    const std::map<std::string, double>& constants,
                                    const std::string& path = "added[0]") {
    return makeElement(expressionData(expression, constants), translation(), path);
}

} // namespace isolab::elementtest
