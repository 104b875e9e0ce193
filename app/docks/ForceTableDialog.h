#pragma once
// The points of a force_table element: a table of q and F in display units (mm or °, N or
// N·m) to edit, add or remove rows, and import a CSV file. OK commits the whole table as one
// undo step, after the same checks a project file's points get (at least two, q increasing, the
// design still builds); a refused table stays open with the reason.
#include "model/Design.hpp"

#include <QDialog>

#include <array>
#include <vector>

class QTableWidget;
class QLabel;

namespace isolab {

class Project;

class ForceTableDialog : public QDialog {
    Q_OBJECT
public:
    /// `elementPath` names a force_table element: "added[0]", "original[1].elements[0]".
    ForceTableDialog(Project* project, const QString& elementPath, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }
    QString errorText() const;
    /// Replaces the rows with the points of a CSV file (not committed before OK); false, with
    /// the reason shown, when the file is refused.
    bool importCsv(const QString& file);
    /// The rows as SI points; false with the reason in *why when a cell is not a number.
    bool points(std::vector<std::array<double, 2>>* out, QString* why) const;

    void accept() override;

private:
    void setPoints(const std::vector<std::array<double, 2>>& pts);
    void addRow();
    void removeRows();
    void chooseCsv();
    void showError(const QString& message);
    /// The element the path names in `d`, or nullptr.
    ElementData* element(Design& d) const;

    Project* m_project;
    QString m_path;
    double m_qFactor = 1;
    double m_fFactor = 1;
    QTableWidget* m_table;
    QLabel* m_error;
};

} // namespace isolab
