#pragma once
// One numeric row of the parameter panel: its widgets, display unit and bound, and the pure
// rules a row follows — why a typed value is refused, and how the slider maps to values
// (logarithmic ×0.1 … ×10 or linear 0 … ×2 about the value the drag started from).
#include "Units.h"
#include "model/Catalogue.hpp"

#include <QCoreApplication>
#include <QString>

class QCheckBox;
class QDoubleSpinBox;
class QSlider;

namespace isolab {

struct ParameterRow {
    Q_DECLARE_TR_FUNCTIONS(ParameterRow)
public:
    /// Slider positions 0 … kSliderSteps; the middle is the value the drag started from.
    static constexpr int kSliderSteps = 1000;
    /// The largest magnitude a spin box takes (display units): beyond it a value is refused
    /// with the reason instead of being clamped silently.
    static constexpr double kMaxDisplay = 1e15;

    QDoubleSpinBox* spin = nullptr;
    QSlider* slider = nullptr;
    QCheckBox* balance = nullptr;
    units::DisplayUnit unit;
    QString label;
    QString path;
    Bound bound = Bound::Any;
    bool log = false;
    double sliderBase = 0; ///< SI value at the slider's middle (set when a drag starts)

    /// Why a typed value (SI) cannot be right for the row, or empty.
    QString boundProblem(double si) const;
    double sliderToValue(int pos) const;
    int valueToSlider(double v) const;
};

} // namespace isolab
