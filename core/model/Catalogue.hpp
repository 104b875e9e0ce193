#pragma once
/// @file Catalogue.hpp
/// The element catalogue of SPEC §1.1, declared once: every element type with its parameters
/// (JSON key, label, unit, default, valid range, scale, drag-handle axis). The same table serves
/// the file reader/writer, validation messages, the parameter panel, sweep/solve paths and the
/// drag handles.

#include "model/Element.hpp"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isolab {

/// Physical quantity of a parameter (drives display units in the GUI). A parameter's unit comes
/// from what it is: only the generalized quantities (along q) change with the coordinate.
enum class Quantity {
    Dimensionless,
    Count,
    Length,
    Angle,
    Mass,
    Force,      ///< generalized force along q: N (N·m for rotation)
    Stiffness,  ///< generalized stiffness d²U/dq²: N/m (N·m/rad for rotation)
    SpringRate, ///< a physical spring between two points: N/m whatever the coordinate
    Pressure,
    Area,
    Volume,
    FlexuralRigidity,
    MagneticMoment,
    Coefficient ///< polynomial coefficients: units depend on the power
};

enum class Bound { Any, Positive, NonNegative, AtLeastOne };
enum class HandleAxis { None, Horizontal, Vertical };

struct ParamSpec {
    std::string key;
    std::string label;
    std::string unit; ///< SI unit as text, translation coordinate
    Quantity quantity = Quantity::Dimensionless;
    /// What the parameter is when a file omits it (optional parameters): makeElement fills it
    /// in before the factory runs, and the panel and the report show it, so all three agree.
    /// For a required parameter, the value a new element starts with.
    double defaultValue = 0.0;
    /// The value a new element (palette, defaultElement) starts with where it differs from
    /// defaultValue: an omitted polynomial coefficient is 0, a new polynomial has k1 = 1000 N/m.
    std::optional<double> newValue = std::nullopt;
    Bound bound = Bound::Any;
    bool logScale = false;      ///< spans decades: log slider
    bool balanceAllowed = false;///< may be given as "balance"
    bool integer = false;
    bool optional = false;      ///< may be omitted (defaultValue used)
    HandleAxis handle = HandleAxis::None;
    std::string tooltip;

    /// The value a new element starts with: newValue if given, else defaultValue.
    double initialValue() const { return newValue.value_or(defaultValue); }
};

struct ChoiceSpec {
    std::string key;
    std::string label;
    std::vector<std::string> values;
    std::string defaultValue;
};

enum class Role { Original, Added, Either };

/// What describes an element besides its numeric parameters and choices (its JSON fields).
enum class ElementExtra {
    None,       ///< parameters only
    Children,   ///< `elements`: two child elements (series)
    Expression, ///< `energy` and `constants` (expression)
    Table,      ///< `points`: [q, F] pairs or a CSV path (force_table)
};

/// Factory: builds the element from validated data. `path` names it in error messages.
using ElementFactory = std::function<ElementPtr(const ElementData&, const ElementContext&,
                                                const std::string& path)>;

struct ElementType {
    std::string type;        ///< JSON type name
    std::string label;       ///< "Oblique springs"
    std::string description; ///< one line for the palette
    /// The potential (or force law) in plain text with Unicode symbols, as the manual and
    /// `isolab elements` print it; symbols are the parameters' (see ParamSpec::tooltip).
    std::string formula;
    /// A paragraph for the manual and `isolab elements TYPE`: what the element is, when to use
    /// it, what its parameters mean together. Plain text, no markup.
    std::string details;
    Role role = Role::Either;
    std::vector<ParamSpec> params;
    std::vector<ChoiceSpec> choices;
    ElementExtra extra = ElementExtra::None;
    ElementFactory make;

    const ParamSpec* param(std::string_view key) const;
    const ChoiceSpec* choice(std::string_view key) const;
};

/// The bound as users read it: "> 0", "≥ 0", "≥ 1" or "any".
const char* boundText(Bound b);
/// "original", "added" or "either": which system the element usually belongs to.
const char* roleText(Role r);

/// Every element type of SPEC §1.1 (immutable).
const std::vector<ElementType>& elementCatalogue();
/// nullptr when unknown.
const ElementType* findElementType(std::string_view type);

/// An element of the given type with its default parameters (for the GUI palette and tests).
ElementData defaultElement(std::string_view type);

/// `e` (and its children) with every omitted optional parameter and choice set to its table
/// default: what the element means physically. Unknown types are returned unchanged.
ElementData withDefaults(const ElementData& e);

/// Checks an element's parameters against its table: presence, bounds, finiteness, choices.
/// Throws DesignError naming `path.key`.
void validateElementData(const ElementData& e, const std::string& path);

/// Builds an element (validated, omitted optional values filled by withDefaults) or throws
/// DesignError.
ElementPtr makeElement(const ElementData& e, const ElementContext& ctx, const std::string& path);

} // namespace isolab
