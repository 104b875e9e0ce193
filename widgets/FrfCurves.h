#pragma once
// Drawing helpers shared by the transmissibility and stroke plots: a harmonic-balance branch
// (in arc-length order, so frequency goes back at a fold) drawn as two parametric curves, its
// stable parts solid and its unstable parts dashed.
#include "analysis/Dynamics.hpp"

#include <QVector>

#include <cstddef>
#include <functional>

class QCPCurve;

namespace isolab::frfplot {

/// The points of a branch as polylines: one for the stable points, one for the unstable ones,
/// NaN between their pieces. The segment between two points of different stability belongs to
/// the second point's kind, so the solid and the dashed pieces meet without overlapping.
/// `y(i)` is the plotted value of point i; a non-finite value (or a non-positive one when
/// `positive`) leaves a gap.
struct SplitBranch {
    QVector<double> stableX, stableY, unstableX, unstableY;
};
SplitBranch splitByStability(const FrfBranch& b, const std::function<double(std::size_t)>& y,
                             bool positive);

/// Sets a curve's data from a polyline (its points in order, NaN gaps kept).
void setPolyline(QCPCurve* curve, const QVector<double>& x, const QVector<double>& y);

} // namespace isolab::frfplot
