#include "Handles.h"

#include "model/Catalogue.hpp"
#include "model/ParamPath.hpp"

#include <algorithm>

namespace isolab {

QVector<HandleSpec> handlesFor(const Design& d) {
    QVector<HandleSpec> out;
    const double op = d.operatingPoint;
    const double span = d.range[1] - op;
    int n = 0;
    for (std::size_t i = 0; i < d.added.size(); ++i) {
        const ElementData& e = d.added[i];
        const ElementType* t = findElementType(e.type);
        if (!t || !e.enabled)
            continue;
        HandleSpec h;
        h.label = QString::fromStdString(e.name.empty() ? t->label : e.name);
        const QString base = QStringLiteral("added[%1].").arg(i);
        for (const auto& p : t->params) {
            if (p.handle == HandleAxis::None || e.balance.count(p.key))
                continue;
            const QString path = base + QString::fromStdString(p.key);
            double v = p.defaultValue;
            try {
                v = getParameter(d, path.toStdString());
            } catch (const DesignError&) {
            }
            if (p.handle == HandleAxis::Horizontal) {
                h.xPath = path;
                h.xLabel = QString::fromStdString(p.label);
                h.xValue = v;
                h.xLog = p.logScale;
            } else {
                h.yPath = path;
                h.yLabel = QString::fromStdString(p.label);
                h.yValue = v;
                h.yLog = p.logScale;
            }
        }
        if (h.xPath.isEmpty() && h.yPath.isEmpty())
            continue;
        // Spread handles over the right half of the range, away from the operating point where
        // all potentials meet.
        h.q = op + span * std::clamp(0.6 + 0.15 * n, 0.2, 0.95);
        out.push_back(h);
        ++n;
    }
    return out;
}

} // namespace isolab
