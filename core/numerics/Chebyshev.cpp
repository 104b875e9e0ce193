#include "numerics/Chebyshev.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#endif

namespace isolab {
namespace {

/// Σ c_k T_k(t) by Clenshaw's recurrence.
double clenshaw(const std::vector<double>& c, double t) {
    double b1 = 0, b2 = 0;
    for (std::size_t k = c.size() - 1; k >= 1; --k) {
        const double b0 = c[k] + 2 * t * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    return c[0] + t * b1 - b2;
}

/// Both series at once (c and d of one length): two independent recurrences in one loop run
/// in about the time of one, as each alone waits on its own latency chain.
void clenshaw2(const std::vector<double>& c, const std::vector<double>& d, double t, double& f,
               double& df) {
    double b1 = 0, b2 = 0, e1 = 0, e2 = 0;
    const double tt = 2 * t;
    for (std::size_t k = c.size() - 1; k >= 1; --k) {
        const double b0 = c[k] + tt * b1 - b2;
        const double e0 = d[k] + tt * e1 - e2;
        b2 = b1;
        b1 = b0;
        e2 = e1;
        e1 = e0;
    }
    f = c[0] + t * b1 - b2;
    df = d[0] + t * e1 - e2;
}

/// clenshaw2 for four (t, c, d) at once, each lane computed exactly as clenshaw2 computes it
/// (same operations in the same order, so the same bits); all series of length n. With SSE2
/// the lanes go in pairs through 128-bit registers: eight scalar recurrences need more
/// registers than x86-64 has and spilled to the stack.
void clenshaw2x4(const double* const* c, const double* const* d, const double* t, std::size_t n,
                 double* f, double* df) {
#if defined(__SSE2__) || defined(_M_X64)
    const double *c0 = c[0], *c1 = c[1], *c2 = c[2], *c3 = c[3];
    const double *d0 = d[0], *d1 = d[1], *d2 = d[2], *d3 = d[3];
    const __m128d tA = _mm_set_pd(t[1], t[0]), tB = _mm_set_pd(t[3], t[2]);
    const __m128d ttA = _mm_add_pd(tA, tA), ttB = _mm_add_pd(tB, tB);
    __m128d b1A = _mm_setzero_pd(), b2A = b1A, b1B = b1A, b2B = b1A;
    __m128d e1A = b1A, e2A = b1A, e1B = b1A, e2B = b1A;
    auto pair = [](const double* x, const double* y, std::size_t k) {
        return _mm_loadh_pd(_mm_load_sd(x + k), y + k);
    };
    for (std::size_t k = n - 1; k >= 1; --k) {
        const __m128d b0A = _mm_sub_pd(_mm_add_pd(pair(c0, c1, k), _mm_mul_pd(ttA, b1A)), b2A);
        const __m128d b0B = _mm_sub_pd(_mm_add_pd(pair(c2, c3, k), _mm_mul_pd(ttB, b1B)), b2B);
        const __m128d e0A = _mm_sub_pd(_mm_add_pd(pair(d0, d1, k), _mm_mul_pd(ttA, e1A)), e2A);
        const __m128d e0B = _mm_sub_pd(_mm_add_pd(pair(d2, d3, k), _mm_mul_pd(ttB, e1B)), e2B);
        b2A = b1A, b1A = b0A, b2B = b1B, b1B = b0B;
        e2A = e1A, e1A = e0A, e2B = e1B, e1B = e0B;
    }
    const __m128d fA = _mm_sub_pd(_mm_add_pd(pair(c0, c1, 0), _mm_mul_pd(tA, b1A)), b2A);
    const __m128d fB = _mm_sub_pd(_mm_add_pd(pair(c2, c3, 0), _mm_mul_pd(tB, b1B)), b2B);
    const __m128d gA = _mm_sub_pd(_mm_add_pd(pair(d0, d1, 0), _mm_mul_pd(tA, e1A)), e2A);
    const __m128d gB = _mm_sub_pd(_mm_add_pd(pair(d2, d3, 0), _mm_mul_pd(tB, e1B)), e2B);
    _mm_storeu_pd(f, fA);
    _mm_storeu_pd(f + 2, fB);
    _mm_storeu_pd(df, gA);
    _mm_storeu_pd(df + 2, gB);
#else
    for (int l = 0; l < 4; ++l) {
        // Local copies: clenshaw2 takes vectors.
        const std::vector<double> cl(c[l], c[l] + n), dl(d[l], d[l] + n);
        clenshaw2(cl, dl, t[l], f[l], df[l]);
    }
#endif
}

} // namespace

PiecewiseChebyshev::PiecewiseChebyshev(std::function<double(double)> f, double lo, double hi,
                                       const Options& opt,
                                       const std::function<double(double)>& noise)
    : m_f(std::move(f)), m_noise(noise), m_opt(opt) {
    m_opt.degree = std::max(m_opt.degree, 2);
    m_minWidth = (hi - lo) * m_opt.minWidthRatio;
    m_breaks.push_back(lo);
    fit(lo, hi, 0);
    // The fit keeps no reference to f beyond construction: callers evaluate exact pieces.
    m_f = {};
    m_noise = {};
}

std::size_t PiecewiseChebyshev::exactPieces() const {
    return static_cast<std::size_t>(
        std::count_if(m_pieces.begin(), m_pieces.end(), [](const Piece& p) { return p.exact; }));
}

void PiecewiseChebyshev::fit(double a, double b, int depth) {
    const int n = m_opt.degree + 1; // nodes
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    Piece p;
    p.a = a;
    p.b = b;
    std::vector<double> fx(static_cast<std::size_t>(n));
    bool finite = true;
    double scale = 0;
    for (int j = 0; j < n; ++j) {
        const double t = std::cos(std::numbers::pi * (j + 0.5) / n);
        const double v = m_f(mid + half * t);
        finite = finite && std::isfinite(v);
        fx[static_cast<std::size_t>(j)] = v;
        scale = std::max(scale, std::abs(v));
        if (m_noise)
            scale = std::max(scale, std::abs(m_noise(mid + half * t)));
    }
    bool ok = finite;
    if (ok) {
        p.c.assign(static_cast<std::size_t>(n), 0.0);
        for (int k = 0; k < n; ++k) {
            double s = 0;
            for (int j = 0; j < n; ++j)
                s += fx[static_cast<std::size_t>(j)] * std::cos(std::numbers::pi * k * (j + 0.5) / n);
            p.c[static_cast<std::size_t>(k)] = 2.0 / n * s;
        }
        p.c[0] *= 0.5;
        // A converged expansion: its last two coefficients are already below the bound (the
        // check points alone could agree by luck on an unresolved function).
        const double tail = std::abs(p.c[static_cast<std::size_t>(n - 1)]) +
                            std::abs(p.c[static_cast<std::size_t>(n - 2)]);
        ok = tail <= m_opt.tol * scale;
        // Check points between and beyond the nodes, ends included.
        double worst = 0;
        for (int j = 0; ok && j <= 2 * n; ++j) {
            const double t = std::cos(std::numbers::pi * j / (2.0 * n));
            const double v = m_f(mid + half * t);
            if (!std::isfinite(v)) {
                ok = false;
                break;
            }
            double sc = std::max(scale, std::abs(v));
            if (m_noise)
                sc = std::max(sc, std::abs(m_noise(mid + half * t)));
            const double err = std::abs(clenshaw(p.c, t) - v) / (sc > 0 ? sc : 1.0);
            worst = std::max(worst, err);
            ok = err <= m_opt.tol;
        }
        if (ok)
            m_fitError = std::max(m_fitError, worst);
    }
    if (!ok && (b - a) > m_minWidth && depth < 60) {
        fit(a, mid, depth + 1);
        fit(mid, b, depth + 1);
        return;
    }
    if (ok) {
        // Derivative: d_{k−1} = d_{k+1} + 2k c_k (c_0, d_0 carry their ½ already).
        std::vector<double> c = p.c;
        c[0] *= 2;
        std::vector<double> d(static_cast<std::size_t>(n + 1), 0.0);
        for (int k = n - 1; k >= 1; --k)
            d[static_cast<std::size_t>(k - 1)] =
                d[static_cast<std::size_t>(k + 1)] + 2.0 * k * c[static_cast<std::size_t>(k)];
        d[0] *= 0.5;
        // n − 1 coefficients and a trailing zero: the length of c, for clenshaw2.
        d.resize(static_cast<std::size_t>(n));
        for (double& v : d)
            v /= half;
        p.dc = std::move(d);
    } else {
        p.exact = true;
        p.c.clear();
    }
    m_pieces.push_back(std::move(p));
    m_breaks.push_back(b);
}

const PiecewiseChebyshev::Piece& PiecewiseChebyshev::piece(double x) const {
    // Breaks are ascending; the piece whose [a, b] holds x (the last one beyond hi).
    const auto it = std::upper_bound(m_breaks.begin() + 1, m_breaks.end() - 1, x);
    return m_pieces[static_cast<std::size_t>(it - (m_breaks.begin() + 1))];
}

bool PiecewiseChebyshev::value(double x, double& f) const {
    const Piece& p = piece(x);
    if (p.exact)
        return false;
    const double t = std::clamp((2 * x - p.a - p.b) / (p.b - p.a), -1.0, 1.0);
    f = clenshaw(p.c, t);
    return true;
}

bool PiecewiseChebyshev::valueAndDerivative(double x, double& f, double& df) const {
    const Piece& p = piece(x);
    if (p.exact)
        return false;
    const double t = std::clamp((2 * x - p.a - p.b) / (p.b - p.a), -1.0, 1.0);
    clenshaw2(p.c, p.dc, t, f, df);
    return true;
}

void PiecewiseChebyshev::valueAndDerivative(const double* x, double* f, double* df, bool* ok,
                                            std::size_t n) const {
    const double* c[4];
    const double* d[4];
    double t[4], fl[4], dl[4];
    std::size_t at[4];
    int m = 0;
    auto flush = [&] {
        for (int l = m; l < 4; ++l) { // pad with the first lane (results discarded)
            c[l] = c[0];
            d[l] = d[0];
            t[l] = t[0];
        }
        // Every fitted piece has degree + 1 coefficients in c and in dc.
        clenshaw2x4(c, d, t, static_cast<std::size_t>(m_opt.degree + 1), fl, dl);
        for (int l = 0; l < m; ++l) {
            f[at[l]] = fl[l];
            df[at[l]] = dl[l];
        }
        m = 0;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const Piece& p = piece(x[i]);
        ok[i] = !p.exact;
        if (p.exact)
            continue;
        c[m] = p.c.data();
        d[m] = p.dc.data();
        t[m] = std::clamp((2 * x[i] - p.a - p.b) / (p.b - p.a), -1.0, 1.0);
        at[m] = i;
        if (++m == 4)
            flush();
    }
    if (m > 0)
        flush();
}

} // namespace isolab
