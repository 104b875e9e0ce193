// force_table: a measured force–deflection characteristic [[q, F], …] (SPEC §1.1), F being the
// generalized force dU/dq (a spring's restoring force is positive for positive q).
//
// F is interpolated by a monotone piecewise cubic (Fritsch–Carlson / PCHIP slopes, Moler's
// variant with the shape-preserving three-point end slopes): between two points F never
// overshoots, so a monotone measurement gives a monotone force. U = ∫F is then exact on every
// interval (a quartic) and K = F' exact (C⁰ at the points, where PCHIP is only C¹).
//
// Zero of U: U(0) = 0 when q = 0 lies inside the table (the usual case, like the other
// elements), otherwise U(q_first) = 0.
//
// A CSV file path in the project is resolved into `points` by the app layer; the core only
// reads `points`.
#include "elements/Elements.hpp"
#include "numerics/Format.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace isolab::elements {
namespace {

std::string fmt(double v) { return formatNumber(v); }

double sign(double v) { return (v > 0) - (v < 0); }

class ForceTable : public Element {
public:
    explicit ForceTable(const std::vector<std::array<double, 2>>& points) {
        const std::size_t n = points.size();
        m_x.resize(n);
        std::vector<double> y(n), h(n - 1), delta(n - 1), d(n);
        for (std::size_t i = 0; i < n; ++i) {
            m_x[i] = points[i][0];
            y[i] = points[i][1];
        }
        for (std::size_t i = 0; i + 1 < n; ++i) {
            h[i] = m_x[i + 1] - m_x[i];
            delta[i] = (y[i + 1] - y[i]) / h[i];
        }
        // Interior slopes: weighted harmonic mean of the neighbouring secants, 0 at extrema.
        for (std::size_t i = 1; i + 1 < n; ++i) {
            if (delta[i - 1] * delta[i] <= 0) {
                d[i] = 0;
                continue;
            }
            const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
            d[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
        }
        auto endSlope = [](double h0, double h1, double d0, double d1) {
            double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
            if (sign(s) != sign(d0))
                s = 0;
            else if (sign(d0) != sign(d1) && std::abs(s) > 3 * std::abs(d0))
                s = 3 * d0;
            return s;
        };
        d[0] = endSlope(h[0], h[1], delta[0], delta[1]);
        d[n - 1] = endSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);

        // Power basis per interval, u = x − x_i: F = y + d u + c2 u² + c3 u³.
        m_seg.resize(n - 1);
        double base = 0;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            Segment& s = m_seg[i];
            s.f0 = y[i];
            s.f1 = d[i];
            s.f2 = (3 * delta[i] - 2 * d[i] - d[i + 1]) / h[i];
            s.f3 = (d[i] + d[i + 1] - 2 * delta[i]) / (h[i] * h[i]);
            s.u0 = base;
            base = s.energy(h[i]);
        }
        if (m_x.front() <= 0.0 && 0.0 <= m_x.back()) {
            const double u0 = energyT(0.0);
            for (auto& s : m_seg)
                s.u0 -= u0;
        }
    }

    double energy(double x) const override { return energyT(x); }
    Jet2 energy(const Jet2& x) const override { return energyT(x); }
    Jet6 energy(const Jet6& x) const override { return energyT(x); }
    bool analytic() const override { return false; } // C¹ at the points

    Domain domain() const override {
        // Widened by a hair so that a design range equal to the table's span builds (the
        // model's domain test is strict); the end cubics continue smoothly there.
        const double eps = 1e-9 * (m_x.back() - m_x.front());
        return {m_x.front() - eps, m_x.back() + eps, "points",
                "q - center must stay inside the table [" + fmt(m_x.front()) + ", " +
                    fmt(m_x.back()) + "]"};
    }

private:
    struct Segment {
        double u0 = 0, f0 = 0, f1 = 0, f2 = 0, f3 = 0;
        /// U at offset u from the segment start: u0 + ∫F.
        template <class S> S energy(const S& u) const {
            return u0 + u * (f0 + u * (f1 / 2 + u * (f2 / 3 + u * (f3 / 4))));
        }
    };

    template <class S> S energyT(const S& x) const {
        const double x0 = valueOf(x);
        // The segment holding x0 (a point belongs to the segment on its right; beyond the ends
        // the end segments continue).
        const auto it = std::upper_bound(m_x.begin(), m_x.end(), x0);
        std::ptrdiff_t i = (it - m_x.begin()) - 1;
        i = std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(m_seg.size()) - 1);
        const auto k = static_cast<std::size_t>(i);
        return m_seg[k].energy(x - m_x[k]);
    }

    std::vector<double> m_x;
    std::vector<Segment> m_seg;
};

} // namespace

ElementPtr makeForceTable(const ElementData& e, const ElementContext&, const std::string& path) {
    const std::string ppath = path + ".points";
    if (e.points.empty() && !e.pointsFile.empty())
        throw DesignError(ppath, "the table file \"" + e.pointsFile + "\" was not loaded");
    if (e.points.size() < 3)
        throw DesignError(ppath, "a force table needs at least 3 points [q, F], got " +
                                     std::to_string(e.points.size()));
    for (std::size_t i = 0; i < e.points.size(); ++i) {
        const auto& p = e.points[i];
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
            throw DesignError(ppath, "point " + std::to_string(i) +
                                         ": q and F must be finite numbers");
        if (i > 0 && !(p[0] > e.points[i - 1][0]))
            throw DesignError(ppath, "point " + std::to_string(i) +
                                         ": q must increase strictly from point to point (" +
                                  fmt(e.points[i - 1][0]) + " then " + fmt(p[0]) + ")");
    }
    return std::make_shared<ForceTable>(e.points);
}

} // namespace isolab::elements
