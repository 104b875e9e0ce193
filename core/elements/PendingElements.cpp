// Temporary: replaced by the real implementations (euler_spring, series, expression,
// force_table) in their own files.
#include "elements/Elements.hpp"

namespace isolab::elements {
ElementPtr makeEulerSpring(const ElementData&, const ElementContext&, const std::string& path) {
    throw DesignError(path + ".type", "euler_spring is not built yet");
}
ElementPtr makeSeries(const ElementData&, const ElementContext&, const std::string& path) {
    throw DesignError(path + ".type", "series is not built yet");
}
ElementPtr makeExpression(const ElementData&, const ElementContext&, const std::string& path) {
    throw DesignError(path + ".type", "expression is not built yet");
}
ElementPtr makeForceTable(const ElementData&, const ElementContext&, const std::string& path) {
    throw DesignError(path + ".type", "force_table is not built yet");
}
} // namespace isolab::elements
