#include "model/MultiAxis.hpp"

#include "numerics/Format.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace isolab {
namespace {

std::string axisKey(Axis a) {
    return "axes." + std::string(toString(a));
}

/// The axis whose design `a` uses: `a` itself, or the end of its `same_as` chain. Assumes
/// `validateMultiAxis` (no cycle); stops after three steps regardless.
Axis resolved(const MultiAxisDesign& p, Axis a) {
    for (int i = 0; i < 3; ++i) {
        const auto it = p.axes.find(a);
        if (it == p.axes.end() || !it->second.sameAs)
            return a;
        a = *it->second.sameAs;
    }
    return a;
}

} // namespace

const std::vector<Axis>& allAxes() {
    static const std::vector<Axis> axes = {Axis::Z, Axis::X, Axis::Y};
    return axes;
}

std::string_view toString(Axis a) {
    switch (a) {
    case Axis::Z:
        return "z";
    case Axis::X:
        return "x";
    case Axis::Y:
        return "y";
    }
    return "z";
}

std::optional<Axis> axisFromString(std::string_view name) {
    for (Axis a : allAxes())
        if (toString(a) == name)
            return a;
    return std::nullopt;
}

Axis singleAxisName(const Design& d) {
    return d.payload.orientation == Orientation::Vertical ? Axis::Z : Axis::X;
}

MultiAxisDesign fromSingleDesign(const Design& d) {
    MultiAxisDesign p;
    p.title = d.title;
    p.description = d.description;
    p.payloadMass = d.payload.mass;
    p.gravity = d.gravity;
    const Axis a = singleAxisName(d);
    p.stack = {a};
    p.axes[a].design = d;
    return p;
}

std::vector<Axis> axesOf(const MultiAxisDesign& p) {
    std::vector<Axis> out;
    for (Axis a : allAxes())
        if (p.axes.count(a))
            out.push_back(a);
    return out;
}

double stageMass(const MultiAxisDesign& p, Axis a) {
    for (int i = 0; i < 4; ++i) {
        const auto it = p.axes.find(a);
        if (it == p.axes.end())
            return 0.0;
        if (it->second.stageMass)
            return *it->second.stageMass;
        if (!it->second.sameAs)
            return 0.0;
        a = *it->second.sameAs;
    }
    return 0.0;
}

double supportedMass(const MultiAxisDesign& p, Axis a) {
    double m = p.payloadMass;
    const auto at = std::find(p.stack.begin(), p.stack.end(), a);
    if (at == p.stack.end())
        return m;
    for (auto it = std::next(at); it != p.stack.end(); ++it)
        m += stageMass(p, *it);
    return m;
}

Design axisDesign(const MultiAxisDesign& p, Axis a) {
    const auto it = p.axes.find(resolved(p, a));
    if (it == p.axes.end())
        throw DesignError("axes", "the project has no axis " + std::string(toString(a)));
    Design d = it->second.design;
    d.title = p.title;
    d.description = p.description;
    d.gravity = p.gravity;
    d.payload.mass = supportedMass(p, a);
    return d;
}

void shareValues(MultiAxisDesign& p) {
    for (auto& [a, e] : p.axes) {
        e.design.title = p.title;
        e.design.description = p.description;
        e.design.gravity = p.gravity;
        e.design.payload.mass = p.payloadMass;
    }
}

void validateMultiAxis(const MultiAxisDesign& p) {
    if (!(p.payloadMass > 0) || !std::isfinite(p.payloadMass))
        throw DesignError("payload.mass", "must be positive, got " + formatNumber(p.payloadMass));
    if (p.axes.empty())
        throw DesignError("axes", "expected at least one axis (z, x or y)");
    std::set<Axis> seen;
    for (std::size_t i = 0; i < p.stack.size(); ++i) {
        const Axis a = p.stack[i];
        const std::string path = "stack[" + std::to_string(i) + "]";
        if (!p.axes.count(a))
            throw DesignError(path, "axis " + std::string(toString(a)) +
                                        " is not in axes (the stack lists the project's axes)");
        if (!seen.insert(a).second)
            throw DesignError(path, "axis " + std::string(toString(a)) +
                                        " is listed twice (each axis once, from the ground up)");
    }
    for (Axis a : axesOf(p))
        if (!seen.count(a))
            throw DesignError("stack", "axis " + std::string(toString(a)) +
                                           " is missing (list every axis once, from the "
                                           "ground up)");
    for (const auto& [a, e] : p.axes) {
        if (e.stageMass && (!std::isfinite(*e.stageMass) || *e.stageMass < 0))
            throw DesignError(axisKey(a) + ".stage_mass",
                              "must be zero or positive (kg), got " + formatNumber(*e.stageMass));
        if (!e.sameAs)
            continue;
        const std::string path = axisKey(a) + ".same_as";
        if (!p.axes.count(*e.sameAs))
            throw DesignError(path, "names axis " + std::string(toString(*e.sameAs)) +
                                        ", which the project does not have");
        // Follow the chain: it must end at an axis of its own within the three axes.
        std::vector<Axis> chain = {a};
        Axis next = *e.sameAs;
        while (true) {
            if (std::find(chain.begin(), chain.end(), next) != chain.end()) {
                std::string cycle;
                for (Axis c : chain)
                    cycle += std::string(toString(c)) + " -> ";
                throw DesignError(path, "same_as cycle: " + cycle + std::string(toString(next)) +
                                            " (one axis of the chain must be a design of its "
                                            "own)");
            }
            chain.push_back(next);
            const auto it = p.axes.find(next);
            if (it == p.axes.end() || !it->second.sameAs)
                break;
            next = *it->second.sameAs;
        }
    }
}

AxisPath splitAxisPath(const std::string& path) {
    const std::string prefix = "axes.";
    if (path.compare(0, prefix.size(), prefix) != 0)
        return {std::nullopt, path};
    const auto dot = path.find('.', prefix.size());
    const std::string name = path.substr(
        prefix.size(), dot == std::string::npos ? std::string::npos : dot - prefix.size());
    const auto axis = axisFromString(name);
    if (!axis)
        throw DesignError(path, "unknown axis \"" + name + "\" (expected z, x or y)");
    if (dot == std::string::npos || dot + 1 >= path.size())
        throw DesignError(path, "expected a parameter of the axis, e.g. " + prefix + name +
                                    ".added[0].stiffness");
    return {axis, path.substr(dot + 1)};
}

} // namespace isolab
