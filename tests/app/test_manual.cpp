// The user manual: the element pages agree with the catalogue, every page and picture a page
// links to is compiled into the program, and a user reaches it with F1 and with the parameter
// panel's "?" (real key presses and clicks, offscreen).
#include "HelpBrowser.h"
#include "MainWindow.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/Catalogue.hpp"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QPixmap>
#include <QTextBlock>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QToolButton>
#include <QTreeWidget>
#include <QtTest>

using namespace isolab;

namespace {
const QString kSourceManual = QStringLiteral(ISOLAB_EXAMPLES_DIR "/../manual");

QString readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

/// Every Markdown page compiled in under ":/manual", relative to it ("elements/magnets.md").
QStringList embeddedPages(const QString& dir = QStringLiteral(":/manual"),
                          const QString& prefix = {}) {
    QStringList out;
    const QDir d(dir);
    for (const QString& f : d.entryList({"*.md"}, QDir::Files))
        out << prefix + f;
    for (const QString& sub : d.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        out << embeddedPages(dir + "/" + sub, prefix + sub + "/");
    return out;
}
} // namespace

class TestManual : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        HelpBrowser probe; // registers the manual's resources
        QVERIFY2(QFile::exists(":/manual/index.md"), "the manual is not compiled in");
    }

    void elementPagesStateTheCatalogue() {
        // Iterates the catalogue: a new element type without its page fails here.
        QCOMPARE(elementCatalogue().size(), std::size_t(12));
        const QString index = readAll(":/manual/elements/index.md");
        for (const ElementType& t : elementCatalogue()) {
            const QString type = QString::fromStdString(t.type);
            const QString embedded = readAll(":/manual/elements/" + type + ".md");
            QVERIFY2(!embedded.isEmpty(), qPrintable(type + ": no page compiled in"));
            // The page built from the catalogue at build time is the one committed.
            QCOMPARE(embedded, readAll(kSourceManual + "/elements/" + type + ".md"));
            QVERIFY2(embedded.contains("    " + QString::fromStdString(t.formula) + "\n"),
                     qPrintable(type + ": no formula block"));
            // What the reader sees, as Qt renders the Markdown.
            QTextDocument doc;
            doc.setMarkdown(embedded);
            const QString shown = doc.toPlainText();
            for (const std::string& text : {t.label, t.description, t.details, t.formula})
                QVERIFY2(shown.contains(QString::fromStdString(text)),
                         qPrintable(type + ": the page does not show: " + QString::fromStdString(text)));
            for (const ParamSpec& p : t.params) {
                QVERIFY2(embedded.contains("| `" + QString::fromStdString(p.key) + "` | "),
                         qPrintable(type + ": no row for " + QString::fromStdString(p.key)));
                for (const std::string& text : {p.label, p.tooltip, p.unit})
                    QVERIFY2(shown.contains(QString::fromStdString(text)),
                             qPrintable(type + "." + QString::fromStdString(p.key) +
                                        ": not shown: " + QString::fromStdString(text)));
            }
            for (const ChoiceSpec& c : t.choices)
                for (const auto& v : c.values)
                    QVERIFY2(embedded.contains("`\"" + QString::fromStdString(v) + "\"`"),
                             qPrintable(type + "." + QString::fromStdString(c.key)));
            QVERIFY2(QFile::exists(":/manual/images/elements/" + type + ".svg"),
                     qPrintable(type + ": no diagram"));
            QVERIFY2(index.contains("(" + type + ".md)"), qPrintable(type + ": not in the index"));
        }
    }

    void everyLinkOfEveryPageResolves() {
        const QStringList pages = embeddedPages();
        QVERIFY(pages.contains("index.md"));
        QVERIFY2(pages.size() >= 7 + 13, qPrintable(pages.join(' ')));
        // [text](target) and ![alt](target); external links are not followed.
        static const QRegularExpression link(QStringLiteral(R"(\]\(([^)\s#]+)(#[^)]*)?\))"));
        int checked = 0;
        for (const QString& page : pages) {
            const QString text = readAll(":/manual/" + page);
            QVERIFY2(!text.contains("SPEC"), qPrintable(page + " refers to the developers' SPEC"));
            const QString dir = QFileInfo(page).path();
            for (auto it = link.globalMatch(text); it.hasNext();) {
                const QString target = it.next().captured(1);
                if (target.contains("://"))
                    continue;
                const QString resolved = QDir::cleanPath(":/manual/" + dir + "/" + target);
                QVERIFY2(QFile::exists(resolved),
                         qPrintable(page + " links to a missing " + target));
                ++checked;
            }
        }
        QVERIFY(checked > 50);
    }

    void f1OpensTheManual() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile("example:driver-seat", true));
        QVERIFY(!w.findChild<HelpBrowser*>());
        // F1 is a window shortcut: the window must be the active one, as on a desktop.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(&w, Qt::Key_F1);
        auto* help = w.findChild<HelpBrowser*>();
        QVERIFY(help);
        QVERIFY(QTest::qWaitForWindowExposed(help));
        QCOMPARE(help->currentPage(), QStringLiteral("index.md"));
        QVERIFY(help->browser()->toPlainText().contains("Isolab User Manual"));
        // A click on a link in the page follows it, like in any help browser.
        QTextBrowser* b = help->browser();
        QVERIFY(b->find("Elements", QTextDocument::FindCaseSensitively));
        QTextCursor c = b->textCursor();
        c.setPosition(c.selectionStart() + 3);
        QVERIFY(!c.charFormat().anchorHref().isEmpty());
        QTest::mouseClick(b->viewport(), Qt::LeftButton, {}, b->cursorRect(c).center());
        QTRY_COMPARE(help->currentPage(), QStringLiteral("elements/index.md"));
        QVERIFY(b->toPlainText().contains("Zero-length spring"));
        // F1 in the manual's own window goes back to the contents.
        QTest::keyClick(b, Qt::Key_F1);
        QCOMPARE(help->currentPage(), QStringLiteral("index.md"));
        // Ctrl+W closes it; F1 in the main window brings the same window back.
        QTest::keySequence(help, QKeySequence::Close);
        QVERIFY(!help->isVisible());
        b->setSource(QUrl("qrc:/manual/analyses.md"));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(&w, Qt::Key_F1);
        QCOMPARE(w.findChildren<HelpBrowser*>().size(), 1);
        QVERIFY(help->isVisible());
        QCOMPARE(help->currentPage(), QStringLiteral("index.md"));
    }

    void questionMarkOpensTheElementsPage() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile("example:driver-seat", true));
        // Click the added system's first element in the design tree, as a user would.
        QTreeWidget* tree = w.designTree()->tree();
        tree->expandAll();
        QTreeWidgetItem* item = nullptr;
        for (QTreeWidgetItemIterator it(tree); *it; ++it)
            if ((*it)->text(0).contains("oblique springs", Qt::CaseInsensitive) &&
                (*it)->parent() && (*it)->parent()->text(0).contains("Added"))
                item = *it;
        QVERIFY(item);
        tree->scrollToItem(item);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {},
                          tree->visualItemRect(item).center());
        QCOMPARE(w.designTree()->selection().kind, DesignSelection::Element);
        QToolButton* q = nullptr;
        QTRY_VERIFY((q = w.parameterDock()->findChild<QToolButton*>("ElementHelp")) &&
                    q->isVisible());
        QCOMPARE(q->text(), QStringLiteral("?"));
        QTest::mouseClick(q, Qt::LeftButton);
        auto* help = w.findChild<HelpBrowser*>();
        QVERIFY(help);
        QVERIFY(QTest::qWaitForWindowExposed(help));
        QCOMPARE(help->currentPage(), QStringLiteral("elements/oblique_springs.md"));
        const QString text = help->browser()->toPlainText();
        QVERIFY(text.contains("Oblique springs (oblique_springs)"));
        QVERIFY(text.contains(QString::fromStdString(findElementType("oblique_springs")->formula)));
        // The page's diagram decodes (the SVG image plugin is there): a picture, not the
        // broken-image placeholder. The image is looked up by the name the page gives it.
        QTextDocument* doc = help->browser()->document();
        QString imageName;
        for (QTextBlock blk = doc->begin(); blk.isValid() && imageName.isEmpty(); blk = blk.next())
            for (auto it = blk.begin(); !it.atEnd(); ++it)
                if (it.fragment().charFormat().isImageFormat())
                    imageName = it.fragment().charFormat().toImageFormat().name();
        QVERIFY2(imageName.endsWith("images/elements/oblique_springs.svg"), qPrintable(imageName));
        const QVariant v = doc->resource(QTextDocument::ImageResource, QUrl(imageName));
        QImage img;
        if (v.typeId() == QMetaType::QImage)
            img = v.value<QImage>();
        else if (v.typeId() == QMetaType::QPixmap)
            img = v.value<QPixmap>().toImage();
        else
            img = QImage::fromData(v.toByteArray());
        QVERIFY2(!img.isNull(), v.typeName());
        // ISOLAB_SHOT_DIR=DIR keeps a picture of the manual's window (to look at it).
        if (!qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR"))
            help->grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/help-oblique-springs.png");
        QVERIFY(img.width() >= 200);
    }
};

QTEST_MAIN(TestManual)
#include "test_manual.moc"
