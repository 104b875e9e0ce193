// The rows of the element catalogue (SPEC §1.1): the physical elements (springs, pendulums,
// magnets). Each row names only the fields that differ from their defaults, so that it reads
// as a line of the table.
#include "model/CatalogueRows.hpp"

#include "elements/Elements.hpp"

namespace isolab {

// GCC 12 warns (-Wmissing-field-initializers) about every field a designated initializer
// leaves out, even one with a default member initializer. Leaving the defaults out is what
// makes a row readable, so the warning is off for these tables only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

std::vector<ElementType> physicalElementTypes() {
    using enum Quantity;
    using enum Bound;
    using namespace elements;
    return {
        {
            .type = "linear_spring",
            .label = "Linear spring",
            .description = "Coil or torsion spring: U = ½kq² − Pq (convex, the usual original "
                           "system)",
            .formula = "U = ½ k q² − P q    (F = k q − P, K = k)",
            .details = "The usual original system: a coil spring on a translation coordinate, or "
                       "a torsion spring on a rotation coordinate (k in N·m/rad). The preload P "
                       "is the force the spring exerts on the payload along +q at q = 0; given as "
                       "\"balance\" it is solved so that the operating point is an equilibrium "
                       "under the payload's weight, which is what a seat or table spring adjusted "
                       "to its load does.",
            .role = Role::Original,
            .params = {
                {.key = "stiffness", .label = "Stiffness", .unit = "N/m", .quantity = Stiffness,
                 .defaultValue = 9128, .bound = NonNegative, .logScale = true,
                 .tooltip = "Spring rate k (N·m/rad for a rotation coordinate)"},
                {.key = "preload", .label = "Preload", .unit = "N", .quantity = Force,
                 .defaultValue = 0, .balanceAllowed = true, .optional = true,
                 .tooltip = "Force on the payload along +q at q = 0; \"balance\" solves it so the "
                            "operating point is an equilibrium"},
            },
            .make = makeLinearSpring,
        },
        {
            .type = "oblique_springs",
            .label = "Oblique springs",
            .description = "Pre-compressed springs perpendicular to q at q = 0 (Carrella QZS): "
                           "negative stiffness",
            .formula = "U = n · ½ k (√(q² + a²) − L0)²  (shifted so that U(0) = 0);  K(0) = n k "
                       "(1 − L0/a)",
            .details = "n identical springs of free length L0 that are perpendicular to q at q = "
                       "0, where each has the length a (the span). With a < L0 they are "
                       "compressed and push the payload away from q = 0: negative stiffness K(0) "
                       "= n k (1 − L0/a). Added to a vertical spring of stiffness kv, the "
                       "stiffness at q = 0 vanishes when n k (L0/a − 1) = kv: the three-spring "
                       "quasi-zero-stiffness isolator, which hardens at larger amplitudes.",
            .role = Role::Added,
            .params = {
                {.key = "count", .label = "Count", .quantity = Count,
                 .defaultValue = 2, .bound = AtLeastOne, .integer = true, .optional = true,
                 .tooltip = "Number of oblique springs"},
                {.key = "stiffness", .label = "Stiffness", .unit = "N/m", .quantity = SpringRate,
                 .defaultValue = 2000, .bound = Positive, .logScale = true,
                 .handle = HandleAxis::Vertical,
                 .tooltip = "Rate of each oblique spring"},
                {.key = "free_length", .label = "Free length", .unit = "m", .quantity = Length,
                 .defaultValue = 0.15, .bound = Positive,
                 .tooltip = "Unloaded length L0 of each spring"},
                {.key = "span", .label = "Span", .unit = "m", .quantity = Length,
                 .defaultValue = 0.0602, .bound = Positive, .handle = HandleAxis::Horizontal,
                 .tooltip = "Spring length at q = 0 (springs perpendicular to q); span < free "
                            "length gives negative stiffness"},
            },
            .make = makeObliqueSprings,
        },
        {
            .type = "pendulum",
            .label = "Pendulum",
            .description = "Payload hanging on a pendulum of length l (horizontal isolation)",
            .formula = "translation: U = m g (l − √(l² − q²)), inertia m l²/(l² − q²);  rotation: "
                       "U = m g l (1 − cos θ)",
            .details = "The payload hangs on a pendulum of length l: the original system for "
                       "horizontal isolation (use orientation horizontal, so that no weight term "
                       "is added along q; the pendulum carries the weight). On a translation "
                       "coordinate q is the horizontal displacement and the payload's inertia "
                       "grows as m l²/(l² − q²), so |q| must stay below l; on a rotation "
                       "coordinate q is the swing angle θ and payload.arm should be l. The linear "
                       "natural frequency √(g/l)/2π does not depend on the mass.",
            .role = Role::Original,
            .params = {
                {.key = "length", .label = "Length", .unit = "m", .quantity = Length,
                 .defaultValue = 1.0, .bound = Positive,
                 .tooltip = "Pendulum length l"},
            },
            .make = makePendulum,
        },
        {
            .type = "inverted_pendulum",
            .label = "Inverted pendulum",
            .description = "Mass on an inverted pendulum: concave potential −mp g (l − √(l² − q²))",
            .formula = "translation: U = −mp g (l − √(l² − q²)), inertia mp l²/(l² − q²);  "
                       "rotation: U = −mp g l (1 − cos θ), inertia mp l²",
            .details = "A mass mp balanced on top of a rod of length l that moves with the "
                       "payload: a concave potential with K(0) = −mp g/l, the classic added "
                       "system beside a pendulum. It adds its own inertia to the payload's. On a "
                       "translation coordinate |q| must stay below l.",
            .role = Role::Added,
            .params = {
                {.key = "mass", .label = "Mass", .unit = "kg", .quantity = Mass,
                 .defaultValue = 1.0, .bound = Positive, .logScale = true,
                 .handle = HandleAxis::Vertical,
                 .tooltip = "Mass mp on top of the inverted pendulum"},
                {.key = "length", .label = "Length", .unit = "m", .quantity = Length,
                 .defaultValue = 0.5, .bound = Positive, .handle = HandleAxis::Horizontal,
                 .tooltip = "Length l of the inverted pendulum"},
            },
            .make = makeInvertedPendulum,
        },
        {
            .type = "air_spring",
            .label = "Air spring",
            .description = "Polytropic gas spring with optional auxiliary volume: K(0) = n p0 "
                           "Ae²/V0",
            .formula = "up-force (p0 (V0/(V0 + Ae q))ⁿ − pa) Ae;  K(0) = n p0 Ae²/V0",
            .details = "A gas spring of effective area Ae whose volume V0 at q = 0 includes any "
                       "auxiliary tank; the gas follows p Vⁿ = constant (n = 1 isothermal, 1.4 "
                       "adiabatic air). A larger volume lowers the stiffness and so the natural "
                       "frequency. Given as \"balance\", the absolute pressure p0 is solved so "
                       "that the spring carries the payload. Defined while the volume V0 + Ae q "
                       "stays positive.",
            .role = Role::Original,
            .params = {
                {.key = "area", .label = "Effective area", .unit = "m²", .quantity = Area,
                 .defaultValue = 0.01, .bound = Positive,
                 .tooltip = "Effective area Ae"},
                {.key = "volume", .label = "Volume", .unit = "m³", .quantity = Volume,
                 .defaultValue = 0.005, .bound = Positive, .logScale = true,
                 .tooltip = "Gas volume V0 at q = 0, including any auxiliary tank"},
                {.key = "pressure", .label = "Pressure", .unit = "Pa", .quantity = Pressure,
                 .defaultValue = 3e5, .bound = Positive, .balanceAllowed = true, .optional = true,
                 .tooltip = "Absolute pressure p0 at q = 0; \"balance\" carries the load"},
                {.key = "ambient", .label = "Ambient pressure", .unit = "Pa",
                 .quantity = Pressure, .defaultValue = 101325, .bound = NonNegative,
                 .optional = true,
                 .tooltip = "Absolute ambient pressure pa"},
                {.key = "polytropic", .label = "Polytropic exponent", .unit = "",
                 .quantity = Dimensionless, .defaultValue = 1.4, .bound = Positive,
                 .optional = true,
                 .tooltip = "n = 1 isothermal, 1.4 adiabatic (air)"},
            },
            .make = makeAirSpring,
        },
        {
            .type = "euler_spring",
            .label = "Euler spring",
            .description = "Post-buckled pin-ended columns (exact elastica): a nearly constant "
                           "force",
            .formula = "exact elastica: P = 4 K(p)² EI/L²,  Δ/L = 2 − 2 E(p)/K(p),  Δ = Δ0 − q;  "
                       "dP/dΔ → P_cr/(2L) for small Δ",
            .details = "count pin-ended columns of length L and bending stiffness EI, "
                       "post-buckled by the end shortening Δ0 at q = 0, computed with the exact "
                       "elastica (K and E are the complete elliptic integrals of the first and "
                       "second kind of modulus p). Just past buckling each column pushes with "
                       "nearly the Euler load P_cr = π² EI/L² while its stiffness is only about "
                       "P_cr/(2L): a large load on a soft spring, for vertical isolation. Given "
                       "as \"balance\", the precompression Δ0 is solved so that the columns carry "
                       "the payload.",
            .role = Role::Either,
            .params = {
                {.key = "count", .label = "Count", .quantity = Count,
                 .defaultValue = 1, .bound = AtLeastOne, .integer = true, .optional = true,
                 .tooltip = "Number of columns"},
                {.key = "length", .label = "Length", .unit = "m", .quantity = Length,
                 .defaultValue = 0.1, .bound = Positive,
                 .tooltip = "Column length L"},
                {.key = "flexural_rigidity", .label = "Flexural rigidity", .unit = "N·m²",
                 .quantity = FlexuralRigidity, .defaultValue = 0.5, .bound = Positive,
                 .logScale = true,
                 .tooltip = "Bending stiffness EI of each column"},
                {.key = "precompression", .label = "Precompression", .unit = "m",
                 .quantity = Length, .defaultValue = 0.01, .bound = Positive,
                 .balanceAllowed = true, .optional = true,
                 .tooltip = "End shortening Δ0 at q = 0; \"balance\" carries the load"},
            },
            .make = makeEulerSpring,
        },
        {
            .type = "magnets",
            .label = "Magnets",
            .description = "Payload magnet between two fixed magnets (coaxial point dipoles)",
            .formula = "attract: U = −C (1/(g − q)³ + 1/(g + q)³),  repel: U = +C (1/(g − q)³ + "
                       "1/(g + q)³),  C = μ0 m1 m2/(2π)  (shifted so that U(0) = 0)",
            .details = "A payload magnet of dipole moment m1 midway between two fixed coaxial "
                       "magnets of moment m2, each at the distance g (the gap) at q = 0, treated "
                       "as point dipoles. Attracting magnets give negative stiffness K(0) = −24 "
                       "C/g⁵ (an added system), repelling ones positive stiffness. Defined for "
                       "|q| < g.",
            .role = Role::Added,
            .params = {
                {.key = "moment_payload", .label = "Payload moment", .unit = "A·m²",
                 .quantity = MagneticMoment, .defaultValue = 1.0, .bound = Positive,
                 .logScale = true,
                 .tooltip = "Dipole moment m1 of the payload magnet"},
                {.key = "moment_fixed", .label = "Fixed moment", .unit = "A·m²",
                 .quantity = MagneticMoment, .defaultValue = 1.0, .bound = Positive,
                 .logScale = true, .handle = HandleAxis::Vertical,
                 .tooltip = "Dipole moment m2 of each fixed magnet"},
                {.key = "gap", .label = "Gap", .unit = "m", .quantity = Length,
                 .defaultValue = 0.03, .bound = Positive, .handle = HandleAxis::Horizontal,
                 .tooltip = "Distance from the payload magnet to each fixed magnet at q = 0"},
            },
            .choices = {
                {.key = "arrangement", .label = "Arrangement", .values = {"attract", "repel"},
                 .defaultValue = "attract"},
            },
            .make = makeMagnets,
        },
        {
            .type = "zero_length_spring",
            .label = "Zero-length spring",
            .description = "LaCoste suspension: boom at angle θ held by a (near) zero-length "
                           "spring",
            .formula = "U = ½ k (L − L0)²,  L = √(a² + b² − 2 a b sin(θ + β));  payload weight m "
                       "g l sin θ",
            .details = "The LaCoste suspension of long-period seismometers. Use a rotation "
                       "coordinate: θ is the boom's angle above the horizontal and the payload "
                       "sits at the distance payload.arm = l from the hinge, adding its weight m "
                       "g l sin θ. The spring runs from a fixed anchor at the distance a from the "
                       "hinge (the anchor radius; tilted by the angle β from the vertical towards "
                       "the payload) to the point at the distance b along the boom (the attach "
                       "radius). An ideal zero-length spring (L0 = 0) with β = 0 and k a b = m g "
                       "l holds the boom in equilibrium at every angle (an infinite period); a "
                       "small tilt β or a small free length L0 gives a long, finite period.",
            .role = Role::Original,
            .params = {
                {.key = "stiffness", .label = "Stiffness", .unit = "N/m", .quantity = SpringRate,
                 .defaultValue = 1000, .bound = Positive, .logScale = true,
                 .tooltip = "Spring rate k"},
                {.key = "free_length", .label = "Free length", .unit = "m", .quantity = Length,
                 .defaultValue = 0.0, .bound = NonNegative, .optional = true,
                 .tooltip = "Unloaded length L0 (0 = ideal zero-length spring)"},
                {.key = "anchor_radius", .label = "Anchor radius", .unit = "m",
                 .quantity = Length, .defaultValue = 0.2, .bound = Positive,
                 .tooltip = "Distance a of the spring's fixed point from the hinge"},
                {.key = "anchor_tilt", .label = "Anchor tilt", .unit = "rad", .quantity = Angle,
                 .defaultValue = 0.0, .optional = true,
                 .tooltip = "Angle β of the anchor from the vertical towards the payload"},
                {.key = "attach_radius", .label = "Attach radius", .unit = "m",
                 .quantity = Length, .defaultValue = 0.2, .bound = Positive,
                 .tooltip = "Distance b of the spring's attachment along the boom"},
            },
            .make = makeZeroLengthSpring,
        },
    };
}

#pragma GCC diagnostic pop

} // namespace isolab
