#include "model/BalanceFix.hpp"

#include "model/Catalogue.hpp"

namespace isolab {

void fixBalance(ElementData& e, const ElementData* solved) {
    const ElementType* t = findElementType(e.type);
    for (const auto& key : e.balance) {
        double v = 0.0;
        if (solved && solved->type == e.type && solved->balance.count(key) == 0 &&
            solved->numbers.count(key))
            v = solved->numbers.at(key);
        else if (const ParamSpec* p = t ? t->param(key) : nullptr)
            v = p->defaultValue;
        e.numbers[key] = v;
    }
    e.balance.clear();
    for (std::size_t k = 0; k < e.children.size(); ++k)
        fixBalance(e.children[k],
                   solved && k < solved->children.size() ? &solved->children[k] : nullptr);
}

} // namespace isolab
