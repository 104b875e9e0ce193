#include "MainWindow.h"

#include <QApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>

namespace isolab {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Isolab"));
    setCentralWidget(new QLabel(tr("Isolab"), this));
    buildMenus();
    resize(1400, 900);
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);
    menuBar()->addMenu(tr("&Edit"));
    menuBar()->addMenu(tr("&View"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Isolab"), this, [this] {
        QMessageBox::about(this, tr("About Isolab"),
                           tr("<b>Isolab %1</b><p>Design workbench for passive vibration isolators "
                              "with a very low natural frequency, by the potential method.</p>")
                               .arg(QStringLiteral(ISOLAB_VERSION)));
    });
}

} // namespace isolab
