#pragma once
// The parameter panel: for the selected tree item, each parameter with its unit, a spin box and
// a slider (logarithmic where the parameter spans decades), a tooltip, and "balance" where it is
// allowed. Values are shown in engineering units and stored SI; a refused value shows why.
#include "docks/DeferredUpdate.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterRow.h"
#include "Units.h"
#include "model/DesignFields.hpp"
#include "model/Catalogue.hpp"

#include <QDockWidget>
#include <QHash>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSlider;
class QCheckBox;
class QScrollArea;
class QLineEdit;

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
    /// For tests: the text field of a row ("Name", "Energy U(q)", "Title"), or nullptr.
    QLineEdit* textField(const QString& label) const { return m_texts.value(label); }

private:
    void rebuild();
    void refreshValues();
    /// A structural edit from the panel: refused (with the reason shown) when it would break a
    /// design that builds. Returns whether it was committed.
    bool tryEditDesign(const Design& after, const QString& text);
    QString structureKey() const;
    void addNumber(const QString& path, const QString& label, const units::DisplayUnit& unit,
                   bool log, Bound bound, const QString& tooltip, bool balanceAllowed,
                   bool integer = false);
    /// `apply` returns false when it refused the text: the field then keeps what was typed.
    void addText(const QString& label, const QString& value,
                 std::function<bool(const QString&)> apply, bool fullWidth = false);
    void addChoice(const QString& label, const QStringList& values, const QString& current,
                   std::function<void(const QString&)> apply);
    void addElementRows(const ElementData& e, const QString& path, Coordinate c);
    /// The rows of one panel section from the table of design-level fields (DesignFieldRows.cpp).
    void addDesignFieldRows(FieldPanel panel);
    void commit(const QString& path, double si);
    void showError(const QString& message);

    Project* m_project;
    DesignSelection m_selection;
    QScrollArea* m_scroll;
    QWidget* m_body = nullptr;
    QFormLayout* m_form = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_error = nullptr;
    QHash<QString, ParameterRow> m_rows;
    QHash<QString, QLineEdit*> m_texts;
    QString m_structureKey;
    /// The rebuild, deferred while a handler of one of the panel's own widgets (whose sender the
    /// rebuild would delete) runs.
    DeferredUpdate m_deferred;
};

} // namespace isolab
