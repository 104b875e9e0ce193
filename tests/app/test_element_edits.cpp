// Edits of one element as a person makes them in the workbench (issue 14): duplicating a
// balanced element, a series child's own choice and formula. Offscreen, real clicks and keys.
#include "GuiDriver.h"
#include "MainWindow.h"
#include "Project.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/Model.hpp"
#include "support/Designs.h"

#include <QComboBox>
#include <QLineEdit>
#include <QStandardPaths>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;
using namespace guidriver;

namespace {

void showWindow(MainWindow& w) {
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
}

void clickTreeItem(MainWindow& w, const QString& text) {
    QTreeWidgetItem* item = findItem(w.designTree()->tree(), text);
    QVERIFY2(item, qPrintable(text));
    clickItem(w.designTree()->tree(), item);
    QCoreApplication::processEvents();
}

// The design tree's toolbar button of an action, clicked.
void clickToolbar(MainWindow& w, const QString& text) {
    auto* bar = w.designTree()->findChild<QToolBar*>();
    QVERIFY(bar);
    for (QAction* a : bar->actions())
        if (a->text() == text) {
            auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a));
            QVERIFY2(b && b->isVisible(), qPrintable(text));
            click(b);
            QCoreApplication::processEvents();
            return;
        }
    QFAIL(qPrintable("no toolbar action " + text));
}

// Opens a design that builds and selects its series "chain" in the tree.
void openChain(MainWindow& w, const Design& d) {
    try {
        Model::build(d);
    } catch (const DesignError& e) {
        QFAIL(e.what());
    }
    showWindow(w);
    w.project()->reset(d);
    QCoreApplication::processEvents();
    clickTreeItem(w, "chain");
}

} // namespace

class TestElementEdits : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // Duplicating a balanced element gave the copy 0 for the balanced parameter: a positive-only
    // pressure or precompression, and the design stopped building for a reason that was not
    // the physics. The copy keeps the value the balance had solved.
    void duplicateBalanced_data() {
        QTest::addColumn<QString>("example");
        QTest::addColumn<QString>("item");
        QTest::addColumn<QString>("key");
        QTest::addColumn<bool>("builds");
        // Two air springs share the load: the original's pressure re-balances lower.
        QTest::newRow("air spring") << "air-spring" << "air spring + 5.5 L tank" << "pressure"
                                    << true;
        // Post-buckled columns carry nearly their Euler load at any precompression: two sets
        // carry twice the weight, and nothing balances that — the message says so.
        QTest::newRow("euler spring") << "euler-spring" << "four pin-ended columns"
                                      << "precompression" << false;
    }
    void duplicateBalanced() {
        QFETCH(QString, example);
        QFETCH(QString, item);
        QFETCH(QString, key);
        QFETCH(bool, builds);
        MainWindow w;
        showWindow(w);
        QVERIFY(w.openFile("example:" + example, true));
        QCoreApplication::processEvents();
        const Design before = w.project()->committedDesign();
        const std::string k = key.toStdString();
        QVERIFY(before.original[0].balance.count(k));
        const double solved = Model::build(before).design().original[0].number(k);
        QVERIFY(solved > 0);

        clickTreeItem(w, item);
        clickToolbar(w, tr("Duplicate"));

        const Design& after = w.project()->committedDesign();
        QCOMPARE(after.original.size(), std::size_t(2));
        QCOMPARE(w.project()->undoStack()->count(), 1);
        // The original stays balanced, the copy is fixed at what the balance had solved.
        QVERIFY(after.original[0].balance.count(k));
        QVERIFY(after.original[1].balance.empty());
        QCOMPARE(after.original[1].number(k, -1.0), solved);
        QString why;
        try {
            const Model m = Model::build(after);
            // Each carries part of the weight: the copy at the old pressure carries it all, so
            // the re-balanced original only makes up the ambient pressure's pull.
            if (k == "pressure")
                QVERIFY(m.design().original[0].number(k) < solved);
        } catch (const DesignError& e) {
            why = QString::fromStdString(e.what());
        }
        QVERIFY2(why.isEmpty() == builds, qPrintable(why));
        if (!builds)
            QVERIFY2(why.contains("balances the load"), qPrintable(why));
    }

    // A series child's choice (the magnets' arrangement) was written onto the series itself.
    void seriesChildChoiceIsTheChilds() {
        // Weak magnets: either arrangement leaves the chain and the total potential convex.
        const ElementData m = test::magnetPair(0.1, 0.05, "repel");
        MainWindow w;
        openChain(w, test::springOverSeriesChain(m));
        const auto combos = w.parameterDock()->findChildren<QComboBox*>();
        QComboBox* arrangement = nullptr;
        for (QComboBox* c : combos)
            if (c->isVisible() && c->findText("attract") >= 0)
                arrangement = c;
        QVERIFY(arrangement);
        QCOMPARE(arrangement->currentText(), QStringLiteral("repel"));
        arrangement->setFocus(Qt::TabFocusReason);
        const int to = arrangement->findText("attract");
        const Qt::Key k = to < arrangement->currentIndex() ? Qt::Key_Up : Qt::Key_Down;
        while (arrangement->currentIndex() != to)
            QTest::keyClick(arrangement, k);
        QCoreApplication::processEvents();

        const Design& after = w.project()->committedDesign();
        QCOMPARE(after.added[0].children[1].choice("arrangement"), std::string("attract"));
        QVERIFY(after.added[0].choices.empty());
        QCOMPARE(w.project()->undoStack()->count(), 1);
    }

    // A series child's formula was written onto the series (whose own expression means nothing).
    void seriesChildExpressionIsTheChilds() {
        ElementData x = defaultElement("expression");
        x.expression = "0.5*k*q^2";
        x.constants = {{"k", 80.0}};
        MainWindow w;
        openChain(w, test::springOverSeriesChain(x));
        QLineEdit* energy = w.parameterDock()->textField(tr("Energy U(q)"));
        QVERIFY(energy);
        typeInto(energy, "0.25*k*q^2");
        QCoreApplication::processEvents();

        const Design& after = w.project()->committedDesign();
        QCOMPARE(after.added[0].children[1].expression, std::string("0.25*k*q^2"));
        QVERIFY(after.added[0].expression.empty());
        // The chain now has 50 N/m in series with 40 N/m: 1/(1/50 + 1/40) = 22.2 N/m.
        const Model model = Model::build(after);
        QVERIFY(std::abs(model.eval(Group::Added, 0.0).K - 1.0 / (1.0 / 50 + 1.0 / 40)) < 1e-6);
    }
};

QTEST_MAIN(TestElementEdits)
#include "test_element_edits.moc"
