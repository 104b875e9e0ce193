#pragma once
/// @file Chebyshev.hpp
/// Piecewise Chebyshev approximation of a smooth function on an interval, adaptively
/// subdivided until every piece meets an error bound checked against the function itself.
///
/// Used to make an expensive but analytic force law (the elastica's elliptic integrals, the
/// series chain's internal Newton solve) cheap inside a time integration: the fit is built once
/// per design and then read-only, so any number of threads may evaluate it.

#include <functional>
#include <vector>

namespace isolab {

class PiecewiseChebyshev {
public:
    /// Error bound of a piece: |fit − f| ≤ tol · max(largest |f| on the piece, noise(q)) at the
    /// check points, where `noise` is a magnitude below which f itself is only rounding (e.g.
    /// the sum of the |forces| that cancel in f). Pieces narrower than minWidth that still fail
    /// are marked exact: there the caller evaluates f itself (value() returns false).
    struct Options {
        double tol = 1e-12;
        int degree = 23;          ///< per piece (degree + 1 first-kind Chebyshev nodes)
        double minWidthRatio = 1e-7; ///< relative to the whole interval
    };

    PiecewiseChebyshev() = default;
    /// Fits f on [lo, hi]; `noise` as above (may be empty: 0).
    PiecewiseChebyshev(std::function<double(double)> f, double lo, double hi, const Options& opt,
                       const std::function<double(double)>& noise = {});

    double lo() const { return m_breaks.empty() ? 0.0 : m_breaks.front(); }
    double hi() const { return m_breaks.empty() ? 0.0 : m_breaks.back(); }
    bool empty() const { return m_pieces.empty(); }
    /// Number of pieces, and how many of them fell back to the exact function.
    std::size_t pieces() const { return m_pieces.size(); }
    std::size_t exactPieces() const;
    /// The largest check-point error found while fitting, relative to each piece's scale.
    double fitError() const { return m_fitError; }

    /// f(x) for x in [lo, hi] (clamped outside); false on an exact piece (f untouched).
    bool value(double x, double& f) const;
    /// f(x) and f'(x), the derivative of the fit; false on an exact piece.
    bool valueAndDerivative(double x, double& f, double& df) const;
    /// The same at n points: ok[i] as valueAndDerivative(x[i], …) gives it; f[i] within 1e-3 tol
    /// of its value relative to the piece's scale, df[i] within 0.05 tol relative to scale /
    /// half-width (untouched where ok[i] is false): the batch skips the trailing coefficients
    /// below that. Eight points' recurrences run side by side: one alone waits on its own
    /// latency chain.
    void valueAndDerivative(const double* x, double* f, double* df, bool* ok,
                            std::size_t n) const;

private:
    struct Piece {
        double a = 0, b = 0;
        bool exact = false;
        std::vector<double> c;  ///< Chebyshev coefficients of f on [a, b]
        std::vector<double> dc; ///< of f' (already scaled by 2/(b − a))
        /// How many leading coefficients the batch reads: those dropped sum to below 1e-3 tol
        /// of the piece's scale in c, 0.05 tol of scale / half-width in dc (a smooth force's
        /// fit reaches the rounding floor well before the last term).
        std::size_t batchLength = 0;
    };
    void fit(double a, double b, int depth);
    const Piece& piece(double x) const;

    std::function<double(double)> m_f, m_noise;
    Options m_opt;
    double m_minWidth = 0;
    double m_fitError = 0;
    std::vector<double> m_breaks; ///< piece k spans [m_breaks[k], m_breaks[k + 1]]
    std::vector<Piece> m_pieces;
};

} // namespace isolab
