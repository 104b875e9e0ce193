#pragma once
// A spin box that shows a value with significant digits ("2000 N/mm", "0.0602 mm"), not a fixed
// count of decimals, and steps by a fraction of the value's magnitude.
#include <QDoubleSpinBox>

namespace isolab {

class ValueSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    explicit ValueSpinBox(QWidget* parent = nullptr);
    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& pos) const override;
    void stepBy(int steps) override;
    void setSignificantDigits(int n) { m_digits = n; }

signals:
    /// Editing finished (Enter, focus out) on text that is not a number: the spin box goes
    /// back to its value, and whoever shows messages can say why.
    void textRefused(const QString& text);

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    void checkText();

private:
    int m_digits = 7;
};

} // namespace isolab
