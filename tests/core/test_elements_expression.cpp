// The expression element: polynomial and exponential energies against exact derivatives,
// evaluation from several threads, bad expressions naming the parameter.
#include "ElementTestSupport.h"

#include <atomic>
#include <thread>

using namespace isolab;
using namespace isolab::elementtest;

class TestElementsExpression : public QObject {
    Q_OBJECT
private slots:
    void expressionQuadratic() {
        const ElementPtr el = expressionElement("0.5*k*q^2", {{"k", 1234.5}});
        for (double q : {-0.05, -0.003, 0.0, 0.02, 0.3}) {
            const Jet6 j = el->energy(Jet6::variable(q));
            QVERIFY(near(j.c[0], 0.5 * 1234.5 * q * q, 1e-12));
            QVERIFY2(near(j.c[1], 1234.5 * q, 1e-8 * 1234.5 * (std::abs(q) + 0.01)),
                     qPrintable(num(j.c[1])));
            QVERIFY2(near(2 * j.c[2], 1234.5, 1e-7 * 1234.5), qPrintable(num(2 * j.c[2])));
            QVERIFY(std::abs(j.c[3]) < 1e-3 && std::abs(j.c[4]) < 1e-1);
            QVERIFY(j.c[5] == 0 && j.c[6] == 0);
        }
        // A quartic: U'''' = 24 c from the differences.
        const ElementPtr quartic = expressionElement("c*q^4 + sin(q)", {{"c", 5e5}});
        const Jet6 j = quartic->energy(Jet6::variable(0.004));
        QVERIFY2(near(24 * j.c[4], 24 * 5e5 + std::sin(0.004), 1e-4 * 24 * 5e5),
                 qPrintable(num(24 * j.c[4])));
        QVERIFY(near(6 * j.c[3], 24 * 5e5 * 0.004 - std::cos(0.004), 1e-5 * 5e4));
    }

    void expressionSmoothAccuracy() {
        // U = A exp(q/s): U^(k) = U / s^k, a non-polynomial check of every difference step.
        const ElementPtr el = expressionElement("A*exp(q/s)", {{"A", 3.0}, {"s", 0.02}});
        for (double q : {-0.03, 0.0, 0.011}) {
            const Jet6 j = el->energy(Jet6::variable(q));
            const double u = 3.0 * std::exp(q / 0.02);
            const double tol[] = {1e-15, 1e-10, 1e-8, 1e-6, 1e-4};
            for (int k = 0; k <= 4; ++k) {
                const double exact = u / std::pow(0.02, k);
                QVERIFY2(near(j.derivative(k), exact, tol[k] * exact),
                         qPrintable("U^(" + QString::number(k) + ") = " + num(j.derivative(k)) +
                                    " vs " + num(exact)));
            }
        }
    }

    void expressionThreads() {
        // Several threads evaluating the same element (and a second one) at once.
        const char* energy = "0.5*k*q^2 + a*q^4";
        const ElementPtr el = expressionElement(energy, {{"k", 800}, {"a", 1e6}});
        const ElementPtr el2 = expressionElement(energy, {{"k", 900}, {"a", 1e6}}, "added[1]");
        // Reference values from this thread; the others must reproduce them bit for bit.
        auto qAt = [](int i, int t) { return 0.0001 * ((i * 7 + t) % 400 - 200); };
        std::vector<double> ref1(400), ref2(400), refK(400);
        for (int i = 0; i < 400; ++i) {
            const double q = qAt(i, 0);
            ref1[i] = el->energy(q);
            ref2[i] = el2->energy(q);
            refK[i] = 2 * el->energy(Jet2::variable(q)).c[2];
            QVERIFY(near(ref1[i], 0.5 * 800 * q * q + 1e6 * q * q * q * q, 1e-15));
            QVERIFY(near(refK[i], 800 + 12e6 * q * q, 1e-6 * (800 + 12e6 * q * q)));
        }
        std::atomic<int> bad{0}, ready{0};
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([&, t] {
                ++ready;
                while (ready.load() < 4) // start together, so the evaluations overlap
                    std::this_thread::yield();
                for (int i = 0; i < 20000; ++i) {
                    const int slot = (i * 7 + t) % 400;
                    const double q = qAt(slot, 0);
                    if (el->energy(q) != ref1[slot] || el2->energy(q) != ref2[slot] ||
                        2 * el->energy(Jet2::variable(q)).c[2] != refK[slot])
                        ++bad;
                }
            });
        for (auto& th : threads)
            th.join();
        QCOMPARE(bad.load(), 0);
    }

    void expressionBadInput() {
        Design d = baseDesign();
        d.original.push_back(buildable("linear_spring"));
        ElementData e = expressionData("", {{"k", 1}});
        for (const char* bad : {"0.5*k*q^", "0.5*z*q^2", "sin(q", "", "q q"}) {
            e.expression = bad;
            d.added = {e};
            expectError(d, "added[0].energy");
        }
        e.expression = "k*q";
        e.constants = {{"q", 1}};
        d.added = {e};
        expectError(d, "added[0].constants.q");
        e.constants = {{"k", std::nan("")}};
        d.added = {e};
        expectError(d, "added[0].constants.k");
    }
};

QTEST_APPLESS_MAIN(TestElementsExpression)
#include "test_elements_expression.moc"
