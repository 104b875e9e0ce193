#pragma once
/// @file ParamValues.hpp
/// An element's parameters as its factory reads them: through the catalogue table, never with
/// a fallback of its own, so the physics uses exactly the values the panel and report show.

#include "model/Catalogue.hpp"

#include <string>
#include <string_view>

namespace isolab::elements {

/// Read access to one element's numbers and choices, checked against its type's table.
/// A key the table does not have, or a value that is missing (makeElement fills the omitted
/// optional ones from the table before the factory runs), is a programming error: it throws
/// std::logic_error naming the type and key instead of reading a silent 0.
class ParamValues {
public:
    /// `e` must be of a catalogue type (std::logic_error otherwise).
    explicit ParamValues(const ElementData& e);

    /// The numeric parameter `key`.
    double operator[](std::string_view key) const;
    /// The whole-number parameter `key` (a count).
    int integer(std::string_view key) const;
    /// The enumerated parameter `key`, e.g. magnets' "arrangement".
    const std::string& choice(std::string_view key) const;

private:
    const ElementData& m_data;
    const ElementType& m_type;
};

} // namespace isolab::elements
