#include "elements/ParamValues.hpp"

#include <stdexcept>

namespace isolab::elements {
namespace {

const ElementType& typeOf(const ElementData& e) {
    const ElementType* t = findElementType(e.type);
    if (!t)
        throw std::logic_error("no element type \"" + e.type + "\" in the catalogue");
    return *t;
}

[[noreturn]] void fail(const ElementType& t, std::string_view key, const char* what) {
    throw std::logic_error("element type \"" + t.type + "\": " + what + " \"" +
                           std::string(key) + "\"");
}

} // namespace

ParamValues::ParamValues(const ElementData& e) : m_data(e), m_type(typeOf(e)) {}

double ParamValues::operator[](std::string_view key) const {
    if (!m_type.param(key))
        fail(m_type, key, "the catalogue has no parameter");
    const auto it = m_data.numbers.find(std::string(key));
    if (it == m_data.numbers.end())
        fail(m_type, key, "no value (not filled from the catalogue) for");
    return it->second;
}

int ParamValues::integer(std::string_view key) const {
    const ParamSpec* p = m_type.param(key);
    if (p && !p->integer)
        fail(m_type, key, "not a whole-number parameter:");
    return static_cast<int>((*this)[key]);
}

const std::string& ParamValues::choice(std::string_view key) const {
    if (!m_type.choice(key))
        fail(m_type, key, "the catalogue has no choice");
    const auto it = m_data.choices.find(std::string(key));
    if (it == m_data.choices.end())
        fail(m_type, key, "no value (not filled from the catalogue) for choice");
    return it->second;
}

} // namespace isolab::elements
