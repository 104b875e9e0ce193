#include "PlotStyle.h"

#include <QtTest>
#include <qcustomplot.h>

class TestPlotStyle : public QObject {
    Q_OBJECT
private slots:
    void distinctColoursAndStyleApplies() {
        using namespace isolab::plot;
        QVERIFY(originalColor() != addedColor());
        QVERIFY(addedColor() != totalColor());
        QCustomPlot p;
        applyStyle(&p);
        QVERIFY(p.interactions().testFlag(QCP::iRangeZoom));
    }
};

QTEST_MAIN(TestPlotStyle)
#include "test_plotstyle.moc"
