#include "FrfCurves.h"

#include <qcustomplot.h>

#include <cmath>
#include <limits>

namespace isolab::frfplot {

SplitBranch splitByStability(const FrfBranch& b, const std::function<double(std::size_t)>& y,
                             bool positive) {
    SplitBranch out;
    const double gap = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = b.frequencyHz.size();
    auto ok = [&](std::size_t i) {
        const double v = y(i), f = b.frequencyHz[i];
        return std::isfinite(v) && (!positive || v > 0) && std::isfinite(f) && f > 0;
    };
    auto stable = [&](std::size_t i) { return i >= b.stable.size() || b.stable[i]; };
    auto push = [&](bool toStable, std::size_t i) {
        (toStable ? out.stableX : out.unstableX).push_back(b.frequencyHz[i]);
        (toStable ? out.stableY : out.unstableY).push_back(y(i));
    };
    auto breakOff = [&](bool toStable) {
        QVector<double>& px = toStable ? out.stableX : out.unstableX;
        QVector<double>& py = toStable ? out.stableY : out.unstableY;
        if (!px.isEmpty() && !std::isnan(px.back())) {
            px.push_back(gap);
            py.push_back(gap);
        }
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (!ok(i)) {
            breakOff(true);
            breakOff(false);
            continue;
        }
        const bool s = stable(i);
        if (i > 0 && ok(i - 1) && stable(i - 1) != s)
            breakOff(!s); // the previous kind's piece ended at the previous point
        push(s, i);
        // The segment to a point of the other kind belongs to that kind's piece: it starts here.
        if (i + 1 < n && ok(i + 1) && stable(i + 1) != s)
            push(!s, i);
    }
    return out;
}

void setPolyline(QCPCurve* curve, const QVector<double>& x, const QVector<double>& y) {
    QVector<double> t(x.size());
    for (int i = 0; i < t.size(); ++i)
        t[i] = i;
    curve->setData(t, x, y, true);
}

} // namespace isolab::frfplot
