#pragma once
// What the window says about a design's parameters and problems, in the words and display units
// a person reads (element names, parameter labels, mm), never raw SI from the core.
#include "model/Design.hpp"

#include <QString>

namespace isolab::DesignText {

/// "seat spring: Stiffness", "Oblique springs: Span", "Payload mass"; the path itself when it
/// names nothing.
QString parameterTitle(const Design& d, const QString& path);

/// A core DesignError text ("added[0].gap: the design range [-0.06, 0.06] reaches …") for the
/// screen: the parameter named by its title with the JSON path kept, SI numbers in display units
/// ("Magnets: Gap (added[0].gap): the design range [-60.00 mm, 60.00 mm] reaches …").
QString displayError(const QString& what, const Design& d);

} // namespace isolab::DesignText
