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

/// clenshaw2 for kLanes (t, c, d) at once, each lane computed exactly as clenshaw2 computes it
/// (same operations in the same order, so the same bits); all series of length n. With SSE2
/// the lanes go in pairs through 128-bit registers, four pairs: one recurrence waits ~9 cycles
/// per coefficient on its own latency chain, so eight side by side cost about what one did.
constexpr int kLanes = 8;
void clenshaw2x8(const double* const* c, const double* const* d, const double* t, std::size_t n,
                 double* f, double* df) {
#if defined(__SSE2__) || defined(_M_X64)
    auto pair = [](const double* x, const double* y, std::size_t k) {
        return _mm_loadh_pd(_mm_load_sd(x + k), y + k);
    };
    // One step of the recurrence for a pair: c + tt·b1 − b2, in clenshaw2's order.
    auto step = [](__m128d ck, __m128d tt, __m128d b1, __m128d b2) {
        return _mm_sub_pd(_mm_add_pd(ck, _mm_mul_pd(tt, b1)), b2);
    };
    const __m128d tA = _mm_loadu_pd(t + 0), ttA = _mm_add_pd(tA, tA);
    const __m128d tB = _mm_loadu_pd(t + 2), ttB = _mm_add_pd(tB, tB);
    const __m128d tC = _mm_loadu_pd(t + 4), ttC = _mm_add_pd(tC, tC);
    const __m128d tD = _mm_loadu_pd(t + 6), ttD = _mm_add_pd(tD, tD);
    const __m128d zero = _mm_setzero_pd();
    __m128d b1A = zero, b2A = zero, e1A = zero, e2A = zero;
    __m128d b1B = zero, b2B = zero, e1B = zero, e2B = zero;
    __m128d b1C = zero, b2C = zero, e1C = zero, e2C = zero;
    __m128d b1D = zero, b2D = zero, e1D = zero, e2D = zero;
    for (std::size_t k = n - 1; k >= 1; --k) {
        const __m128d b0A = step(pair(c[0], c[1], k), ttA, b1A, b2A);
        const __m128d e0A = step(pair(d[0], d[1], k), ttA, e1A, e2A);
        const __m128d b0B = step(pair(c[2], c[3], k), ttB, b1B, b2B);
        const __m128d e0B = step(pair(d[2], d[3], k), ttB, e1B, e2B);
        const __m128d b0C = step(pair(c[4], c[5], k), ttC, b1C, b2C);
        const __m128d e0C = step(pair(d[4], d[5], k), ttC, e1C, e2C);
        const __m128d b0D = step(pair(c[6], c[7], k), ttD, b1D, b2D);
        const __m128d e0D = step(pair(d[6], d[7], k), ttD, e1D, e2D);
        b2A = b1A, b1A = b0A, e2A = e1A, e1A = e0A;
        b2B = b1B, b1B = b0B, e2B = e1B, e1B = e0B;
        b2C = b1C, b1C = b0C, e2C = e1C, e1C = e0C;
        b2D = b1D, b1D = b0D, e2D = e1D, e1D = e0D;
    }
    _mm_storeu_pd(f + 0, step(pair(c[0], c[1], 0), tA, b1A, b2A));
    _mm_storeu_pd(df + 0, step(pair(d[0], d[1], 0), tA, e1A, e2A));
    _mm_storeu_pd(f + 2, step(pair(c[2], c[3], 0), tB, b1B, b2B));
    _mm_storeu_pd(df + 2, step(pair(d[2], d[3], 0), tB, e1B, e2B));
    _mm_storeu_pd(f + 4, step(pair(c[4], c[5], 0), tC, b1C, b2C));
    _mm_storeu_pd(df + 4, step(pair(d[4], d[5], 0), tC, e1C, e2C));
    _mm_storeu_pd(f + 6, step(pair(c[6], c[7], 0), tD, b1D, b2D));
    _mm_storeu_pd(df + 6, step(pair(d[6], d[7], 0), tD, e1D, e2D));
#else
    for (int l = 0; l < kLanes; ++l) {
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
        // Check points between and beyond the nodes, ends included. Every other one (odd j,
        // cos(π j / 2n) = cos(π (j/2 + ½) / n)) is a node itself: its value is known, and |f|
        // and the noise there are within scale (no new evaluation: an elastica's is costly).
        double worst = 0;
        for (int j = 0; ok && j <= 2 * n; ++j) {
            const bool node = j % 2 == 1;
            const double t = node ? std::cos(std::numbers::pi * (j / 2 + 0.5) / n)
                                  : std::cos(std::numbers::pi * j / (2.0 * n));
            const double v = node ? fx[static_cast<std::size_t>(j / 2)] : m_f(mid + half * t);
            if (!std::isfinite(v)) {
                ok = false;
                break;
            }
            double sc = std::max(scale, std::abs(v));
            if (m_noise && !node)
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
        // The batch's length: drop the highest terms while what they could add stays below
        // 1e-3 tol of the piece's scale for f, 0.05 tol of scale / half for f' (the terms at
        // the rounding floor of f, ~1e-16 scale, weigh ~k times more in f').
        const double dropC = 1e-3 * m_opt.tol * scale, dropD = 0.05 * m_opt.tol * scale / half;
        double sumC = 0, sumD = 0;
        std::size_t len = static_cast<std::size_t>(n);
        while (len > 2) {
            sumC += std::abs(p.c[len - 1]);
            sumD += std::abs(p.dc[len - 1]);
            if (sumC > dropC || sumD > dropD)
                break;
            --len;
        }
        p.batchLength = len;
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
    const double* c[kLanes];
    const double* d[kLanes];
    double t[kLanes], fl[kLanes], dl[kLanes];
    std::size_t at[kLanes], len = 0;
    int m = 0;
    auto flush = [&] {
        for (int l = m; l < kLanes; ++l) { // pad with the first lane (results discarded)
            c[l] = c[0];
            d[l] = d[0];
            t[l] = t[0];
        }
        clenshaw2x8(c, d, t, len, fl, dl); // the longest of the lanes' lengths
        len = 0;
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
        len = std::max(len, p.batchLength);
        t[m] = std::clamp((2 * x[i] - p.a - p.b) / (p.b - p.a), -1.0, 1.0);
        at[m] = i;
        if (++m == kLanes)
            flush();
    }
    if (m > 0)
        flush();
}

} // namespace isolab
