#pragma once
/// @file RandomExcitation.hpp
/// `excitation.random` of a project file (SPEC §1.5): the one-sided power spectral density of
/// the base acceleration, with the duration and seed of its time-domain realisation.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace isolab {

struct RandomExcitation {
    /// [f_hz, S] pairs, S in (m/s²)²/Hz (or (rad/s²)²/Hz for a rotation); log–log linear
    /// between points, zero outside them.
    std::vector<std::array<double, 2>> psd;
    std::string csvFile;     ///< the CSV path as written in the file (empty: points inline)
    double duration = 300;   ///< s, length of the time-domain realisation
    std::uint64_t seed = 1;  ///< seed of the time-domain realisation
    std::map<std::string, std::string> extra; ///< unknown keys kept for a round trip (raw JSON)
    bool operator==(const RandomExcitation&) const = default;
};

/// Throws DesignError naming the JSON path below `path` ("excitation.random"): fewer than two
/// points, a non-positive or non-finite frequency or PSD value, frequencies not increasing, a
/// non-positive duration.
void validateRandomExcitation(const RandomExcitation& r,
                              const std::string& path = "excitation.random");

} // namespace isolab
