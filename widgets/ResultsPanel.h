#pragma once
// The results panel: stability badge and the numbers an engineer reads first.
#include "analysis/Statics.hpp"

#include <QWidget>

#include <optional>

class QLabel;
class QFormLayout;

namespace isolab {

/// What the panel shows; every number SI, optional where it does not exist.
struct ResultsSummary {
    StaticResult statics;
    std::optional<OperatingPoint> originalAlone;
    QString originalAloneReason;
    std::optional<double> fnAtExcitationHz; ///< fn at the excitation amplitude (period integral)
    double excitationAmplitude = 0;
    Coordinate coordinate = Coordinate::Translation;
    double qResolution = 0; ///< SI; coordinates below it are round-off and print as 0
    QString error; ///< the design is invalid: this message, nothing else
};

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(QWidget* parent = nullptr);
    void setSummary(const ResultsSummary& s);

    /// For tests and the status bar: the text of a row ("fn", "badge", "comparison", …).
    QString text(const QString& row) const;

    /// Rows added by later views (peak T, jumps …) go through here.
    void setExtraRow(const QString& key, const QString& label, const QString& value);

private:
    QLabel* addRow(const QString& key, const QString& label);
    QFormLayout* m_form = nullptr;
    QLabel* m_badge = nullptr;
    QLabel* m_comparison = nullptr;
    QLabel* m_error = nullptr;
    QHash<QString, QLabel*> m_rows;
};

} // namespace isolab
