// linspace and logspace: the ends exact, equal steps (in q or in ln f), the one-point and empty
// cases the studies and frequency grids rely on.
#include "analysis/Dynamics.hpp"
#include "numerics/Grid.hpp"

#include <QtTest>

#include <cmath>

using namespace isolab;

class TestGrid : public QObject {
    Q_OBJECT
private slots:
    void linspaceEndsAndSteps() {
        const std::vector<double> v = linspace(0.1, 0.7, 7);
        QCOMPARE(v.size(), std::size_t(7));
        QCOMPARE(v.front(), 0.1);
        QCOMPARE(v.back(), 0.7); // exactly, not 0.1 + 6·0.1 with its round-off
        for (std::size_t i = 1; i < v.size(); ++i)
            QVERIFY(std::abs(v[i] - v[i - 1] - 0.1) < 1e-15);
        QVERIFY(linspace(3, 5, 1) == std::vector<double>{3});
        QVERIFY(linspace(3, 5, 0).empty());
        QVERIFY((linspace(5, 3, 3) == std::vector<double>{5, 4, 3})); // descending too
    }

    void logspaceIsGeometric() {
        const std::vector<double> f = logspace(0.2, 20, 5); // ratio √10 per step
        QCOMPARE(f.front(), 0.2);
        QCOMPARE(f.back(), 20.0);
        for (std::size_t i = 1; i < f.size(); ++i)
            QVERIFY(std::abs(f[i] / f[i - 1] - std::sqrt(10.0)) < 1e-13);
        QVERIFY(logspace(2, 8, 1) == std::vector<double>{2});
    }

    void frequencyGridUsesTheDesignsExcitation() {
        Design d;
        d.excitation.fMin = 0.5;
        d.excitation.fMax = 50;
        d.excitation.points = 3;
        const std::vector<double> f = frequencyGrid(d);
        QCOMPARE(f.size(), std::size_t(3));
        QCOMPARE(f[0], 0.5);
        QVERIFY(std::abs(f[1] - 5) < 1e-14);
        QCOMPARE(f[2], 50.0);
        d.excitation.fMax = 0.5;
        QVERIFY(frequencyGrid(d) == std::vector<double>{0.5});
        d.excitation.points = 0;
        QVERIFY(frequencyGrid(d).empty());
    }
};

QTEST_APPLESS_MAIN(TestGrid)
#include "test_grid.moc"
