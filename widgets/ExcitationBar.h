#pragma once
// The excitation editor above the transmissibility plot: base motion or a force on the payload,
// its amplitude in display units, the frequency range and grid, the harmonics of the harmonic
// balance, and the dB / time-domain switches. Edits come out as signals in SI; the owner makes
// them undo steps and calls setExcitation back (which emits nothing).
#include "model/Design.hpp"

#include <QString>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;

namespace isolab {

class ValueSpinBox;

class ExcitationBar : public QWidget {
    Q_OBJECT
public:
    explicit ExcitationBar(QWidget* parent = nullptr);

    void setExcitation(const Excitation& e, Coordinate coordinate);
    ExcitationKind kind() const;
    bool isDb() const;
    void setDb(bool db);
    bool timeDomainEnabled() const;

signals:
    /// A numeric field (SPEC path, e.g. "excitation.force") got a new value, SI.
    void valueEdited(const QString& path, double value);
    void pointsEdited(int points);
    void harmonicsEdited(int harmonics);
    void kindEdited(isolab::ExcitationKind kind);
    void dbToggled(bool db);
    void timeDomainToggled(bool on);

private:
    void showKind(ExcitationKind kind);

    QComboBox* m_kind;
    QLabel* m_amplitudeLabel;
    ValueSpinBox* m_amplitude;
    QLabel* m_forceLabel;
    ValueSpinBox* m_force;
    ValueSpinBox* m_fMin;
    ValueSpinBox* m_fMax;
    QSpinBox* m_points;
    QSpinBox* m_harmonics;
    QCheckBox* m_dbBox;
    QCheckBox* m_timeBox;
    double m_amplitudeFactor = 1000;
    double m_forceFactor = 1;
    bool m_updating = false;
};

} // namespace isolab
