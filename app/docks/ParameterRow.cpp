#include "docks/ParameterRow.h"

#include <algorithm>
#include <cmath>

namespace isolab {

QString ParameterRow::boundProblem(double si) const {
    const double shown = si * unit.factor;
    // "Span (added[0].span)": the label the user sees and the path the file and CLI use.
    const QString name = QStringLiteral("%1 (%2)").arg(label, path);
    const QString value = QString::number(shown, 'g', 6) +
                          (unit.symbol.isEmpty() ? QString() : QStringLiteral(" ") + unit.symbol);
    if (!std::isfinite(si))
        return tr("%1 must be a finite number").arg(name);
    if (std::abs(shown) > kMaxDisplay)
        return tr("%1 = %2 is out of range (at most %3 in magnitude)")
            .arg(name, value, QString::number(kMaxDisplay, 'g', 3));
    switch (bound) {
    case Bound::Positive:
        if (!(si > 0))
            return tr("%1 must be greater than 0, got %2").arg(name, value);
        break;
    case Bound::NonNegative:
        if (!(si >= 0))
            return tr("%1 must not be negative, got %2").arg(name, value);
        break;
    case Bound::AtLeastOne:
        if (!(si >= 1))
            return tr("%1 must be at least 1, got %2").arg(name, value);
        break;
    case Bound::Any:
        break;
    }
    return {};
}

double ParameterRow::sliderToValue(int pos) const {
    const double t = (pos - kSliderSteps / 2) / double(kSliderSteps / 2); // −1 … 1
    if (log)
        return sliderBase * std::pow(10.0, t);
    if (sliderBase == 0.0)
        return t;
    return sliderBase * (1.0 + t);
}

int ParameterRow::valueToSlider(double v) const {
    double t = 0;
    if (log && sliderBase > 0 && v > 0)
        t = std::log10(v / sliderBase);
    else if (!log)
        t = sliderBase == 0.0 ? v : v / sliderBase - 1.0;
    return static_cast<int>(std::lround((std::clamp(t, -1.0, 1.0) + 1.0) * kSliderSteps / 2));
}

} // namespace isolab
