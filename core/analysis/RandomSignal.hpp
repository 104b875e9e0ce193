#pragma once
/// @file RandomSignal.hpp
/// Power spectral densities given as points, and a seeded stationary Gaussian realisation of
/// one (SPEC §1.5).

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

namespace isolab {

using PsdPoints = std::vector<std::array<double, 2>>; ///< [f_hz, S] with f increasing, S > 0

/// S(f): log–log linear between the points, zero outside [first f, last f].
double psdValue(const PsdPoints& psd, double fHz);

/// ∫ S df over the whole spectrum, exact for the log–log interpolation (each segment is a
/// power law).
double psdIntegral(const PsdPoints& psd);

/// In-place radix-2 FFT (size a power of two): X_k = Σ x_n e^{∓2πikn/N}, − for forward.
void fft(std::vector<std::complex<double>>& x, bool inverse = false);

/// A realisation of a stationary process with one-sided PSD `psd`, sampled at `fs` Hz, `n`
/// samples (a power of two), periodic with period n/fs. Spectral representation: line k
/// (f_k = k fs/n) has the amplitude √(2 S(f_k) Δf) and a phase drawn uniformly from a
/// mt19937_64 seeded with `seed`, so the periodogram of the series is the target exactly and the
/// values are Gaussian in the limit of many lines. The same seed gives the same series on every
/// platform (no std::distribution is used).
std::vector<double> synthesizeSeries(const PsdPoints& psd, double fs, std::size_t n,
                                     std::uint64_t seed);

} // namespace isolab
