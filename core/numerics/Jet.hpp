#pragma once
/// @file Jet.hpp
/// Truncated Taylor series ("jets") for exact derivatives by automatic differentiation.
///
/// A `Jet<N>` holds the Taylor coefficients c[k] = f^(k)(x0)/k! of a function about a point,
/// up to order N. Every element writes its potential once, as a template over the scalar type;
/// evaluated on `Jet<2>` it yields U, U' and U'' exactly in one pass, on `Jet<6>` the higher
/// derivatives that stability (quartic wells) and the Duffing coefficients need.

#include <array>
#include <cmath>
#include <cstddef>

namespace isolab {

template <int N> struct Jet {
    static_assert(N >= 0);
    std::array<double, N + 1> c{};

    Jet() = default;
    Jet(double v) { c[0] = v; } // NOLINT: implicit on purpose, constants mix with jets

    /// The independent variable x about x0: x0 + 1·t.
    static Jet variable(double x0) {
        Jet j(x0);
        if constexpr (N >= 1)
            j.c[1] = 1.0;
        return j;
    }
    double value() const { return c[0]; }
    /// k-th derivative f^(k)(x0).
    double derivative(int k) const {
        double f = 1.0;
        for (int i = 2; i <= k; ++i)
            f *= i;
        return c[static_cast<std::size_t>(k)] * f;
    }

    Jet& operator+=(const Jet& o) {
        for (int k = 0; k <= N; ++k)
            c[k] += o.c[k];
        return *this;
    }
    Jet& operator-=(const Jet& o) {
        for (int k = 0; k <= N; ++k)
            c[k] -= o.c[k];
        return *this;
    }
    Jet& operator*=(double s) {
        for (auto& x : c)
            x *= s;
        return *this;
    }
    Jet& operator+=(double s) {
        c[0] += s;
        return *this;
    }
    Jet& operator-=(double s) {
        c[0] -= s;
        return *this;
    }
};

template <int N> Jet<N> operator-(Jet<N> a) {
    for (auto& x : a.c)
        x = -x;
    return a;
}
template <int N> Jet<N> operator+(Jet<N> a, const Jet<N>& b) { return a += b; }
template <int N> Jet<N> operator-(Jet<N> a, const Jet<N>& b) { return a -= b; }
template <int N> Jet<N> operator+(Jet<N> a, double b) { return a += b; }
template <int N> Jet<N> operator+(double b, Jet<N> a) { return a += b; }
template <int N> Jet<N> operator-(Jet<N> a, double b) { return a -= b; }
template <int N> Jet<N> operator-(double b, const Jet<N>& a) { return (-a) += b; }
template <int N> Jet<N> operator*(Jet<N> a, double s) { return a *= s; }
template <int N> Jet<N> operator*(double s, Jet<N> a) { return a *= s; }
template <int N> Jet<N> operator/(Jet<N> a, double s) { return a *= (1.0 / s); }

template <int N> Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
    Jet<N> r;
    for (int k = 0; k <= N; ++k) {
        double s = 0;
        for (int i = 0; i <= k; ++i)
            s += a.c[i] * b.c[k - i];
        r.c[k] = s;
    }
    return r;
}

template <int N> Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
    Jet<N> r;
    const double inv = 1.0 / b.c[0];
    for (int k = 0; k <= N; ++k) {
        double s = a.c[k];
        for (int i = 1; i <= k; ++i)
            s -= b.c[i] * r.c[k - i];
        r.c[k] = s * inv;
    }
    return r;
}
template <int N> Jet<N> operator/(double a, const Jet<N>& b) { return Jet<N>(a) / b; }

template <int N> Jet<N> sqrt(const Jet<N>& a) {
    Jet<N> r;
    r.c[0] = std::sqrt(a.c[0]);
    const double inv = 1.0 / (2.0 * r.c[0]);
    for (int k = 1; k <= N; ++k) {
        double s = a.c[k];
        for (int i = 1; i < k; ++i)
            s -= r.c[i] * r.c[k - i];
        r.c[k] = s * inv;
    }
    return r;
}

template <int N> Jet<N> exp(const Jet<N>& a) {
    Jet<N> r;
    r.c[0] = std::exp(a.c[0]);
    for (int k = 1; k <= N; ++k) {
        double s = 0;
        for (int i = 1; i <= k; ++i)
            s += i * a.c[i] * r.c[k - i];
        r.c[k] = s / k;
    }
    return r;
}

template <int N> Jet<N> log(const Jet<N>& a) {
    Jet<N> r;
    r.c[0] = std::log(a.c[0]);
    for (int k = 1; k <= N; ++k) {
        double s = k * a.c[k];
        for (int i = 1; i < k; ++i)
            s -= i * r.c[i] * a.c[k - i];
        r.c[k] = s / (k * a.c[0]);
    }
    return r;
}

/// a^p for real p (a > 0 where p is not an integer).
template <int N> Jet<N> pow(const Jet<N>& a, double p) {
    Jet<N> r;
    r.c[0] = std::pow(a.c[0], p);
    for (int k = 1; k <= N; ++k) {
        double s = 0;
        for (int i = 1; i <= k; ++i)
            s += (p * i - (k - i)) * a.c[i] * r.c[k - i];
        r.c[k] = s / (k * a.c[0]);
    }
    return r;
}

/// sin and cos together (their recurrences feed each other).
template <int N> void sincos(const Jet<N>& a, Jet<N>& s, Jet<N>& co) {
    s = Jet<N>();
    co = Jet<N>();
    s.c[0] = std::sin(a.c[0]);
    co.c[0] = std::cos(a.c[0]);
    for (int k = 1; k <= N; ++k) {
        double ss = 0, cc = 0;
        for (int i = 1; i <= k; ++i) {
            ss += i * a.c[i] * co.c[k - i];
            cc -= i * a.c[i] * s.c[k - i];
        }
        s.c[k] = ss / k;
        co.c[k] = cc / k;
    }
}
template <int N> Jet<N> sin(const Jet<N>& a) {
    Jet<N> s, c;
    sincos(a, s, c);
    return s;
}
template <int N> Jet<N> cos(const Jet<N>& a) {
    Jet<N> s, c;
    sincos(a, s, c);
    return c;
}

/// Composes a Taylor series f (coefficients about x0) with a jet d whose constant term is
/// ignored (taken as 0): returns f(x0 + d). Used where an inner function is known only by its
/// Taylor coefficients at a point (series elements, tables, implicit functions).
template <int N> Jet<N> compose(const Jet<N>& f, Jet<N> d) {
    d.c[0] = 0.0;
    Jet<N> r(f.c[N]);
    for (int k = N - 1; k >= 0; --k)
        r = r * d + f.c[k];
    return r;
}

/// Derivative of a jet as a jet of the same order (top coefficient becomes 0).
template <int N> Jet<N> differentiate(const Jet<N>& f) {
    Jet<N> r;
    for (int k = 0; k < N; ++k)
        r.c[k] = (k + 1) * f.c[k + 1];
    return r;
}

/// Scalar helpers that read the same for double and Jet.
inline double valueOf(double x) { return x; }
template <int N> double valueOf(const Jet<N>& x) { return x.c[0]; }

} // namespace isolab
