#pragma once
// The user manual inside the program: a window with a QTextBrowser that renders the Markdown
// pages compiled in under ":/manual/" (the same files the package installs under
// /usr/share/doc/isolab/manual). Help ▸ User Manual (F1) opens the contents; the parameter
// panel's "?" opens an element's page.
#include <QUrl>
#include <QWidget>

#include <string>

class QTextBrowser;

namespace isolab {

class HelpBrowser : public QWidget {
    Q_OBJECT
public:
    /// A top-level window owned by `parent` (closed with it).
    explicit HelpBrowser(QWidget* parent = nullptr);

    /// Shows a page of the manual, relative to its root: "index.md", "elements/magnets.md".
    void showPage(const QString& page);
    /// The page shown, relative to the manual's root ("elements/magnets.md").
    QString currentPage() const;
    QTextBrowser* browser() const { return m_browser; }

    /// The manual window of `w`'s top-level window (made on first use), raised and showing
    /// `page`. One window per main window, found as its child: no global state.
    static HelpBrowser* open(QWidget* w, const QString& page = QStringLiteral("index.md"));
    /// The page of an element type, e.g. "elements/zero_length_spring.md".
    static QString elementPage(const std::string& type);

private:
    QTextBrowser* m_browser;
};

} // namespace isolab
