#include "ValueSpinBox.h"

#include <QKeyEvent>
#include <QLineEdit>

#include <cmath>

namespace isolab {

ValueSpinBox::ValueSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    // Enough decimals that the stored value is never rounded by the spin box itself.
    setDecimals(12);
}

QString ValueSpinBox::textFromValue(double value) const {
    if (value == 0.0)
        return QStringLiteral("0");
    return QString::number(value, 'g', m_digits);
}

double ValueSpinBox::valueFromText(const QString& text) const {
    QString t = text;
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    bool ok = false;
    const double v = t.trimmed().toDouble(&ok);
    return ok ? v : value();
}

QValidator::State ValueSpinBox::validate(QString& text, int&) const {
    QString t = text;
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    t = t.trimmed();
    if (t.isEmpty() || t == "-" || t == "+" || t.endsWith('e') || t.endsWith('E') ||
        t.endsWith("e-") || t.endsWith("E-") || t.endsWith('.'))
        return QValidator::Intermediate;
    bool ok = false;
    t.toDouble(&ok);
    return ok ? QValidator::Acceptable : QValidator::Invalid;
}

void ValueSpinBox::checkText() {
    QString text = lineEdit()->text();
    int pos = 0;
    if (validate(text, pos) != QValidator::Acceptable) {
        QString t = text;
        if (!suffix().isEmpty() && t.endsWith(suffix()))
            t.chop(suffix().size());
        emit textRefused(t.trimmed());
    }
}

void ValueSpinBox::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)
        checkText();
    QDoubleSpinBox::keyPressEvent(event);
}

void ValueSpinBox::focusOutEvent(QFocusEvent* event) {
    checkText();
    QDoubleSpinBox::focusOutEvent(event);
}

void ValueSpinBox::stepBy(int steps) {
    // One step is about 1 % of the value's order of magnitude.
    const double v = value();
    const double mag = v == 0.0 ? 1.0 : std::pow(10.0, std::floor(std::log10(std::abs(v))));
    setValue(v + steps * mag * 0.01);
    emit editingFinished();
}

} // namespace isolab
