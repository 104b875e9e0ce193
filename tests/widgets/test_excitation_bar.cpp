// The excitation editor in a narrow window: its groups wrap onto further rows instead of
// clipping their controls, and the bar asks its layout for the extra height.
#include "ExcitationBar.h"

#include <QSpinBox>
#include <QVBoxLayout>
#include <QtTest>

using namespace isolab;

class TestExcitationBar : public QObject {
    Q_OBJECT
private slots:
    void narrowBarWrapsWithoutClipping() {
        QWidget window;
        auto* lay = new QVBoxLayout(&window);
        auto* bar = new ExcitationBar(&window);
        lay->addWidget(bar);
        lay->addStretch(1);
        Excitation e;
        bar->setExcitation(e, Coordinate::Translation);
        window.resize(1600, 300);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const int oneRow = bar->height();
        const auto boxes = bar->findChildren<QAbstractSpinBox*>();
        QVERIFY(boxes.size() >= 5);
        auto allInside = [&] {
            for (QAbstractSpinBox* b : boxes) {
                if (!b->isVisible())
                    continue;
                const QRect r(b->mapTo(bar, QPoint(0, 0)), b->size());
                if (!bar->rect().contains(r) || b->width() < b->minimumSizeHint().width())
                    return false;
            }
            return true;
        };
        QVERIFY(allInside());
        // One row: every visible box at the same height in the bar.
        QSet<int> tops;
        for (QAbstractSpinBox* b : boxes)
            if (b->isVisible())
                tops.insert(b->mapTo(bar, QPoint(0, 0)).y() / 10);
        QVERIFY2(tops.size() == 1, qPrintable(QString::number(tops.size())));

        window.resize(420, 300);
        QTRY_VERIFY(bar->height() > oneRow + 10); // grew by at least a row
        QVERIFY(bar->width() <= 420);
        QVERIFY(allInside());
    }
};

QTEST_MAIN(TestExcitationBar)
#include "test_excitation_bar.moc"
