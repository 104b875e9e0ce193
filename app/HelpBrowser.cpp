#include "HelpBrowser.h"

#include <QAction>
#include <QKeySequence>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

// The manual's resources live in the static isolab_resources library: make sure their
// initialisers are linked and run (declared in the global namespace by Q_INIT_RESOURCE).
static void initManualResources() {
    Q_INIT_RESOURCE(isolab_manual);
    Q_INIT_RESOURCE(isolab_manual_elements);
}

namespace isolab {
namespace {
const QString kRoot = QStringLiteral("qrc:/manual/");
}

HelpBrowser::HelpBrowser(QWidget* parent) : QWidget(parent, Qt::Window) {
    initManualResources();
    setObjectName("HelpBrowser");
    setWindowTitle(tr("Isolab User Manual"));
    resize(900, 760);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QToolBar(this);
    lay->addWidget(bar);
    m_browser = new QTextBrowser(this);
    m_browser->setObjectName("HelpText");
    // Pages link each other relatively; http(s) links go to the desktop's browser.
    m_browser->setOpenExternalLinks(true);
    lay->addWidget(m_browser, 1);

    QAction* back = bar->addAction(tr("Back"), m_browser, &QTextBrowser::backward);
    back->setShortcut(QKeySequence::Back);
    back->setEnabled(false);
    QAction* forward = bar->addAction(tr("Forward"), m_browser, &QTextBrowser::forward);
    forward->setShortcut(QKeySequence::Forward);
    forward->setEnabled(false);
    bar->addAction(tr("Contents"), this, [this] { showPage(QStringLiteral("index.md")); });
    bar->addAction(tr("Elements"), this, [this] { showPage(QStringLiteral("elements/index.md")); });
    connect(m_browser, &QTextBrowser::backwardAvailable, back, &QAction::setEnabled);
    connect(m_browser, &QTextBrowser::forwardAvailable, forward, &QAction::setEnabled);
    // F1 here, as in the main window, shows the contents.
    auto* contents = new QAction(this);
    contents->setShortcut(Qt::Key_F1);
    connect(contents, &QAction::triggered, this, [this] { showPage(QStringLiteral("index.md")); });
    addAction(contents);
    auto* close = new QAction(this);
    close->setShortcut(QKeySequence::Close);
    connect(close, &QAction::triggered, this, &QWidget::close);
    addAction(close);
}

void HelpBrowser::showPage(const QString& page) {
    m_browser->setSource(QUrl(kRoot + page), QTextDocument::MarkdownResource);
}

QString HelpBrowser::currentPage() const {
    const QString s = m_browser->source().toString();
    return s.startsWith(kRoot) ? s.mid(kRoot.size()) : s;
}

HelpBrowser* HelpBrowser::open(QWidget* w, const QString& page) {
    QWidget* top = w ? w->window() : nullptr;
    HelpBrowser* h = top ? top->findChild<HelpBrowser*>(QString(), Qt::FindDirectChildrenOnly)
                         : nullptr;
    if (!h)
        h = new HelpBrowser(top);
    h->showPage(page);
    h->show();
    h->raise();
    h->activateWindow();
    return h;
}

QString HelpBrowser::elementPage(const std::string& type) {
    return QStringLiteral("elements/%1.md").arg(QString::fromStdString(type));
}

} // namespace isolab
