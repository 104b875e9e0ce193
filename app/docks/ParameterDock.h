#pragma once
// The parameter panel: for the selected tree item, each parameter with its unit, a spin box and
// a slider (logarithmic where the parameter spans decades), a tooltip, and "balance" where it is
// allowed. Values are shown in engineering units and stored SI; a refused value shows why.
#include "docks/DesignTreeDock.h"
#include "Units.h"

#include <QDockWidget>
#include <QHash>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSlider;
class QCheckBox;
class QScrollArea;

namespace isolab {

class Project;

class ParameterDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ParameterDock(Project* project, QWidget* parent = nullptr);
    void setSelection(const DesignSelection& s);

    /// For tests: the spin box of a parameter path, and the inline error text.
    QDoubleSpinBox* spinBox(const QString& path) const { return m_rows.value(path).spin; }
    QString errorText() const;
    /// Types a value (display units) into a parameter's spin box as a user would, then commits.
    bool enter(const QString& path, double displayValue);

private:
    struct Row {
        QDoubleSpinBox* spin = nullptr;
        QSlider* slider = nullptr;
        QCheckBox* balance = nullptr;
        units::DisplayUnit unit;
        bool log = false;
        double sliderBase = 0;
    };
    void rebuild();
    void refreshValues();
    QString structureKey() const;
    void addNumber(const QString& path, const QString& label, const units::DisplayUnit& unit,
                   bool log, bool positive, const QString& tooltip, bool balanceAllowed,
                   bool integer = false);
    void addText(const QString& label, const QString& value,
                 std::function<void(const QString&)> apply);
    void addChoice(const QString& label, const QStringList& values, const QString& current,
                   std::function<void(const QString&)> apply);
    void addElementRows(const ElementData& e, const QString& path, Coordinate c);
    void commit(const QString& path, double si);
    void showError(const QString& message);
    double sliderToValue(const Row& r, int pos) const;
    int valueToSlider(const Row& r, double v) const;

    Project* m_project;
    DesignSelection m_selection;
    QScrollArea* m_scroll;
    QWidget* m_body = nullptr;
    QFormLayout* m_form = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_error = nullptr;
    QHash<QString, Row> m_rows;
    QString m_structureKey;
};

} // namespace isolab
