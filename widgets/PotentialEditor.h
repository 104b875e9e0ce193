#pragma once
// The potential editor (thesis Fig. 2.4): original, added and total potentials over the design
// range, each drawn as U − U(q_op) so a constant offset never squashes the curves, equilibria
// (stable filled, unstable hollow), the operating point, the QZS band, the well's escape level,
// and drag handles on the added system's curve. Dragging a handle asks for a live preview on
// every mouse move and for one commit on release; Esc cancels, Shift makes the motion after it
// fine. A vertical drag keeps the added curve under the pointer; dragged values are rounded to
// significant digits. The view fits the total potential on every change until the user zooms or
// pans by hand (Fit or a double-click returns to following the design).
#include "analysis/Statics.hpp"
#include "model/ParamChange.hpp"

#include <QList>
#include <QString>
#include <QVector>
#include <QWidget>

class QCustomPlot;
class QCPGraph;
class QCPItemRect;
class QCPItemStraightLine;
class QCPItemText;
class QToolButton;

namespace isolab {

/// A drag handle: which parameters its horizontal and vertical motion moves.
struct HandleSpec {
    QString label;       ///< e.g. "oblique springs"
    QString xLabel, yLabel; ///< the parameters' labels, e.g. "Span", "Stiffness" (tooltip)
    double q = 0;        ///< where on the added curve the handle sits (SI)
    QString xPath, yPath;///< parameter paths (empty: that axis moves nothing)
    double xValue = 0, yValue = 0;
    bool xLog = false, yLog = false;
};

class PotentialEditor : public QWidget {
    Q_OBJECT
public:
    explicit PotentialEditor(QWidget* parent = nullptr);

    /// New curves and statics (SI). Keeps the user's zoom unless auto-fit is on.
    void setData(const Curves& curves, const StaticResult& statics, Coordinate coordinate);
    /// Clears the plot and shows why (e.g. the design is invalid).
    void setMessage(const QString& message);
    void setHandles(const QVector<HandleSpec>& handles);
    const QVector<HandleSpec>& handles() const { return m_handles; }
    bool isDragging() const { return m_drag >= 0; }

    /// Pixel position of handle i in plot-widget coordinates (for tests and tooltips).
    QPointF handlePixel(int i) const;
    /// q (SI) where handle i is drawn: its spec's q, moved toward the operating point when the
    /// added curve there is outside the fitted view.
    double handleQ(int i) const;
    /// The q (SI) the curves are referred to: U(q) − U(q_ref) is plotted.
    double referenceQ() const { return m_refQ; }
    /// The tooltip of handle i: what each drag direction changes.
    QString handleToolTip(int i) const;
    /// Whether the view follows the design (no zoom or pan by hand since the last fit).
    bool isAutoFit() const { return m_autoFit; }
    QCustomPlot* plot() const { return m_plot; }

public slots:
    void fitView();

signals:
    void previewRequested(const QList<isolab::ParamChange>& changes);
    void commitRequested(const QList<isolab::ParamChange>& changes);
    void dragCancelled();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void onPress(QMouseEvent* e);
    void onMove(QMouseEvent* e);
    void onRelease(QMouseEvent* e);
    QList<ParamChange> changesFor(const QPointF& offset, bool fine) const;
    double addedAt(double q) const;
    void placeHandles();
    void cancelDrag();
    int handleAt(const QPointF& pos) const;
    void fitRanges();

    QCustomPlot* m_plot = nullptr;
    QToolButton* m_fitButton = nullptr;
    QCPGraph* m_original = nullptr;
    QCPGraph* m_added = nullptr;
    QCPGraph* m_total = nullptr;
    QCPGraph* m_stable = nullptr;
    QCPGraph* m_unstable = nullptr;
    QCPGraph* m_operating = nullptr;
    QCPGraph* m_handleGraph = nullptr;
    QCPItemRect* m_qzsBand = nullptr;
    QCPItemStraightLine* m_escapeLine = nullptr;
    QCPItemText* m_escapeLabel = nullptr;
    QCPItemText* m_message = nullptr;
    QVector<QCPItemText*> m_handleLabels;

    Curves m_curves; ///< as plotted: U relative to U(m_refQ), SI q
    double m_qFactor = 1e3;
    double m_refQ = 0;
    QVector<HandleSpec> m_handles;
    QVector<double> m_handleQ; ///< where each handle is drawn (SI)
    bool m_autoFit = true;
    bool m_panPressed = false;
    QPointF m_panStart;
    int m_drag = -1;
    QPointF m_dragStart;   ///< pixel of the press
    QPointF m_lastPos;     ///< pixel of the last mouse event of the drag
    QPointF m_dragOffset;  ///< accumulated motion, Shift-scaled per move
    bool m_fine = false;   ///< Shift held at the last move
    double m_dragY0 = 0;   ///< the added curve at the handle at the press (plotted units)
    HandleSpec m_dragStartSpec;
};

} // namespace isolab
