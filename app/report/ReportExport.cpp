#include "report/ReportExport.h"

#include "report/ReportAxes.h"
#include "report/ReportWriter.h"

#include <QCheckBox>
#include <QDesktopServices>
#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QUrl>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <memory>

namespace isolab {
namespace {

QString pdfName(const QString& suggested) {
    QString name = suggested.isEmpty() ? QStringLiteral("report") : suggested;
    if (name.startsWith(QLatin1String("example:")))
        name = name.mid(8);
    QFileInfo fi(name);
    QString base = fi.suffix().compare(QLatin1String("isolab"), Qt::CaseInsensitive) == 0
                       ? fi.completeBaseName()
                       : fi.fileName();
    base.replace(QRegularExpression(QStringLiteral("[/\\\\:*?\"<>|]")), QStringLiteral("_"));
    const QString dir = fi.isAbsolute() ? fi.absolutePath() : QDir::homePath();
    return QDir(dir).filePath(base + QStringLiteral(".pdf"));
}

} // namespace

QString exportReportInteractive(QWidget* parent, const Design& design,
                                const QString& suggestedName, const QString& sourceName,
                                const std::optional<OptimisationRun>& optimisation,
                                const std::optional<ToleranceStudy>& tolerance,
                                const std::optional<MultiAxisDesign>& multiAxis) {
    QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Export Report"),
                                                pdfName(suggestedName),
                                                QObject::tr("PDF documents (*.pdf)"));
    if (path.isEmpty())
        return {};
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".pdf");

    ReportOptions options;
    options.fileName = sourceName.isEmpty() ? suggestedName : sourceName;
    options.optimisation = optimisation;
    options.tolerance = tolerance;

    QProgressDialog dialog(QObject::tr("Computing the report…"), QObject::tr("Cancel"), 0, 1000,
                           parent);
    dialog.setWindowTitle(QObject::tr("Export Report"));
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(300);
    dialog.setValue(0);

    auto cancel = std::make_shared<std::atomic<bool>>(false);
    auto shown = std::make_shared<std::atomic<int>>(-1);
    QObject::connect(&dialog, &QProgressDialog::canceled, [cancel] { cancel->store(true); });
    Progress progress;
    progress.cancel = cancel.get();
    QProgressDialog* dlg = &dialog;
    progress.report = [dlg, shown](double f) {
        const int v = std::clamp(static_cast<int>(f * 1000), 0, 999);
        if (v / 5 <= shown->load() / 5)
            return;
        shown->store(v);
        // Queued onto the GUI thread; dropped if the dialog is gone.
        QMetaObject::invokeMethod(dlg, [dlg, v] { dlg->setValue(v); }, Qt::QueuedConnection);
    };

    // A multi-axis project: the 3-D summary and every axis, as `isolab report` writes it.
    struct Computed {
        ReportData single;
        std::optional<MultiAxisReport> multi;
        bool cancelled() const { return multi ? multi->cancelled : single.cancelled; }
    };
    const bool everyAxis = multiAxis && multiAxis->axes.size() > 1;
    QFutureWatcher<Computed> watcher;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcher<Computed>::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([design, multiAxis, everyAxis, options, progress] {
        Computed c;
        if (everyAxis)
            c.multi = computeMultiAxisReport(*multiAxis, options, progress);
        else
            c.single = computeReportData(design, options, progress);
        return c;
    }));
    if (!watcher.isFinished())
        loop.exec();
    const Computed data = watcher.result();
    if (data.cancelled() || cancel->load())
        return {};

    dialog.setLabelText(QObject::tr("Writing %1…").arg(QFileInfo(path).fileName()));
    dialog.setCancelButton(nullptr);
    dialog.setValue(999);
    ReportWriter writer = data.multi ? ReportWriter(*data.multi) : ReportWriter(data.single);
    QString error;
    const bool ok = writer.write(path, &error);
    dialog.reset();
    if (!ok) {
        QMessageBox::warning(parent, QObject::tr("Export Report"),
                             QObject::tr("The report could not be written:\n%1").arg(error));
        return {};
    }

    QSettings settings;
    const QString key = QStringLiteral("report/openAfterExport");
    bool open = settings.value(key, false).toBool();
    if (!open) {
        QMessageBox box(QMessageBox::Information, QObject::tr("Export Report"),
                        QObject::tr("Wrote %1 (%2 pages).")
                            .arg(QDir::toNativeSeparators(path))
                            .arg(writer.pageCount()),
                        QMessageBox::NoButton, parent);
        QPushButton* openButton = box.addButton(QObject::tr("Open"), QMessageBox::AcceptRole);
        box.addButton(QMessageBox::Close);
        auto* always = new QCheckBox(QObject::tr("Always open reports after export"), &box);
        box.setCheckBox(always);
        box.exec();
        open = box.clickedButton() == openButton;
        if (open && always->isChecked())
            settings.setValue(key, true);
    }
    if (open)
        QDesktopServices::openUrl(QUrl::fromLocalFile(path));
    return path;
}

} // namespace isolab
