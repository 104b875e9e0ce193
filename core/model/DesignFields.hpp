#pragma once
/// @file DesignFields.hpp
/// The design-level fields of a project file (SPEC §2), declared once: payload, gravity,
/// damping, range, operating point, excitation (with its random part of version 2) and
/// re-centring. Per field: its JSON path, label, quantity, bound, kind, the version that
/// introduced it and, for a choice, its values. The file reader and writer, `ParamPath`,
/// `validateDesignValues`, the parameter panel and the report all iterate this table; the
/// enum <-> string conversions of the design exist here only.

#include "model/Catalogue.hpp"
#include "model/Design.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace isolab {

/// What a field holds. Number and Integer are read as JSON numbers, Choice as one of the
/// field's `choices`, Text as a string.
enum class FieldKind { Number, Integer, Choice, Text };
/// The section of the parameter panel that shows the field (None: file and CLI only).
enum class FieldPanel { None, Design, Payload };

/// One design-level field. `path` is the JSON location and the ParamPath name at once:
/// "payload.mass" is key "mass" of object "payload", "range[1]" element 1 of the list "range",
/// "excitation.random.seed" key "seed" of "excitation" › "random".
struct DesignField {
    const char* path = "";
    const char* label = "";      ///< stands alone: "Payload mass"
    const char* panelLabel = ""; ///< inside its panel section ("Mass"); empty: `label`
    const char* tooltip = "";
    FieldKind kind = FieldKind::Number;
    Quantity quantity = Quantity::Dimensionless; ///< for display units
    bool inQUnits = false;       ///< a position along q: shown in the coordinate's unit
    const char* unit = "";       ///< SI unit text when `quantity` gives none (translation)
    const char* unitRotation = ""; ///< the same for a rotation coordinate; empty: `unit`
    Bound bound = Bound::Any;    ///< checked by validateDesignValues when `applies`
    const char* boundNote = "";  ///< completes the message: "must be positive" + note
    /// A check involving other fields (f_max above f_min): the message, empty when fine.
    std::string (*relation)(const Design&) = nullptr;
    const char* relationPath = ""; ///< the path its message names; empty: `path`
    int version = 1;             ///< the file version that introduced the field
    FieldPanel panel = FieldPanel::None;
    bool logScale = false;       ///< the panel's slider spans decades
    bool sweep = false;          ///< offered by parameterPaths (sweep and solve pickers)
    std::span<const char* const> choices{}; ///< Choice: the JSON strings, in enum order
    /// Whether the field means something in this design (checked, shown); null: always.
    bool (*applies)(const Design&) = nullptr;
    /// Whether the field has a value at all (the random part is optional); null: always.
    bool (*exists)(const Design&) = nullptr;
    /// Whether the writer writes it; null: whenever it exists.
    bool (*written)(const Design&) = nullptr;
    /// Reader: the message when the key is missing though required; null: optional.
    const char* (*required)(const Design&) = nullptr;
    /// Number / Integer: the value (SI); Choice: the enum's index into `choices`.
    double (*get)(const Design&) = nullptr;
    void (*set)(Design&, double) = nullptr;
    /// Text: the string.
    std::string* (*text)(Design&) = nullptr;

    /// The JSON object holding the key: "" (top level), "payload", "excitation.random".
    std::string section() const;
    /// The key inside `section()`: "mass", "range" (for "range[0]").
    std::string key() const;
    /// The list index of "range[1]"; -1 for a plain key.
    int index() const;
    bool appliesTo(const Design& d) const { return !applies || applies(d); }
    bool existsIn(const Design& d) const { return !exists || exists(d); }
    bool writtenFor(const Design& d) const {
        return existsIn(d) && (written ? written(d) : true);
    }
    /// Choice: the current value as its JSON string.
    std::string choiceText(const Design& d) const;
    /// The field's SI unit text for the coordinate (empty: see quantity / inQUnits).
    std::string unitFor(Coordinate c) const;
};

/// Paths of the fields that GUI code addresses directly (a view editing the excitation, the
/// load-sensitivity plot of payload mass). The table's rows use the same constants.
namespace fieldpath {
inline constexpr const char* kPayloadMass = "payload.mass";
inline constexpr const char* kAmplitude = "excitation.amplitude";
inline constexpr const char* kFMin = "excitation.f_min";
inline constexpr const char* kFMax = "excitation.f_max";
inline constexpr const char* kForce = "excitation.force";
inline constexpr const char* kHarmonics = "excitation.harmonics";
} // namespace fieldpath

/// The section of `excitation.random` (SPEC §1.5): its spectrum (points or a CSV file) is not a
/// field of this table (a list, read and written with the section), its duration and seed are.
inline constexpr const char* kRandomSection = "excitation.random";

/// The top-level keys of a project file in file order (SPEC §2): the sections of the fields
/// below and "format", "version", "original", "added", "view", which the file reader and
/// writer handle themselves. A field whose top key is missing here is neither read nor written.
std::span<const char* const> fileTopLevelKeys();
/// The top-level key of a field path: "payload" of "payload.mass", "range" of "range[0]".
std::string topKey(std::string_view path);
/// Whether a top-level key holds design-level fields (false for "original", "view", …).
bool holdsDesignFields(std::string_view key);

/// Every design-level field, in the order the file writes them.
std::span<const DesignField> designFields();
/// The field at a path ("payload.mass"), or nullptr.
const DesignField* findDesignField(std::string_view path);
/// The field at a path; throws std::logic_error when the table has none (a programming error).
const DesignField& designField(std::string_view path);

/// The value of a Choice field from its JSON string; nullopt when it is not one of `choices`.
std::optional<int> choiceIndex(const DesignField& f, std::string_view value);

/// Enum <-> JSON string, once for each enum of the design.
std::string_view toString(Coordinate c);
std::string_view toString(Orientation o);
std::string_view toString(ExcitationKind k);
std::string_view toString(RecenterMode m);

/// Why `v` is outside the bound of `f` ("must be positive, got -1"); empty when inside.
std::string boundProblem(const DesignField& f, double v);
/// The problem with field `f` in `d` (non-finite, out of its bound, or its relation), as the
/// message after the path; empty when fine or not applicable. `path` receives the JSON path the
/// message is about (a relation may name another one, "range" for the pair).
std::string fieldProblem(const DesignField& f, const Design& d, std::string* path = nullptr);

/// Checks every design-level field in table order; throws DesignError(path, message) at the
/// first problem. (Declared in Model.hpp too, where Model::build uses it.)
void validateDesignValues(const Design& d);

} // namespace isolab
