#pragma once
// Transmissibility against frequency (log-log, or dB) and, under it, the stroke the isolator
// needs. The nonlinear curve is the harmonic-balance branch of the combined system (stable parts
// solid, unstable parts dashed, folds marked with their jump direction), beside the original
// alone and the combined system by the linear closed form (thin reference). The time-domain
// stepped sine, swept up and down, is drawn over it as points: its independent check. The
// excitation (base motion or a force, amplitude, range, points, harmonics) is edited in place.
#include "analysis/Dynamics.hpp"

#include <QVector>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QLabel;
class QProgressBar;
class QPushButton;

namespace isolab {

class AutoRange;
class ExcitationBar;
class StrokePlot;
class ValueSpinBox;

class TransmissibilityView : public QWidget {
    Q_OBJECT
public:
    enum class Series { OriginalLinear, CombinedLinear, TimeUp, TimeDown, Hb, HbStable, HbUnstable };

    explicit TransmissibilityView(QWidget* parent = nullptr);

    /// The excitation shown in the editors (does not emit the edit signals). The kind sets the
    /// meaning of T (motion or force transmissibility).
    void setExcitation(const Excitation& e, Coordinate coordinate);
    /// Closed-form curves; an empty optional clears that curve (the reason goes to the status).
    void setLinear(const std::optional<FrfResult>& original, const std::optional<FrfResult>& combined,
                   const QString& reason = {});
    /// The harmonic-balance branch of the combined system; empty: none (the reason is shown).
    void setHarmonicBalance(const std::optional<FrfResult>& hb, const QString& reason = {});
    /// The stroke the design allows (SI, q units): the nearer of the well's escape and the end
    /// of the design range, drawn as a line on the stroke plot; `what` names it.
    void setStrokeLimit(std::optional<double> limit, const QString& what);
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

    /// Data of one curve as plotted (Hz, T — linear T even in dB mode; HbStable/HbUnstable with
    /// NaN between their pieces). For tests.
    QVector<QPointF> series(Series s) const;
    /// The fold and jump markers shown: frequency and label, left to right. For tests.
    std::vector<std::pair<double, QString>> markers() const;
    /// The readout text for a frequency (what the cursor shows).
    QString readoutAt(double fHz) const;
    QString statusText() const;
    /// The readout line under the plot (T at the cursor, else at the "T at" frequency).
    QString readoutText() const;
    QCustomPlot* plot() const { return m_plot; }
    StrokePlot* strokePlot() const { return m_stroke; }
    ExcitationBar* excitationBar() const { return m_bar; }

signals:
    void excitationEdited(const QString& path, double value);
    void pointsEdited(int points);
    void harmonicsEdited(int harmonics);
    void kindEdited(isolab::ExcitationKind kind);
    void evaluationFrequencyChanged(double fHz);
    void timeDomainToggled(bool on);
    void cancelRequested();
    void restartRequested();

private:
    void redraw();
    void updateLabels();
    void onMouseMove(QMouseEvent* e);
    void onMousePress(QMouseEvent* e);
    void onMouseRelease(QMouseEvent* e);
    /// The frequency under a pixel of the plot, or nullopt outside the axes.
    std::optional<double> frequencyAt(const QPointF& pixel) const;
    void fit();
    /// The fold / jump markers: (frequency, label), from the HB folds, else the time jumps.
    std::vector<std::pair<double, QString>> markerList() const;
    void placeMarkers();

    ExcitationBar* m_bar;
    QCustomPlot* m_plot;
    StrokePlot* m_stroke;
    AutoRange* m_autoRange = nullptr;
    QPointF m_pressPos;
    bool m_leftPressed = false;
    double m_fLo = 0, m_fHi = 0, m_tLo = 0, m_tHi = 0; ///< data extent (linear T), for the fit
    bool m_hasData = false;
    QCPGraph* m_original = nullptr;
    QCPGraph* m_combined;
    QCPCurve* m_hbStable;
    QCPCurve* m_hbUnstable;
    QCPGraph* m_up;
    QCPGraph* m_down;
    QCPGraph* m_unity;
    QCPItemStraightLine* m_onsetLine;
    QCPItemStraightLine* m_cursorLine;
    QCPItemText* m_onsetText;
    std::vector<std::pair<QCPItemStraightLine*, QCPItemText*>> m_markers; ///< a pool, grown as needed
    ValueSpinBox* m_evalFreq;
    QPushButton* m_cancel;
    QPushButton* m_restart;
    QProgressBar* m_progress;
    QLabel* m_readout;
    QLabel* m_status;

    std::optional<FrfResult> m_originalData, m_combinedData, m_timeData, m_hbData;
    QString m_linearReason, m_hbReason, m_timeMessage;
    bool m_force = false;
    bool m_db = false;
};

} // namespace isolab
