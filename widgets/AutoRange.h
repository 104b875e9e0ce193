#pragma once
// Keeps a plot fitted to its data until the user zooms (wheel) or pans (drags the background)
// by hand; a double-click fits again and follows the data from then on. Every view that gets
// new data on a design change calls dataChanged(), so no axis keeps a stale range.
#include <QObject>
#include <QPointF>

#include <functional>

class QCustomPlot;

namespace isolab {

class AutoRange : public QObject {
    Q_OBJECT
public:
    /// `fit` sets the plot's axis ranges from its data (it does not replot).
    AutoRange(QCustomPlot* plot, std::function<void()> fit);

    /// True while the plot follows its data (no zoom or pan by hand since the last fit).
    bool isAuto() const { return m_auto; }
    /// New data: fits unless the user zoomed or panned since the last fit. Replots.
    void dataChanged();
    /// Fits now and follows the data again (double-click, a new study). Replots.
    void reset();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QCustomPlot* m_plot;
    std::function<void()> m_fit;
    bool m_auto = true;
    bool m_pressed = false;
    QPointF m_pressPos;
};

} // namespace isolab
