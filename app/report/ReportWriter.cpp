#include "report/ReportWriter.h"

#include "report/ReportAxes.h"
#include "report/ReportComfort.h"
#include "report/ReportTolerance.h"
#include "report/ReportFigures.h"
#include "report/ReportOptimise.h"
#include "report/ReportTables.h"

#include <QAbstractTextDocumentLayout>
#include <QApplication>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGuiApplication>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QScreen>
#include <QTextDocument>
#include <qcustomplot.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace isolab {
namespace {

/// The writer's resolution: the screen's logical DPI, which QCustomPlot's layout (font metrics
/// without a device) assumes; so its text sizes match what it measured.
int layoutDpi() {
    if (auto* s = QGuiApplication::primaryScreen())
        return std::max(48, qRound(s->logicalDotsPerInchY()));
    return 96;
}

QFont bodyFont() {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setPointSizeF(9.0);
    // A letter spacing turns the fi/ff ligatures off: "Stiffness" stays searchable as typed.
    f.setLetterSpacing(QFont::AbsoluteSpacing, 0.02);
    return f;
}

/// A block of the flowing report: text, or a figure with its caption under it.
struct Block {
    std::unique_ptr<QTextDocument> doc;
    const report::Figure* figure = nullptr;
    double height() const {
        const double text = doc ? doc->size().height() : 0.0;
        return figure ? figure->height + 4 + text : text;
    }
};

struct Placed {
    int page = 0;
    double y = 0; ///< top, relative to the content area
    std::shared_ptr<Block> block;
};

/// Flows blocks down A4 pages; a block never straddles a page, tables split between rows.
class Flow {
public:
    Flow(double width, double height, QPaintDevice* device)
        : m_width(width), m_height(height), m_device(device) {}

    std::unique_ptr<QTextDocument> document(const QString& html) const {
        auto doc = std::make_unique<QTextDocument>();
        doc->documentLayout()->setPaintDevice(m_device);
        doc->setDefaultFont(bodyFont());
        doc->setDefaultStyleSheet(report::styleSheet());
        doc->setDocumentMargin(0);
        doc->setTextWidth(m_width);
        doc->setHtml(QStringLiteral("<html><body>%1</body></html>").arg(html));
        return doc;
    }

    void newPage() {
        ++m_page;
        m_y = 0;
    }
    double remaining() const { return m_height - m_y; }

    /// Places a block after `space`; on a new page when it does not fit (and this page has
    /// something). `keepWithNext`: this much more must fit below it too.
    void add(std::shared_ptr<Block> b, double space, double keepWithNext = 0) {
        const double h = b->height();
        if (m_y > 0 && m_y + space + h + keepWithNext > m_height)
            newPage();
        else if (m_y > 0)
            m_y += space;
        m_placed.push_back({m_page, m_y, b});
        m_y += h;
    }

    void addHtml(const QString& html, double space, double keepWithNext = 0) {
        auto b = std::make_shared<Block>();
        b->doc = document(html);
        add(b, space, keepWithNext);
    }

    /// A table, split between rows where it does not fit; the header repeats.
    void addTable(const report::HtmlTable& t, double space) {
        auto html = [&](int from, int to, bool first, bool last) {
            QString h = first ? t.before : QString();
            if (!first)
                h += QStringLiteral("<p class=\"small\">(continued)</p>");
            h += QStringLiteral("<table %1>%2").arg(t.tableAttributes, t.columns);
            for (int i = from; i < to; ++i)
                h += t.rows[i];
            h += QStringLiteral("</table>");
            if (last)
                h += t.after;
            return h;
        };
        int from = 0;
        const int n = static_cast<int>(t.rows.size());
        // Kept whole when it fits a page: on the next one if not on this, unless that would
        // leave this page mostly empty (then it is split, the header repeated).
        auto whole = document(html(0, n, true, true));
        const double wholeHeight = whole->size().height();
        const bool fitsHere = m_y == 0 || m_y + space + wholeHeight <= m_height;
        if (wholeHeight <= m_height && (fitsHere || remaining() < 0.4 * m_height)) {
            auto b = std::make_shared<Block>();
            b->doc = std::move(whole);
            add(b, space);
            return;
        }
        bool first = true;
        while (from < n || (n == 0 && first)) {
            if (m_y > 0)
                m_y += space;
            // Largest `to` whose chunk fits the space left on this page.
            int to = from;
            std::unique_ptr<QTextDocument> best;
            for (int k = from + 1; k <= n; ++k) {
                auto d = document(html(from, k, first, k == n));
                if (d->size().height() > remaining())
                    break;
                best = std::move(d);
                to = k;
            }
            const bool minimumFits = to >= std::min(n, from + 2) || to == n;
            if ((!best || !minimumFits) && m_y > 0) {
                newPage();
                continue; // retry on a fresh page
            }
            if (best && to < n && n - to < 2 && to - from >= 3) {
                // No widow: a continuation never holds a single row alone.
                --to;
                best = document(html(from, to, first, false));
            }
            if (!best) { // a single row taller than a page: place it anyway
                to = std::min(n, from + 1);
                best = document(html(from, to, first, to == n));
            }
            auto b = std::make_shared<Block>();
            b->doc = std::move(best);
            const double h = b->height();
            m_placed.push_back({m_page, m_y, b});
            m_y += h;
            from = to;
            first = false;
            if (n == 0)
                break;
        }
    }

    int pages() const { return m_page + 1; }
    const std::vector<Placed>& placed() const { return m_placed; }

private:
    double m_width, m_height;
    QPaintDevice* m_device;
    std::vector<Placed> m_placed;
    int m_page = 0;
    double m_y = 0;
};

void drawDoc(QPainter& p, QTextDocument& doc, QPointF at) {
    p.save();
    p.translate(at);
    QAbstractTextDocumentLayout::PaintContext ctx;
    ctx.palette.setColor(QPalette::Text, QColor(26, 26, 26));
    doc.documentLayout()->draw(&p, ctx);
    p.restore();
}

} // namespace

ReportWriter::ReportWriter(const ReportData& data) : m_data(data) {}

ReportWriter::ReportWriter(const MultiAxisReport& multi)
    : m_data(multi.data.front()), m_multi(&multi) {}

bool ReportWriter::write(const QString& pdfPath, QString* error) {
    auto fail = [&](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
        return fail(QStringLiteral("the report needs a QApplication (it draws the plots)"));
    if (!m_data.combined.ok() && m_data.combined.cheap.error.isEmpty())
        return fail(QStringLiteral("nothing was computed"));

    QPdfWriter writer(pdfPath);
    const int dpi = layoutDpi();
    writer.setResolution(dpi);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    const QString title = m_data.design.title.empty() ? QStringLiteral("Untitled design")
                                                      : QString::fromStdString(m_data.design.title);
    writer.setTitle(QStringLiteral("%1 — Isolab design report").arg(title));
    writer.setCreator(QStringLiteral("Isolab %1").arg(QStringLiteral(ISOLAB_VERSION)));

    const auto mm = [dpi](double v) { return v / 25.4 * dpi; };
    const QRectF page(0, 0, mm(210), mm(297));
    const QRectF content(mm(20), mm(24), mm(170), mm(297 - 24 - 22));

    Flow flow(content.width(), content.height(), &writer);
    int section = 1;
    const int figW = qRound(content.width());
    // 88 mm: the first figure with its heading and caption fits under the results and
    // equilibria tables on a page that is half full (with 96 mm it went to the next page).
    const int figH = qRound(mm(88));
    std::vector<std::vector<report::Figure>> figureSets; // drawn after the layout
    int figureNo = 0;
    // One design's tables and figures; `axis` names the axis of a multi-axis project.
    auto flowDesign = [&](const ReportData& d, const QString& axis) {
        flow.addTable(report::designTable(d, section++), mm(6));
        flow.addTable(report::resultsTable(d, section), mm(6));
        ++section;
        if (d.combined.ok())
            flow.addTable(report::equilibriaTable(d), mm(3));
        if (const QString n = report::notes(d); !n.isEmpty())
            flow.addHtml(n, mm(3));
        if (d.comfort)
            flow.addTable(report::comfortTable(d, section++), mm(6));
        if (d.options.optimisation)
            flow.addTable(report::optimisationTable(d, section++), mm(6));
        if (d.options.tolerance)
            flow.addTable(report::toleranceTable(d, section++), mm(6));
        figureSets.push_back(report::buildFigures(d, figW, figH));
        std::vector<report::Figure>& figures = figureSets.back();
        report::appendComfortFigures(figures, d, figW, figH);
        report::appendToleranceFigures(figures, d, figW, figH);
        if (figures.empty())
            return;
        // The figures follow the tables on the same page when there is room (a page break here
        // left a page holding a short table alone); the heading stays with the first figure.
        const QString prefix = axis.isEmpty() ? QString() : QStringLiteral("Axis %1: ").arg(axis);
        std::vector<std::shared_ptr<Block>> blocks;
        for (std::size_t i = 0; i < figures.size(); ++i) {
            auto b = std::make_shared<Block>();
            b->figure = &figures[i];
            b->doc = flow.document(QStringLiteral("<p class=\"caption\"><b>Figure %1.</b> %2</p>")
                                       .arg(++figureNo)
                                       .arg((prefix + figures[i].caption).toHtmlEscaped()));
            blocks.push_back(std::move(b));
        }
        flow.addHtml(QStringLiteral("<h2>%1&nbsp;&nbsp;Figures%2</h2>")
                         .arg(section)
                         .arg(axis.isEmpty() ? QString() : QStringLiteral(", axis ") + axis),
                     mm(8), mm(3) + blocks.front()->height());
        for (std::size_t i = 0; i < blocks.size(); ++i)
            flow.add(blocks[i], i == 0 ? mm(3) : mm(7));
    };
    if (m_multi) { // the 3-D summary first, then every axis from a new page
        flow.addHtml(report::multiAxisTitleBlock(*m_multi), 0);
        flow.addTable(report::axesSummaryTable(*m_multi, section++), mm(6));
        for (std::size_t i = 0; i < m_multi->data.size(); ++i) {
            flow.newPage();
            flow.addHtml(report::axisHeading(*m_multi, i), 0);
            flowDesign(m_multi->data[i], QString::fromUtf8(toString(m_multi->axes[i]).data()));
            ++section;
        }
    } else {
        flow.addHtml(report::titleBlock(m_data), 0);
        flowDesign(m_data, {});
    }
    m_pages = flow.pages();

    QCPPainter painter;
    if (!painter.begin(&writer))
        return fail(QStringLiteral("cannot write %1").arg(pdfPath));
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);

    const QString date = QLocale::c().toString(m_data.date, QStringLiteral("yyyy-MM-dd"));
    const QString file = m_data.options.fileName.isEmpty()
                             ? QStringLiteral("unsaved design")
                             : QFileInfo(m_data.options.fileName).fileName();
    QFont small = bodyFont();
    small.setPointSizeF(7.5);
    const QColor accent(11, 61, 102), grey(110, 110, 110);

    for (int pg = 0; pg < m_pages; ++pg) {
        if (pg > 0 && !writer.newPage()) {
            painter.end();
            return fail(QStringLiteral("cannot add a page to %1").arg(pdfPath));
        }
        // Running head and foot.
        painter.setFont(small);
        const double headY = content.top() - mm(6);
        painter.setPen(QPen(accent, mm(pg == 0 ? 0.8 : 0.3)));
        painter.drawLine(QPointF(content.left(), headY + mm(1.5)),
                         QPointF(content.right(), headY + mm(1.5)));
        painter.setPen(grey);
        const QRectF headRect(content.left(), headY - mm(4), content.width(), mm(5));
        painter.drawText(headRect, Qt::AlignLeft | Qt::AlignBottom,
                         QStringLiteral("Isolab %1 · design report").arg(QStringLiteral(ISOLAB_VERSION)));
        if (pg > 0)
            painter.drawText(headRect, Qt::AlignRight | Qt::AlignBottom,
                             QFontMetricsF(small, &writer)
                                 .elidedText(title, Qt::ElideRight, content.width() * 0.6));
        const double footY = content.bottom() + mm(7);
        painter.setPen(QPen(QColor(200, 200, 200), mm(0.25)));
        painter.drawLine(QPointF(content.left(), footY), QPointF(content.right(), footY));
        painter.setPen(grey);
        const QRectF footRect(content.left(), footY + mm(1), content.width(), mm(5));
        painter.drawText(footRect, Qt::AlignLeft | Qt::AlignTop,
                         QStringLiteral("%1 · %2").arg(file, date));
        painter.drawText(footRect, Qt::AlignRight | Qt::AlignTop,
                         QStringLiteral("Page %1 of %2").arg(pg + 1).arg(m_pages));

        for (const Placed& pl : flow.placed()) {
            if (pl.page != pg)
                continue;
            const QPointF at(content.left(), content.top() + pl.y);
            if (const report::Figure* f = pl.block->figure) {
                painter.save();
                painter.translate(at);
                painter.setClipRect(QRectF(0, 0, f->width, f->height));
                f->plot->toPainter(&painter, f->width, f->height);
                painter.restore();
                painter.setMode(QCPPainter::pmVectorized);
                painter.setMode(QCPPainter::pmNoCaching);
                drawDoc(painter, *pl.block->doc, at + QPointF(0, f->height + 4));
            } else {
                drawDoc(painter, *pl.block->doc, at);
            }
        }
    }
    if (!painter.end())
        return fail(QStringLiteral("cannot finish %1").arg(pdfPath));
    return true;
}

bool writeReport(const Design& design, const QString& pdfPath, const ReportOptions& options,
                 QString* error, const Progress& progress, int* pages) {
    const ReportData data = computeReportData(design, options, progress);
    if (data.cancelled) {
        if (error)
            *error = QStringLiteral("cancelled");
        return false;
    }
    ReportWriter w(data);
    const bool ok = w.write(pdfPath, error);
    if (pages)
        *pages = w.pageCount();
    return ok;
}

bool writeReport(const ProjectDocument& doc, const QString& pdfPath, ReportOptions options,
                 QString* error, const Progress& progress, int* pages) {
    if (options.fileName.isEmpty())
        options.fileName = doc.sourceName;
    if (doc.multiAxis && doc.multiAxis->axes.size() > 1) {
        const MultiAxisReport r = computeMultiAxisReport(*doc.multiAxis, options, progress);
        if (r.cancelled) {
            if (error)
                *error = QStringLiteral("cancelled");
            return false;
        }
        ReportWriter w(r);
        const bool ok = w.write(pdfPath, error);
        if (pages)
            *pages = w.pageCount();
        return ok;
    }
    return writeReport(doc.design, pdfPath, options, error, progress, pages);
}

} // namespace isolab
