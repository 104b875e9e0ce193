#include "model/Catalogue.hpp"

#include "elements/Elements.hpp"

#include <cmath>
#include <sstream>

namespace isolab {

const ParamSpec* ElementType::param(std::string_view key) const {
    for (const auto& p : params)
        if (p.key == key)
            return &p;
    return nullptr;
}

const ChoiceSpec* ElementType::choice(std::string_view key) const {
    for (const auto& c : choices)
        if (c.key == key)
            return &c;
    return nullptr;
}

namespace {

ParamSpec P(std::string key, std::string label, std::string unit, Quantity q, double def,
            Bound bound, std::string tip) {
    ParamSpec p;
    p.key = std::move(key);
    p.label = std::move(label);
    p.unit = std::move(unit);
    p.quantity = q;
    p.defaultValue = def;
    p.bound = bound;
    p.tooltip = std::move(tip);
    return p;
}
ParamSpec logScale(ParamSpec p) {
    p.logScale = true;
    return p;
}
ParamSpec balance(ParamSpec p) {
    p.balanceAllowed = true;
    return p;
}
ParamSpec integer(ParamSpec p) {
    p.integer = true;
    return p;
}
ParamSpec opt(ParamSpec p) {
    p.optional = true;
    return p;
}
ParamSpec newValue(ParamSpec p, double v) {
    p.newValue = v;
    return p;
}
ParamSpec handle(ParamSpec p, HandleAxis a) {
    p.handle = a;
    return p;
}

std::vector<ElementType> buildCatalogue() {
    using enum Quantity;
    using enum Bound;
    using namespace elements;
    std::vector<ElementType> c;

    c.push_back({"linear_spring", "Linear spring",
                 "Coil or torsion spring: U = ½kq² − Pq (convex, the usual original system)",
                 "U = ½ k q² − P q    (F = k q − P, K = k)",
                 "The usual original system: a coil spring on a translation coordinate, or a "
                 "torsion spring on a rotation coordinate (k in N·m/rad). The preload P is the "
                 "force the spring exerts on the payload along +q at q = 0; given as \"balance\" "
                 "it is solved so that the operating point is an equilibrium under the payload's "
                 "weight, which is what a seat or table spring adjusted to its load does.",
                 Role::Original,
                 {logScale(P("stiffness", "Stiffness", "N/m", Stiffness, 9128, NonNegative,
                             "Spring rate k (N·m/rad for a rotation coordinate)")),
                  opt(balance(P("preload", "Preload", "N", Force, 0, Any,
                                "Force on the payload along +q at q = 0; \"balance\" solves it so "
                                "the operating point is an equilibrium")))},
                 {}, ElementExtra::None, makeLinearSpring});

    c.push_back(
        {"oblique_springs", "Oblique springs",
         "Pre-compressed springs perpendicular to q at q = 0 (Carrella QZS): negative stiffness",
         "U = n · ½ k (√(q² + a²) − L0)²  (shifted so that U(0) = 0);  K(0) = n k (1 − L0/a)",
         "n identical springs of free length L0 that are perpendicular to q at q = 0, where each "
         "has the length a (the span). With a < L0 they are compressed and push the payload away "
         "from q = 0: negative stiffness K(0) = n k (1 − L0/a). Added to a vertical spring of "
         "stiffness kv, the stiffness at q = 0 vanishes when n k (L0/a − 1) = kv: the "
         "three-spring quasi-zero-stiffness isolator, which hardens at larger amplitudes.",
         Role::Added,
         {integer(opt(P("count", "Count", "", Count, 2, AtLeastOne, "Number of oblique springs"))),
          handle(logScale(P("stiffness", "Stiffness", "N/m", SpringRate, 2000, Positive,
                            "Rate of each oblique spring")),
                 HandleAxis::Vertical),
          P("free_length", "Free length", "m", Length, 0.15, Positive,
            "Unloaded length L0 of each spring"),
          handle(P("span", "Span", "m", Length, 0.0602, Positive,
                   "Spring length at q = 0 (springs perpendicular to q); span < free length "
                   "gives negative stiffness"),
                 HandleAxis::Horizontal)},
         {}, ElementExtra::None, makeObliqueSprings});

    c.push_back({"pendulum", "Pendulum",
                 "Payload hanging on a pendulum of length l (horizontal isolation)",
                 "translation: U = m g (l − √(l² − q²)), inertia m l²/(l² − q²);  rotation: U = m "
                 "g l (1 − cos θ)",
                 "The payload hangs on a pendulum of length l: the original system for horizontal "
                 "isolation (use orientation horizontal, so that no weight term is added along q; "
                 "the pendulum carries the weight). On a translation coordinate q is the "
                 "horizontal displacement and the payload's inertia grows as m l²/(l² − q²), so "
                 "|q| must stay below l; on a rotation coordinate q is the swing angle θ and "
                 "payload.arm should be l. The linear natural frequency √(g/l)/2π does not depend "
                 "on the mass.",
                 Role::Original,
                 {P("length", "Length", "m", Length, 1.0, Positive, "Pendulum length l")},
                 {}, ElementExtra::None, makePendulum});

    c.push_back({"inverted_pendulum", "Inverted pendulum",
                 "Mass on an inverted pendulum: concave potential −mp g (l − √(l² − q²))",
                 "translation: U = −mp g (l − √(l² − q²)), inertia mp l²/(l² − q²);  rotation: U "
                 "= −mp g l (1 − cos θ), inertia mp l²",
                 "A mass mp balanced on top of a rod of length l that moves with the payload: a "
                 "concave potential with K(0) = −mp g/l, the classic added system beside a "
                 "pendulum. It adds its own inertia to the payload's. On a translation coordinate "
                 "|q| must stay below l.",
                 Role::Added,
                 {handle(logScale(P("mass", "Mass", "kg", Mass, 1.0, Positive,
                                    "Mass mp on top of the inverted pendulum")),
                         HandleAxis::Vertical),
                  handle(P("length", "Length", "m", Length, 0.5, Positive,
                           "Length l of the inverted pendulum"),
                         HandleAxis::Horizontal)},
                 {}, ElementExtra::None, makeInvertedPendulum});

    c.push_back(
        {"air_spring", "Air spring",
         "Polytropic gas spring with optional auxiliary volume: K(0) = n p0 Ae²/V0",
         "up-force (p0 (V0/(V0 + Ae q))ⁿ − pa) Ae;  K(0) = n p0 Ae²/V0",
         "A gas spring of effective area Ae whose volume V0 at q = 0 includes any auxiliary tank; "
         "the gas follows p Vⁿ = constant (n = 1 isothermal, 1.4 adiabatic air). A larger volume "
         "lowers the stiffness and so the natural frequency. Given as \"balance\", the absolute "
         "pressure p0 is solved so that the spring carries the payload. Defined while the volume "
         "V0 + Ae q stays positive.",
         Role::Original,
         {P("area", "Effective area", "m²", Area, 0.01, Positive, "Effective area Ae"),
          logScale(P("volume", "Volume", "m³", Volume, 0.005, Positive,
                     "Gas volume V0 at q = 0, including any auxiliary tank")),
          opt(balance(P("pressure", "Pressure", "Pa", Pressure, 3e5, Positive,
                        "Absolute pressure p0 at q = 0; \"balance\" carries the load"))),
          opt(P("ambient", "Ambient pressure", "Pa", Pressure, 101325, NonNegative,
                "Absolute ambient pressure pa")),
          opt(P("polytropic", "Polytropic exponent", "", Dimensionless, 1.4, Positive,
                "n = 1 isothermal, 1.4 adiabatic (air)"))},
         {}, ElementExtra::None, makeAirSpring});

    c.push_back({"euler_spring", "Euler spring",
                 "Post-buckled pin-ended columns (exact elastica): a nearly constant force",
                 "exact elastica: P = 4 K(p)² EI/L²,  Δ/L = 2 − 2 E(p)/K(p),  Δ = Δ0 − q;  dP/dΔ "
                 "→ P_cr/(2L) for small Δ",
                 "count pin-ended columns of length L and bending stiffness EI, post-buckled by "
                 "the end shortening Δ0 at q = 0, computed with the exact elastica (K and E are "
                 "the complete elliptic integrals of the first and second kind of modulus p). "
                 "Just past buckling each column pushes with nearly the Euler load P_cr = π² "
                 "EI/L² while its stiffness is only about P_cr/(2L): a large load on a soft "
                 "spring, for vertical isolation. Given as \"balance\", the precompression Δ0 is "
                 "solved so that the columns carry the payload.",
                 Role::Either,
                 {integer(opt(P("count", "Count", "", Count, 1, AtLeastOne, "Number of columns"))),
                  P("length", "Length", "m", Length, 0.1, Positive, "Column length L"),
                  logScale(P("flexural_rigidity", "Flexural rigidity", "N·m²", FlexuralRigidity,
                             0.5, Positive, "Bending stiffness EI of each column")),
                  opt(balance(P("precompression", "Precompression", "m", Length, 0.01, Positive,
                                "End shortening Δ0 at q = 0; \"balance\" carries the load")))},
                 {}, ElementExtra::None, makeEulerSpring});

    c.push_back({"magnets", "Magnets",
                 "Payload magnet between two fixed magnets (coaxial point dipoles)",
                 "attract: U = −C (1/(g − q)³ + 1/(g + q)³),  repel: U = +C (1/(g − q)³ + 1/(g + "
                 "q)³),  C = μ0 m1 m2/(2π)  (shifted so that U(0) = 0)",
                 "A payload magnet of dipole moment m1 midway between two fixed coaxial magnets "
                 "of moment m2, each at the distance g (the gap) at q = 0, treated as point "
                 "dipoles. Attracting magnets give negative stiffness K(0) = −24 C/g⁵ (an added "
                 "system), repelling ones positive stiffness. Defined for |q| < g.",
                 Role::Added,
                 {logScale(P("moment_payload", "Payload moment", "A·m²", MagneticMoment, 1.0,
                             Positive, "Dipole moment m1 of the payload magnet")),
                  handle(logScale(P("moment_fixed", "Fixed moment", "A·m²", MagneticMoment, 1.0,
                                    Positive, "Dipole moment m2 of each fixed magnet")),
                         HandleAxis::Vertical),
                  handle(P("gap", "Gap", "m", Length, 0.03, Positive,
                           "Distance from the payload magnet to each fixed magnet at q = 0"),
                         HandleAxis::Horizontal)},
                 {{"arrangement", "Arrangement", {"attract", "repel"}, "attract"}},
                 ElementExtra::None, makeMagnets});

    c.push_back(
        {"zero_length_spring", "Zero-length spring",
         "LaCoste suspension: boom at angle θ held by a (near) zero-length spring",
         "U = ½ k (L − L0)²,  L = √(a² + b² − 2 a b sin(θ + β));  payload weight m g l sin θ",
         "The LaCoste suspension of long-period seismometers. Use a rotation coordinate: θ is the "
         "boom's angle above the horizontal and the payload sits at the distance payload.arm = l "
         "from the hinge, adding its weight m g l sin θ. The spring runs from a fixed anchor at "
         "the distance a from the hinge (the anchor radius; tilted by the angle β from the "
         "vertical towards the payload) to the point at the distance b along the boom (the attach "
         "radius). An ideal zero-length spring (L0 = 0) with β = 0 and k a b = m g l holds the "
         "boom in equilibrium at every angle (an infinite period); a small tilt β or a small free "
         "length L0 gives a long, finite period.",
         Role::Original,
         {logScale(P("stiffness", "Stiffness", "N/m", SpringRate, 1000, Positive, "Spring rate k")),
          opt(P("free_length", "Free length", "m", Length, 0.0, NonNegative,
                "Unloaded length L0 (0 = ideal zero-length spring)")),
          P("anchor_radius", "Anchor radius", "m", Length, 0.2, Positive,
            "Distance a of the spring's fixed point from the hinge"),
          opt(P("anchor_tilt", "Anchor tilt", "rad", Angle, 0.0, Any,
                "Angle β of the anchor from the vertical towards the payload")),
          P("attach_radius", "Attach radius", "m", Length, 0.2, Positive,
            "Distance b of the spring's attachment along the boom")},
         {}, ElementExtra::None, makeZeroLengthSpring});

    c.push_back({"polynomial", "Polynomial",
                 "Fitted characteristic F = k1 q + k2 q² + k3 q³ + k5 q⁵",
                 "U = ½ k1 q² + ⅓ k2 q³ + ¼ k3 q⁴ + ⅙ k5 q⁶    (F = k1 q + k2 q² + k3 q³ + k5 q⁵)",
                 "Any measured or fitted characteristic given by its force coefficients, in the "
                 "same convention as the Taylor coefficients k1, k2, k3 that the analysis reports "
                 "about the operating point. k1 < 0 with k3 > 0 is a bistable (snap-through) "
                 "element; k1 = 0 with k3 > 0 a pure quartic well, whose natural frequency falls "
                 "to zero with the amplitude.",
                 Role::Either,
                 // An omitted coefficient is 0 (the term is absent); a new element starts as
                 // a 1000 N/m spring so that it does something visible.
                 {newValue(opt(P("k1", "k1", "N/m", Coefficient, 0, Any, "Linear stiffness")),
                           1000),
                  opt(P("k2", "k2", "N/m²", Coefficient, 0, Any, "Quadratic force coefficient")),
                  opt(P("k3", "k3", "N/m³", Coefficient, 0, Any, "Cubic force coefficient")),
                  opt(P("k5", "k5", "N/m⁵", Coefficient, 0, Any, "Quintic force coefficient"))},
                 {}, ElementExtra::None, makePolynomial});

    c.push_back({"series", "Series chain",
                 "Two elements in series through a massless node (e.g. spring + negative "
                 "stiffness)",
                 "U(q) = U_a(s*) + U_b(q − s*),  where U_a′(s*) = U_b′(q − s*)",
                 "Two elements (the list elements, each an element of any other type) joined "
                 "through a massless internal node at s*, where their forces balance: for example "
                 "a spring in series with a negative-stiffness element. The chain's stiffness is "
                 "Ka Kb/(Ka + Kb). Where the internal node is itself unstable (Ka + Kb ≤ 0 there) "
                 "the equilibrium is reported unstable, with the reason.",
                 Role::Either, {}, {}, ElementExtra::Children, makeSeries});

    c.push_back({"expression", "Expression",
                 "User formula for the energy U(q) with named constants",
                 "U = your formula in q and named constants;  F and K by numerical "
                 "differentiation",
                 "energy is a formula for the potential in q and the named numeric constants of "
                 "constants, for example \"0.5*k*q^2 - c*q^4\" with the constants k = 1000 and c "
                 "= 2e5; ^ is a power and the usual functions (sin, cos, tan, exp, log, sqrt, "
                 "abs, …) are available. Force and stiffness are computed by finite differences, "
                 "so keep the formula smooth over the design range.",
                 Role::Either, {}, {},
                 ElementExtra::Expression, makeExpression});

    c.push_back({"force_table", "Force table",
                 "Measured force-deflection points, monotone cubic interpolation",
                 "F(q) = monotone cubic through the points,  U = ∫ F dq,  K = F′",
                 "points is a measured force–deflection curve as a list of [q, F] pairs with q "
                 "increasing (at least 3), or the name of a CSV file with the two columns q and "
                 "F, relative to the project file. The force is interpolated by a monotone cubic, "
                 "which never overshoots between the points; the element is defined only between "
                 "the first and the last q, so keep the design range inside the table.",
                 Role::Either,
                 {}, {}, ElementExtra::Table, makeForceTable});
    return c;
}

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

} // namespace

const char* boundText(Bound b) {
    switch (b) {
    case Bound::Positive:
        return "> 0";
    case Bound::NonNegative:
        return "≥ 0";
    case Bound::AtLeastOne:
        return "≥ 1";
    case Bound::Any:
        break;
    }
    return "any";
}

const char* roleText(Role r) {
    switch (r) {
    case Role::Original:
        return "original";
    case Role::Added:
        return "added";
    case Role::Either:
        break;
    }
    return "either";
}

const std::vector<ElementType>& elementCatalogue() {
    static const std::vector<ElementType> catalogue = buildCatalogue();
    return catalogue;
}

const ElementType* findElementType(std::string_view type) {
    for (const auto& t : elementCatalogue())
        if (t.type == type)
            return &t;
    return nullptr;
}

ElementData defaultElement(std::string_view type) {
    ElementData e;
    e.type = std::string(type);
    const ElementType* t = findElementType(type);
    if (!t)
        return e;
    for (const auto& p : t->params)
        e.numbers[p.key] = p.initialValue();
    for (const auto& c : t->choices)
        e.choices[c.key] = c.defaultValue;
    if (type == "linear_spring")
        e.balance.insert("preload");
    if (type == "series") {
        e.children.push_back(defaultElement("linear_spring"));
        e.children.back().balance.clear();
        e.children.back().numbers["preload"] = 0;
        ElementData ns = defaultElement("polynomial");
        ns.numbers["k1"] = -500;
        ns.numbers["k3"] = 1e7;
        e.children.push_back(ns);
    }
    if (type == "expression") {
        e.expression = "0.5*k*q^2";
        e.constants["k"] = 1000;
    }
    if (type == "force_table") {
        for (int i = -5; i <= 5; ++i) {
            const double q = 0.01 * i;
            e.points.push_back({q, 1000 * q + 2e6 * q * q * q});
        }
    }
    return e;
}

ElementData withDefaults(const ElementData& e) {
    ElementData out = e;
    if (const ElementType* t = findElementType(e.type)) {
        for (const auto& p : t->params)
            if (p.optional && !e.balance.count(p.key))
                out.numbers.try_emplace(p.key, p.defaultValue);
        for (const auto& c : t->choices)
            out.choices.try_emplace(c.key, c.defaultValue);
    }
    for (auto& c : out.children)
        c = withDefaults(c);
    return out;
}

void validateElementData(const ElementData& e, const std::string& path) {
    const ElementType* t = findElementType(e.type);
    if (!t)
        throw DesignError(path + ".type", "unknown element type \"" + e.type + "\"");
    if (!std::isfinite(e.center))
        throw DesignError(path + ".center", "must be a finite number");
    for (const auto& p : t->params) {
        const std::string ppath = path + "." + p.key;
        if (e.balance.count(p.key)) {
            if (!p.balanceAllowed)
                throw DesignError(ppath, "\"balance\" is not allowed here");
            continue;
        }
        auto it = e.numbers.find(p.key);
        if (it == e.numbers.end()) {
            if (p.optional)
                continue;
            throw DesignError(ppath, "missing parameter (" + p.label + ", " +
                                         (p.unit.empty() ? "no unit" : p.unit) + ")");
        }
        const double v = it->second;
        if (!std::isfinite(v))
            throw DesignError(ppath, "must be a finite number");
        if (p.integer && v != std::floor(v))
            throw DesignError(ppath, "must be a whole number, got " + fmt(v));
        switch (p.bound) {
        case Bound::Positive:
            if (!(v > 0))
                throw DesignError(ppath, "must be positive, got " + fmt(v));
            break;
        case Bound::NonNegative:
            if (!(v >= 0))
                throw DesignError(ppath, "must not be negative, got " + fmt(v));
            break;
        case Bound::AtLeastOne:
            if (!(v >= 1))
                throw DesignError(ppath, "must be at least 1, got " + fmt(v));
            break;
        case Bound::Any:
            break;
        }
    }
    for (const auto& c : t->choices) {
        auto it = e.choices.find(c.key);
        if (it == e.choices.end())
            continue; // default applies
        bool ok = false;
        std::string list;
        for (const auto& v : c.values) {
            ok = ok || v == it->second;
            list += (list.empty() ? "" : ", ") + v;
        }
        if (!ok)
            throw DesignError(path + "." + c.key,
                              "expected one of " + list + ", got \"" + it->second + "\"");
    }
    if (t->extra == ElementExtra::Children) {
        if (e.children.size() != 2)
            throw DesignError(path + ".elements",
                              "a series chain needs exactly two elements, got " +
                                  std::to_string(e.children.size()));
        for (std::size_t i = 0; i < e.children.size(); ++i)
            validateElementData(e.children[i], path + ".elements[" + std::to_string(i) + "]");
    }
}

ElementPtr makeElement(const ElementData& e, const ElementContext& ctx, const std::string& path) {
    validateElementData(e, path);
    if (!e.balance.empty())
        throw DesignError(path + "." + *e.balance.begin(),
                          "\"balance\" must be resolved before the element is built");
    return findElementType(e.type)->make(withDefaults(e), ctx, path);
}

} // namespace isolab
