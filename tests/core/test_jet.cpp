// Jets against closed-form derivatives.
#include "numerics/Jet.hpp"

#include <QtTest>

#include <cmath>

using namespace isolab;

class TestJet : public QObject {
    Q_OBJECT
private slots:
    void arithmeticMatchesClosedForm() {
        const double x0 = 0.37;
        const auto x = Jet<6>::variable(x0);
        // f = x^3 / (1 + x): derivatives by the quotient rule, checked at order 1 and 2.
        const auto f = x * x * x / (1.0 + x);
        const double d1 = (3 * x0 * x0 * (1 + x0) - x0 * x0 * x0) / std::pow(1 + x0, 2);
        QVERIFY(std::abs(f.value() - x0 * x0 * x0 / (1 + x0)) < 1e-15);
        QVERIFY(std::abs(f.derivative(1) - d1) < 1e-13);
        // (x^3/(1+x))'' = 2 x (x² + 3x + 3)/(1+x)^3
        const double d2 = 2 * x0 * (x0 * x0 + 3 * x0 + 3) / std::pow(1 + x0, 3);
        QVERIFY(std::abs(f.derivative(2) - d2) < 1e-12);
    }
    void elementaryFunctions() {
        const double x0 = 0.8;
        const auto x = Jet<6>::variable(x0);
        const auto s = sin(x), c = cos(x), e = exp(x), l = log(x), r = sqrt(x), p = pow(x, 2.5);
        for (int k = 0; k <= 6; ++k) {
            const double sk = std::sin(x0 + k * M_PI / 2), ck = std::cos(x0 + k * M_PI / 2);
            QVERIFY2(std::abs(s.derivative(k) - sk) < 1e-12, qPrintable(QString::number(k)));
            QVERIFY(std::abs(c.derivative(k) - ck) < 1e-12);
            QVERIFY(std::abs(e.derivative(k) - std::exp(x0)) < 1e-12);
        }
        // d^k/dx^k log x = (-1)^(k-1) (k-1)! / x^k
        double fact = 1;
        for (int k = 1; k <= 6; ++k) {
            QVERIFY(std::abs(l.derivative(k) - std::pow(-1.0, k - 1) * fact / std::pow(x0, k)) <
                    1e-10 * fact / std::pow(x0, k));
            fact *= k;
        }
        // sqrt and pow: falling factorial of the exponent
        double coefS = 1, coefP = 1;
        for (int k = 0; k <= 6; ++k) {
            QVERIFY(std::abs(r.derivative(k) - coefS * std::pow(x0, 0.5 - k)) <
                    1e-11 * std::abs(coefS * std::pow(x0, 0.5 - k)) + 1e-14);
            QVERIFY(std::abs(p.derivative(k) - coefP * std::pow(x0, 2.5 - k)) <
                    1e-11 * std::abs(coefP * std::pow(x0, 2.5 - k)) + 1e-14);
            coefS *= 0.5 - k;
            coefP *= 2.5 - k;
        }
    }
    void composeIsTaylorShift() {
        // f = exp about x0, composed with d = t (the identity shift) gives f itself;
        // composed with 2t gives exp(x0 + 2t).
        const double x0 = 0.1;
        const auto f = exp(Jet<6>::variable(x0));
        Jet<6> d;
        d.c[1] = 2.0;
        const auto g = compose(f, d);
        for (int k = 0; k <= 6; ++k)
            QVERIFY(std::abs(g.derivative(k) - std::pow(2.0, k) * std::exp(x0)) < 1e-10);
    }
};

QTEST_APPLESS_MAIN(TestJet)
#include "test_jet.moc"
