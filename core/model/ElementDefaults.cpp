#include "model/ElementDefaults.hpp"

#include "model/BalanceFix.hpp"

#include "model/Catalogue.hpp"
#include "model/Model.hpp"

#include <algorithm>
#include <cmath>

namespace isolab {

namespace {

/// Power n of a polynomial coefficient from its unit "N/m", "N/m²", "N/m³", "N/m⁵".
int coefficientPower(const std::string& unit) {
    if (unit.ends_with("²"))
        return 2;
    if (unit.ends_with("³"))
        return 3;
    if (unit.ends_with("⁵"))
        return 5;
    return 1;
}

/// How a parameter of quantity q scales with length factor f and force factor w, keeping every
/// force of the element proportional to w and every length to f.
double factor(const ParamSpec& p, double f, double w) {
    switch (p.quantity) {
    case Quantity::Length:
        return f;
    case Quantity::Force:
        return w;
    case Quantity::Mass:
        return w; // weight mp·g
    case Quantity::Stiffness:
    case Quantity::SpringRate:
        return w / f;
    case Quantity::Area:
        return w; // pressure unchanged: force p·A
    case Quantity::Volume:
        return w * f; // K = n p A² / V stays a stiffness (w / f)
    case Quantity::FlexuralRigidity:
        return w * f * f; // P_cr = π² EI / L²
    case Quantity::MagneticMoment:
        return std::sqrt(w) * f * f; // force ∝ m1 m2 / g⁴
    case Quantity::Coefficient:
        return w / std::pow(f, coefficientPower(p.unit));
    case Quantity::Dimensionless:
    case Quantity::Count:
    case Quantity::Angle:
    case Quantity::Pressure:
        break;
    }
    return 1.0;
}

bool anyBalance(const std::vector<ElementData>& list) {
    for (const auto& e : list)
        if (!e.balance.empty() || anyBalance(e.children))
            return true;
    return false;
}

} // namespace

ElementData scaleElementDefaults(const ElementData& e, double f, double w) {
    ElementData out = e;
    if (const ElementType* t = findElementType(e.type))
        for (const ParamSpec& p : t->params)
            if (auto it = out.numbers.find(p.key); it != out.numbers.end())
                it->second *= factor(p, f, w);
    for (auto& pt : out.points) {
        pt[0] *= f;
        pt[1] *= w;
    }
    for (auto& c : out.children)
        c = scaleElementDefaults(c, f, w);
    return out;
}

ElementData defaultElementFor(std::string_view type, const Design& design, bool added) {
    ElementData base = defaultElement(type);
    if (!findElementType(type))
        return base;
    // A second "balance" would be ambiguous, and an added system does not carry the load:
    // the catalogue's default instead (0 would break a positive-only pressure).
    if (added || anyBalance(design.original) || anyBalance(design.added))
        fixBalance(base);

    const double reach = std::max(std::abs(design.range[0]), std::abs(design.range[1]));
    // A quarter beyond the range: a table or a stroke should not end exactly at the range end.
    const double lengthScale =
        reach > 0 && std::isfinite(reach) ? 1.25 * reach / kDefaultsReferenceRange : 1.0;
    const double g = design.gravity > 0 ? design.gravity : 9.81;
    double weight = design.payload.mass * g;
    if (design.payload.coordinate == Coordinate::Rotation)
        weight *= design.payload.arm;
    const double forceScale =
        weight > 0 && std::isfinite(weight) ? weight / kDefaultsReferenceWeight : 1.0;

    const ElementData first = scaleElementDefaults(base, lengthScale, forceScale);
    if (!designBuilds(design))
        return first; // nothing to check against: the scaled defaults are the best guess
    // Elements with a singularity near their own size (magnets' gap, a pendulum's length, a
    // table's end) need their lengths beyond the range: grow them until the design builds. An
    // element carrying the whole weight beside one that is balanced (a second air spring) can
    // leave nothing to balance: then it carries less.
    Design trial = design;
    auto& list = added ? trial.added : trial.original;
    list.push_back(first);
    for (const double share : {1.0, 0.5, 0.25, 0.1, 0.03, 0.01, 0.001}) {
        double f = lengthScale;
        for (int attempt = 0; attempt < 12; ++attempt, f *= 1.5) {
            list.back() = scaleElementDefaults(base, f, forceScale * share);
            if (designBuilds(trial))
                return list.back();
        }
    }
    return first;
}

Design starterDesign(const std::string& title) {
    Design d;
    d.title = title;
    d.payload.mass = 50;
    ElementData spring = defaultElement("linear_spring");
    spring.numbers["stiffness"] = 5000;
    d.original.push_back(spring);
    d.range = {-0.05, 0.05};
    return d;
}

} // namespace isolab
