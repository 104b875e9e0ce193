#pragma once
// The text of the design report as Qt rich text (HTML subset): the title block, the design
// table, the results table (original alone vs combined), the equilibria and the notes.
// Tables come as header + rows so the writer can split them across pages.
#include "report/ReportData.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace isolab::report {

/// A table with optional text before it (a heading) and after it (footnotes).
struct HtmlTable {
    QString before;
    QString columns; ///< <col>/<tr><th> header row, repeated on continuation pages
    QStringList rows;
    QString after;
    QString tableAttributes = QStringLiteral("width=\"100%\"");
};

/// The rich-text style sheet of every report text block.
QString styleSheet();

/// Title, description, the headline fn comparison and the facts of the design.
QString titleBlock(const ReportData& d);
/// Every element: system, type label, name, each parameter in engineering units ("balance"
/// with its solved value).
HtmlTable designTable(const ReportData& d, int section);
/// The results of SPEC §1.2, original alone vs combined.
HtmlTable resultsTable(const ReportData& d, int section);
/// Equilibria of the combined system in the design range.
HtmlTable equilibriaTable(const ReportData& d);
/// What could not be computed; empty when everything was.
QString notes(const ReportData& d);

/// fn as `isolab analyze` prints it: three decimals, "—" when absent or not finite.
QString fnHz(std::optional<double> f);
/// A frequency or a transmissibility to four significant digits, "—" when absent.
QString hzText(std::optional<double> f);

} // namespace isolab::report
