#pragma once
/// @file Interpolate.hpp
/// Interpolation in a table, written once: the potential editor reads U between curve samples,
/// the random excitation reads its PSD between the given points. Each caller says what happens
/// outside the table (clamp to the end value, or no value), so none re-derives the weights.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

namespace isolab {

/// The straight line through (x0, y0) and (x1, y1) at x; beyond the two points it extrapolates.
/// Exact at the ends (x == x0 gives y0, x == x1 gives y1); y0 when x0 == x1 (a zero-width
/// segment has no slope to follow).
inline double lerp(double x0, double y0, double x1, double y1, double x) {
    if (x1 == x0)
        return y0;
    const double w = (x - x0) / (x1 - x0);
    // Written so that w == 0 and w == 1 give the end values without round-off.
    return w == 1.0 ? y1 : y0 + (y1 - y0) * w;
}

/// The power law through (x0, y0) and (x1, y1) at x — a straight line in (ln x, ln y), as a
/// spectrum given on a log-log plot is meant. All of x0, x1, x, y0, y1 must be positive.
/// y0 when x0 == x1.
inline double logLerp(double x0, double y0, double x1, double y1, double x) {
    if (x1 == x0)
        return y0;
    const double t = std::log(x / x0) / std::log(x1 / x0);
    return t == 1.0 ? y1 : y0 * std::pow(y1 / y0, t);
}

/// What a table lookup returns outside [xs.front(), xs.back()].
enum class Outside {
    Clamp, ///< the end value (a curve that is flat beyond its samples)
    None,  ///< no value (the caller decides: a PSD is zero outside its band)
};

/// How the points of a table are joined.
enum class Scale {
    Linear, ///< straight lines in (x, y)
    LogLog, ///< straight lines in (ln x, ln y): xs and ys positive
};

/// The value at `x` of the table (xs[i], ys[i]), xs non-decreasing, joined by `scale`; outside
/// the table as `outside` says. No value for an empty table, a NaN x, or xs and ys of different
/// sizes. Inside the segment [xs[i-1], xs[i]] that holds x (the first one at a repeated x).
inline std::optional<double> interpolate(std::span<const double> xs, std::span<const double> ys,
                                         double x, Outside outside, Scale scale = Scale::Linear) {
    if (xs.empty() || xs.size() != ys.size() || std::isnan(x))
        return std::nullopt;
    if (x < xs.front() || x > xs.back()) {
        if (outside == Outside::None)
            return std::nullopt;
        return x < xs.front() ? ys.front() : ys.back();
    }
    const auto it = std::lower_bound(xs.begin(), xs.end(), x);
    const auto i = static_cast<std::size_t>(it - xs.begin());
    if (i == 0)
        return ys.front(); // x == xs.front()
    if (i >= xs.size())
        return ys.back(); // not reached (x <= xs.back()); says so to the optimiser's bounds check
    return scale == Scale::LogLog ? logLerp(xs[i - 1], ys[i - 1], xs[i], ys[i], x)
                                  : lerp(xs[i - 1], ys[i - 1], xs[i], ys[i], x);
}

} // namespace isolab
