// The rows of the element catalogue (SPEC §1.1): the characteristics a user describes
// (polynomial, series, expression, force table). Each row names only the fields that differ
// from their defaults, so that it reads as a line of the table.
#include "model/CatalogueRows.hpp"

#include "elements/Elements.hpp"

namespace isolab {

// GCC 12 warns (-Wmissing-field-initializers) about every field a designated initializer
// leaves out, even one with a default member initializer. Leaving the defaults out is what
// makes a row readable, so the warning is off for these tables only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

std::vector<ElementType> characteristicElementTypes() {
    using enum Quantity;
    using enum Bound;
    using namespace elements;
    return {
        {
            .type = "polynomial",
            .label = "Polynomial",
            .description = "Fitted characteristic F = k1 q + k2 q² + k3 q³ + k5 q⁵",
            .formula = "U = ½ k1 q² + ⅓ k2 q³ + ¼ k3 q⁴ + ⅙ k5 q⁶    (F = k1 q + k2 q² + k3 q³ + "
                       "k5 q⁵)",
            .details = "Any measured or fitted characteristic given by its force coefficients, in "
                       "the same convention as the Taylor coefficients k1, k2, k3 that the "
                       "analysis reports about the operating point. k1 < 0 with k3 > 0 is a "
                       "bistable (snap-through) element; k1 = 0 with k3 > 0 a pure quartic well, "
                       "whose natural frequency falls to zero with the amplitude.",
            .role = Role::Either,
            .params = {
                // An omitted coefficient is 0 (the term is absent); a new element starts as a
                // 1000 N/m spring so that it does something visible.
                {.key = "k1", .label = "k1", .unit = "N/m", .quantity = Coefficient,
                 .defaultValue = 0, .newValue = 1000, .optional = true,
                 .tooltip = "Linear stiffness"},
                {.key = "k2", .label = "k2", .unit = "N/m²", .quantity = Coefficient,
                 .defaultValue = 0, .optional = true,
                 .tooltip = "Quadratic force coefficient"},
                {.key = "k3", .label = "k3", .unit = "N/m³", .quantity = Coefficient,
                 .defaultValue = 0, .optional = true,
                 .tooltip = "Cubic force coefficient"},
                {.key = "k5", .label = "k5", .unit = "N/m⁵", .quantity = Coefficient,
                 .defaultValue = 0, .optional = true,
                 .tooltip = "Quintic force coefficient"},
            },
            .make = makePolynomial,
        },
        {
            .type = "series",
            .label = "Series chain",
            .description = "Two elements in series through a massless node (e.g. spring + "
                           "negative stiffness)",
            .formula = "U(q) = U_a(s*) + U_b(q − s*),  where U_a′(s*) = U_b′(q − s*)",
            .details = "Two elements (the list elements, each an element of any other type) "
                       "joined through a massless internal node at s*, where their forces "
                       "balance: for example a spring in series with a negative-stiffness "
                       "element. The chain's stiffness is Ka Kb/(Ka + Kb). Where the internal "
                       "node is itself unstable (Ka + Kb ≤ 0 there) the equilibrium is reported "
                       "unstable, with the reason.",
            .role = Role::Either,
            .extra = ElementExtra::Children,
            .make = makeSeries,
        },
        {
            .type = "expression",
            .label = "Expression",
            .description = "User formula for the energy U(q) with named constants",
            .formula = "U = your formula in q and named constants;  F and K by numerical "
                       "differentiation",
            .details = "energy is a formula for the potential in q and the named numeric "
                       "constants of constants, for example \"0.5*k*q^2 - c*q^4\" with the "
                       "constants k = 1000 and c = 2e5; ^ is a power and the usual functions "
                       "(sin, cos, tan, exp, log, sqrt, abs, …) are available. Force and "
                       "stiffness are computed by finite differences, so keep the formula smooth "
                       "over the design range.",
            .role = Role::Either,
            .extra = ElementExtra::Expression,
            .make = makeExpression,
        },
        {
            .type = "force_table",
            .label = "Force table",
            .description = "Measured force-deflection points, monotone cubic interpolation",
            .formula = "F(q) = monotone cubic through the points,  U = ∫ F dq,  K = F′",
            .details = "points is a measured force–deflection curve as a list of [q, F] pairs "
                       "with q increasing (at least 3), or the name of a CSV file with the two "
                       "columns q and F, relative to the project file. The force is interpolated "
                       "by a monotone cubic, which never overshoots between the points; the "
                       "element is defined only between the first and the last q, so keep the "
                       "design range inside the table.",
            .role = Role::Either,
            .extra = ElementExtra::Table,
            .make = makeForceTable,
        },
    };
}

#pragma GCC diagnostic pop

} // namespace isolab
