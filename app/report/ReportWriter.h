#pragma once
// The design report of SPEC §6 as a vector PDF (A4): title block, design table, results table
// (original system alone vs combined) and the numbered, captioned figures. Text is real text;
// plots are drawn as vectors with QCustomPlot::toPainter on the QPdfWriter.
//
// Drawing needs a QApplication (the plots are QCustomPlot widgets, never shown) and the GUI
// thread; `computeReportData` may run anywhere beforehand.
#include "ProjectFile.h"
#include "report/ReportData.h"

#include <QString>

namespace isolab {

struct MultiAxisReport;

/// Lays out and paints one report. Pages are known after `write`.
class ReportWriter {
public:
    explicit ReportWriter(const ReportData& data);
    /// A multi-axis project: the 3-D summary, then every axis (`multi` has at least one axis).
    explicit ReportWriter(const MultiAxisReport& multi);
    /// Writes the PDF to `pdfPath`; false with `error` set when it cannot.
    bool write(const QString& pdfPath, QString* error = nullptr);
    int pageCount() const { return m_pages; }

private:
    const ReportData& m_data;
    const MultiAxisReport* m_multi = nullptr;
    int m_pages = 0;
};

/// Computes and writes the report of a design. `pages` (optional) receives the page count.
/// Must be called on the GUI thread with a QApplication; `progress` sees the whole job and its
/// cancel flag aborts it (false, error "cancelled").
bool writeReport(const Design& design, const QString& pdfPath, const ReportOptions& options,
                 QString* error = nullptr, const Progress& progress = {}, int* pages = nullptr);
/// The same for a project document; its sourceName is the file name of the title block unless
/// options.fileName is set. A multi-axis project reports every axis after a 3-D summary.
bool writeReport(const ProjectDocument& doc, const QString& pdfPath, ReportOptions options,
                 QString* error = nullptr, const Progress& progress = {}, int* pages = nullptr);

} // namespace isolab
