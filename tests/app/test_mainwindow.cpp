#include "MainWindow.h"
#include "cli/Cli.h"

#include <QMenuBar>
#include <QtTest>

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void constructsOffscreen() {
        isolab::MainWindow w;
        w.show();
        QVERIFY(w.windowTitle().contains("Isolab"));
        QStringList menus;
        for (QAction* a : w.menuBar()->actions())
            menus << a->text().remove('&');
        QVERIFY(menus.contains("File"));
        QVERIFY(menus.contains("Help"));
    }
    void versionText() { QCOMPARE(isolab::cli::versionText(), QString("isolab " ISOLAB_VERSION)); }
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
