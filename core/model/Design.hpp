#pragma once
/// @file Design.hpp
/// The design as a plain value: what a project file holds, in SI units.

#include "model/RandomExcitation.hpp"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace isolab {

/// Kind of generalized coordinate q.
enum class Coordinate { Translation, Rotation };
/// Whether the payload weight acts along q.
enum class Orientation { Vertical, Horizontal };

struct Payload {
    double mass = 1.0;                           ///< kg
    Coordinate coordinate = Coordinate::Translation;
    Orientation orientation = Orientation::Vertical;
    double arm = 1.0;                            ///< m, rotation only: payload distance from the hinge
    bool operator==(const Payload&) const = default;
};

/// One element of the original or added system, as stored in a file.
struct ElementData {
    std::string type;                            ///< catalogue type name, e.g. "linear_spring"
    std::string name;                            ///< optional user label
    double center = 0.0;                         ///< the element's own zero, in q units
    bool enabled = true;
    std::map<std::string, double> numbers;       ///< numeric parameters by JSON key (SI)
    std::set<std::string> balance;               ///< keys given as "balance" (solved on build)
    std::map<std::string, std::string> choices;  ///< enumerated parameters, e.g. arrangement
    std::vector<ElementData> children;           ///< `series`: its two elements
    std::string expression;                      ///< `expression`: energy in q
    std::map<std::string, double> constants;     ///< `expression`: named constants
    std::vector<std::array<double, 2>> points;   ///< `force_table`: [q, F] pairs
    std::string pointsFile;                      ///< `force_table`: CSV path as written in the file
    /// Keys the program does not know, kept for a round trip: key -> raw JSON text.
    std::map<std::string, std::string> extra;

    double number(const std::string& key, double fallback = 0.0) const {
        auto it = numbers.find(key);
        return it == numbers.end() ? fallback : it->second;
    }
    std::string choice(const std::string& key, const std::string& fallback = {}) const {
        auto it = choices.find(key);
        return it == choices.end() ? fallback : it->second;
    }
    bool operator==(const ElementData&) const = default;
};

enum class RecenterMode { None, Continuous, Ratchet };
struct Recenter {
    RecenterMode mode = RecenterMode::None;
    double step = 0.005;
    bool operator==(const Recenter&) const = default;
};

/// `excitation.kind`: base displacement or a force on the payload (SPEC §1.3).
enum class ExcitationKind { Base, Force };

/// Harmonics of the harmonic balance unless the design or the command line says otherwise.
inline constexpr int kDefaultHarmonics = 7;
/// The most harmonics the harmonic balance takes (its cost grows as H³).
inline constexpr int kMaxHarmonics = 64;

struct Excitation {
    double amplitude = 0.002;  ///< base amplitude Y, q units (kind Base)
    double fMin = 0.2;         ///< Hz
    double fMax = 20.0;        ///< Hz
    int points = 200;
    ExcitationKind kind = ExcitationKind::Base;
    double force = 0.0;        ///< force amplitude F0, N or N·m (kind Force); 0: not given
    int harmonics = kDefaultHarmonics; ///< harmonic balance: harmonics above the mean (§1.4)
    std::optional<RandomExcitation> random = std::nullopt; ///< SPEC §1.5 (absent: none)
    bool operator==(const Excitation&) const = default;
};

/// The whole design. Values are SI. A Design may be invalid; `Model::build` validates it.
struct Design {
    std::string title;
    std::string description;
    Payload payload;
    double gravity = 9.81;
    double viscousDamping = 0.0;  ///< c, N·s/m (or N·m·s/rad)
    std::vector<ElementData> original;
    std::vector<ElementData> added;
    Recenter recenter;
    double operatingPoint = 0.0;
    std::array<double, 2> range{-0.05, 0.05};
    Excitation excitation;
    /// Keys the program does not know, kept for a round trip: JSON path relative to the top
    /// level (e.g. "color", "payload.color") -> raw JSON text.
    std::map<std::string, std::string> extra;

    bool operator==(const Design&) const = default;
};


/// A problem with the design, named by its JSON path (e.g. "added[0].stiffness").
class DesignError : public std::runtime_error {
public:
    DesignError(std::string path, const std::string& message)
        : std::runtime_error(path.empty() ? message : path + ": " + message),
          m_path(std::move(path)), m_message(message) {}
    const std::string& path() const { return m_path; }
    const std::string& message() const { return m_message; }

private:
    std::string m_path;
    std::string m_message;
};

} // namespace isolab
