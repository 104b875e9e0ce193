#pragma once
// Transmissibility |X|/|Y| against frequency (log-log, or dB): the original system alone and the
// combined system by the linear closed form, and the time-domain stepped sine of the combined
// system swept up and down (jumps marked), the isolation onset marked, T under the cursor, and
// the excitation (amplitude, f_min, f_max, points) editable in place.
#include "analysis/Dynamics.hpp"

#include <QVector>
#include <QWidget>

#include <optional>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace isolab {

class AutoRange;
class ValueSpinBox;

class TransmissibilityView : public QWidget {
    Q_OBJECT
public:
    enum class Series { OriginalLinear, CombinedLinear, TimeUp, TimeDown };

    explicit TransmissibilityView(QWidget* parent = nullptr);

    /// The excitation shown in the editors (does not emit the edit signals).
    void setExcitation(const Excitation& e, Coordinate coordinate);
    /// Closed-form curves; an empty optional clears that curve (the reason goes to the status).
    void setLinear(const std::optional<FrfResult>& original, const std::optional<FrfResult>& combined,
                   const QString& reason = {});
    /// Time-domain result (final). Cleared by clearTime.
    void setTime(const FrfResult& r);
    /// Removes the time-domain curves, showing `message` (e.g. "waiting for the drag to end").
    void clearTime(const QString& message = {});
    /// A time-domain sweep is under way: progress in [0, 1]; negative: idle.
    void setProgress(double fraction);
    void setDb(bool db);
    bool isDb() const { return m_db; }
    bool timeDomainEnabled() const;
    /// The frequency at which the results panel reads T ("T at the excitation frequency").
    double evaluationFrequency() const;

    /// Data of one curve as plotted (Hz, T — linear T even in dB mode). For tests.
    QVector<QPointF> series(Series s) const;
    /// The readout text for a frequency (what the cursor shows).
    QString readoutAt(double fHz) const;
    QString statusText() const;
    /// The readout line under the plot (T at the cursor, else at the "T at" frequency).
    QString readoutText() const;
    QCustomPlot* plot() const { return m_plot; }

signals:
    void excitationEdited(const QString& path, double value);
    void pointsEdited(int points);
    void evaluationFrequencyChanged(double fHz);
    void timeDomainToggled(bool on);
    void cancelRequested();
    void restartRequested();

private:
    void redraw();
    void onMouseMove(QMouseEvent* e);
    void onMousePress(QMouseEvent* e);
    void onMouseRelease(QMouseEvent* e);
    /// The frequency under a pixel of the plot, or nullopt outside the axes.
    std::optional<double> frequencyAt(const QPointF& pixel) const;
    void fit();
    void placeMarker(QCPItemStraightLine* line, QCPItemText* text, std::optional<double> fHz,
                     const QString& label, double yFraction);

    QCustomPlot* m_plot;
    AutoRange* m_autoRange = nullptr;
    QPointF m_pressPos;
    bool m_leftPressed = false;
    double m_fLo = 0, m_fHi = 0, m_tLo = 0, m_tHi = 0; ///< data extent (linear T), for the fit
    bool m_hasData = false;
    QCPGraph* m_original = nullptr;
    QCPGraph* m_combined;
    QCPGraph* m_up;
    QCPGraph* m_down;
    QCPGraph* m_unity;
    QCPItemStraightLine* m_jumpUpLine;
    QCPItemStraightLine* m_jumpDownLine;
    QCPItemStraightLine* m_onsetLine;
    QCPItemStraightLine* m_cursorLine;
    QCPItemText* m_jumpUpText;
    QCPItemText* m_jumpDownText;
    QCPItemText* m_onsetText;
    ValueSpinBox* m_amplitude;
    ValueSpinBox* m_fMin;
    ValueSpinBox* m_fMax;
    QSpinBox* m_points;
    ValueSpinBox* m_evalFreq;
    QCheckBox* m_dbBox;
    QCheckBox* m_timeBox;
    QPushButton* m_cancel;
    QPushButton* m_restart;
    QProgressBar* m_progress;
    QLabel* m_readout;
    QLabel* m_status;

    std::optional<FrfResult> m_originalData, m_combinedData, m_timeData;
    QString m_linearReason, m_timeMessage;
    double m_amplitudeFactor = 1000;
    bool m_db = false;
    bool m_updating = false;
};

} // namespace isolab
