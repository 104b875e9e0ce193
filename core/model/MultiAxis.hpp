#pragma once
/// @file MultiAxis.hpp
/// A multi-axis project (3-D isolation, thesis ch. 7): up to three axes `z`, `x`, `y` sharing
/// one payload, each a complete one-degree-of-freedom `Design`, stacked from the ground up.
/// Every analysis stays a function of one `Design`: `axisDesign` derives the effective design
/// of an axis, whose payload mass is the mass that axis supports.

#include "model/Design.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isolab {

/// An axis of a multi-axis project: `z` vertical, `x` and `y` horizontal.
enum class Axis { Z, X, Y };

/// Every axis, in the order files, tables and reports list them (z, x, y).
const std::vector<Axis>& allAxes();
/// "z", "x", "y".
std::string_view toString(Axis a);
/// The axis named "z", "x" or "y"; nullopt for any other text.
std::optional<Axis> axisFromString(std::string_view name);

/// One axis as stored in a project file.
struct AxisEntry {
    /// The axis's own one-DOF design. Its `title`, `description`, `gravity` and `payload.mass`
    /// are not used: the project's shared values replace them (see `axisDesign`).
    Design design;
    /// kg, the moving mass of this stage, carried by every stage below it; nullopt: not given
    /// (0 for an axis of its own, the referenced axis's value for a `same_as` axis).
    std::optional<double> stageMass;
    /// `{"same_as": "x"}`: this axis is a copy of another (its design and, unless given, its
    /// stage mass); its supported mass still follows its own place in the stack.
    std::optional<Axis> sameAs;
    bool operator==(const AxisEntry&) const = default;
};

/// A project of one to three axes sharing a payload.
struct MultiAxisDesign {
    std::string title;
    std::string description;
    double payloadMass = 1.0; ///< kg, the isolated payload (top of the stack)
    double gravity = 9.81;
    /// The axes from the ground up: each stage carries every stage above it.
    std::vector<Axis> stack;
    std::map<Axis, AxisEntry> axes;
    /// Top-level keys the program does not know, kept for a round trip: key -> raw JSON text.
    std::map<std::string, std::string> extra;
    bool operator==(const MultiAxisDesign&) const = default;
};

/// The axis a one-axis design is: `z` when vertical, `x` when horizontal.
Axis singleAxisName(const Design& d);
/// A one-axis project holding `d` (its title, description, gravity and payload mass shared).
MultiAxisDesign fromSingleDesign(const Design& d);

/// Axes present in the project, in the order of `allAxes` (z, x, y).
std::vector<Axis> axesOf(const MultiAxisDesign& p);
/// The stage mass of an axis (kg), after following `same_as`.
double stageMass(const MultiAxisDesign& p, Axis a);
/// The mass an axis supports: the payload plus the stage mass of every axis above it in the
/// stack.
double supportedMass(const MultiAxisDesign& p, Axis a);
/// The effective one-DOF design of an axis: its own design (or the one it is `same_as`) with
/// the project's title, description and gravity, and `payload.mass` = `supportedMass`.
Design axisDesign(const MultiAxisDesign& p, Axis a);

/// Copies the project's shared values (title, description, gravity, payload mass) into every
/// axis's own design, where they are not used: two projects that mean the same compare equal.
void shareValues(MultiAxisDesign& p);

/// Checks the structure: at least one axis; the stack lists every axis exactly once and
/// nothing else; no negative or non-finite stage mass; `same_as` names another axis of the
/// project with no cycle; a positive payload mass. Throws DesignError naming the JSON path
/// (`stack[1]`, `axes.x.stage_mass`, `axes.y.same_as`). Each axis's own design is checked by
/// `Model::build` of `axisDesign` (the caller prefixes the path with `axes.AXIS.`).
void validateMultiAxis(const MultiAxisDesign& p);

/// A parameter path with an optional axis prefix: "axes.x.added[0].stiffness" is axis x and
/// "added[0].stiffness"; "added[0].stiffness" has no axis.
struct AxisPath {
    std::optional<Axis> axis;
    std::string path; ///< the path inside the axis's design
};
/// Splits the axis prefix off `path`. Throws DesignError for "axes.w.…" (unknown axis) or a
/// bare "axes.x".
AxisPath splitAxisPath(const std::string& path);

} // namespace isolab
