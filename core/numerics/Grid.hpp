#pragma once
/// @file Grid.hpp
/// Evenly spaced grids, written once: the studies, the curves and the frequency grids use them.

#include <cmath>
#include <vector>

namespace isolab {

/// `n` values from `a` to `b`, equally spaced, with the ends exact ({a} for n == 1, {} for
/// n < 1). The last value is `b` itself, not a + (n−1)·h with its round-off.
inline std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> v;
    if (n < 1)
        return v;
    v.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
    if (n > 1)
        v.back() = b;
    return v;
}

/// `n` values from `a` to `b` (both > 0), equally spaced in ln, the ends exact.
inline std::vector<double> logspace(double a, double b, int n) {
    std::vector<double> v = linspace(std::log(a), std::log(b), n);
    for (double& x : v)
        x = std::exp(x);
    // log/exp round-off would otherwise move the ends by an ulp or two.
    if (!v.empty()) {
        v.front() = a;
        if (n > 1)
            v.back() = b;
    }
    return v;
}

} // namespace isolab
