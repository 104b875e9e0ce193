// PSD interpolation and the random-phase synthesis of a stationary series.
#include "analysis/RandomSignal.hpp"
#include "numerics/Interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace isolab {

double psdValue(const PsdPoints& psd, double f) {
    if (psd.size() < 2 || !(f >= psd.front()[0]) || !(f <= psd.back()[0]))
        return 0.0;
    auto it = std::upper_bound(psd.begin(), psd.end(), f,
                               [](double x, const std::array<double, 2>& p) { return x < p[0]; });
    if (it == psd.end())
        return psd.back()[1];
    const auto& b = *it;
    const auto& a = *(it - 1);
    return logLerp(a[0], a[1], b[0], b[1], f);
}

double psdIntegral(const PsdPoints& psd) {
    double sum = 0;
    for (std::size_t i = 1; i < psd.size(); ++i) {
        const double f0 = psd[i - 1][0], f1 = psd[i][0], s0 = psd[i - 1][1], s1 = psd[i][1];
        // S = s0 (f/f0)^e, ∫ = s0 f0/(e+1) ((f1/f0)^(e+1) − 1), or s0 f0 ln(f1/f0) at e = −1.
        const double e = std::log(s1 / s0) / std::log(f1 / f0);
        if (std::abs(e + 1) < 1e-12)
            sum += s0 * f0 * std::log(f1 / f0);
        else
            sum += s0 * f0 / (e + 1) * (std::pow(f1 / f0, e + 1) - 1);
    }
    return sum;
}

void fft(std::vector<std::complex<double>>& x, bool inverse) {
    const std::size_t n = x.size();
    if (n == 0 || (n & (n - 1)) != 0)
        throw std::invalid_argument("fft: the size must be a power of two");
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j)
            std::swap(x[i], x[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double ang = (inverse ? 2 : -2) * std::numbers::pi / double(len);
        for (std::size_t i = 0; i < n; i += len) {
            for (std::size_t k = 0; k < len / 2; ++k) {
                // Twiddle computed directly (not by recurrence): no error growth on long sizes.
                const std::complex<double> w = std::polar(1.0, ang * double(k));
                const std::complex<double> u = x[i + k], v = x[i + k + len / 2] * w;
                x[i + k] = u + v;
                x[i + k + len / 2] = u - v;
            }
        }
    }
}

std::vector<double> synthesizeSeries(const PsdPoints& psd, double fs, std::size_t n,
                                     std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const double df = fs / double(n);
    std::vector<std::complex<double>> spec(n);
    for (std::size_t k = 1; k < n / 2; ++k) {
        // One draw per line, also for lines outside the spectrum: the phases of the lines
        // inside do not depend on where the spectrum starts.
        const double u = double(rng() >> 11) * 0x1.0p-53;
        const double s = psdValue(psd, double(k) * df);
        if (s <= 0)
            continue;
        // x_n = Σ A_k cos(2π k n/N + φ_k) = Σ (A_k/2)(e^{iφ} e^{…} + c.c.)
        const double amp = std::sqrt(2 * s * df);
        const std::complex<double> c = std::polar(amp / 2, 2 * std::numbers::pi * u);
        spec[k] = c;
        spec[n - k] = std::conj(c);
    }
    fft(spec, true);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = spec[i].real();
    return x;
}

} // namespace isolab
