#pragma once
// The potential editor (thesis Fig. 2.4): original, added and total potentials over the design
// range, equilibria (stable filled, unstable hollow), the operating point, the QZS band, the
// well's escape level, and drag handles on the added system's curve. Dragging a handle asks for
// a live preview on every mouse move and for one commit on release; Esc cancels, Shift is fine.
#include "analysis/Statics.hpp"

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

/// One parameter change asked for by a drag.
struct ParamChange {
    QString path;
    double value = 0;
    bool operator==(const ParamChange&) const = default;
};

/// A drag handle: which parameters its horizontal and vertical motion moves.
struct HandleSpec {
    QString label;       ///< e.g. "oblique springs"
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
    QList<ParamChange> changesFor(const QPointF& pos, Qt::KeyboardModifiers mods) const;
    double addedAt(double q) const;
    void placeHandles();
    void cancelDrag();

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

    Curves m_curves;
    double m_qFactor = 1e3;
    QVector<HandleSpec> m_handles;
    bool m_autoFit = true;
    int m_drag = -1;
    QPointF m_dragStart;
    HandleSpec m_dragStartSpec;
    double m_dragSign = 1.0;
};

} // namespace isolab
