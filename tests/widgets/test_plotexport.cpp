// PlotExport writes files that parse: CSV (header and rows), SVG (XML), PDF (%PDF), PNG.
#include "PlotExport.h"
#include "TransmissibilityView.h"

#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>
#include <qcustomplot.h>

class TestPlotExport : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    static QCustomPlot* makePlot() {
        auto* p = new QCustomPlot;
        p->resize(500, 350);
        p->xAxis->setLabel("f (Hz)");
        p->yAxis->setLabel("T, ratio");
        QCPGraph* a = p->addGraph();
        a->setName("first");
        a->setData({1, 2, 3}, {10, 20, 30});
        QCPGraph* b = p->addGraph();
        b->setName("second");
        b->setData({1, 2}, {5, 6});
        p->rescaleAxes();
        return p;
    }
    QByteArray read(const QString& path) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        return f.readAll();
    }

private slots:
    void csvHasHeaderAndRows() {
        std::unique_ptr<QCustomPlot> p(makePlot());
        const QString path = m_dir.filePath("d.csv");
        QString error;
        QVERIFY2(isolab::PlotExport::saveCsv(p.get(), path, &error), qPrintable(error));
        const QStringList lines = QString::fromUtf8(read(path)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 4);
        // Axis label with a comma is quoted.
        QCOMPARE(lines[0], QString("first: f (Hz),\"first: T, ratio\",second: f (Hz),\"second: T, ratio\""));
        QCOMPARE(lines[1], QString("1,10,1,5"));
        QCOMPARE(lines[3], QString("3,30,,"));
    }
    void svgIsXml() {
        std::unique_ptr<QCustomPlot> p(makePlot());
        const QString path = m_dir.filePath("p.svg");
        QString error;
        QVERIFY2(isolab::PlotExport::savePlot(p.get(), path, &error), qPrintable(error));
        QXmlStreamReader xml(read(path));
        bool sawSvg = false, sawPath = false;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("svg"))
                sawSvg = true;
            if (xml.isStartElement() && (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline")))
                sawPath = true;
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(sawSvg);
        QVERIFY(sawPath); // vector, not an embedded bitmap
    }
    void pdfAndPng() {
        std::unique_ptr<QCustomPlot> p(makePlot());
        QString error;
        const QString pdf = m_dir.filePath("p.pdf"), png = m_dir.filePath("p.png");
        QVERIFY2(isolab::PlotExport::savePlot(p.get(), pdf, &error), qPrintable(error));
        QVERIFY(read(pdf).startsWith("%PDF"));
        QVERIFY2(isolab::PlotExport::savePlot(p.get(), png, &error), qPrintable(error));
        QImage img(png);
        QVERIFY(!img.isNull());
        QVERIFY(img.width() >= 500);
        QVERIFY(!isolab::PlotExport::savePlot(p.get(), m_dir.filePath("p.bmpx"), &error));
        QVERIFY(error.contains("format"));
    }
    void transmissibilityReadout() {
        isolab::TransmissibilityView v;
        isolab::FrfResult r;
        r.up.frequencyHz = {1, 10};
        r.up.transmissibility = {1, 0.01};
        v.setLinear(std::nullopt, r);
        // Log-log interpolation: half way in log f is half way in log T.
        QVERIFY2(v.readoutAt(std::sqrt(10.0)).contains("linear 0.1"), qPrintable(v.readoutAt(3.1623)));
        QCOMPARE(v.series(isolab::TransmissibilityView::Series::CombinedLinear).size(), 2);
        v.setDb(true);
        QVERIFY(v.readoutAt(std::sqrt(10.0)).contains("-20.0 dB"));
        QString error;
        QVERIFY(isolab::PlotExport::savePlot(v.plot(), m_dir.filePath("t.svg"), &error));
    }
};

QTEST_MAIN(TestPlotExport)
#include "test_plotexport.moc"
