#include "model/ParamPath.hpp"

#include "model/Catalogue.hpp"
#include "model/DesignFields.hpp"
#include "model/ElementPath.hpp"

#include <cmath>

namespace isolab {
namespace {

// The element a parameter path starts with and what follows it ("stiffness", "center",
// "constants.k"); errors name the whole path.
struct Located {
    ElementData* element = nullptr;
    std::string rest;
};
Located elementOf(Design& d, const std::string& path) {
    if (path.empty())
        throw DesignError(path, "empty parameter path");
    const auto parts = splitElementPath(path);
    if (!parts)
        throw DesignError(path, "not a numeric parameter of the design");
    try {
        return {&elementAt(d, parts->element.path()), parts->rest};
    } catch (const DesignError& e) {
        throw DesignError(path, e.message());
    }
}

double* locate(Design& d, const std::string& path, ElementData** owner, std::string* key) {
    const Located at = elementOf(d, path);
    ElementData* e = at.element;
    const std::string& k = at.rest;
    if (k == "center")
        return &e->center;
    if (k.rfind("constants.", 0) == 0) {
        auto it = e->constants.find(k.substr(10));
        if (it == e->constants.end())
            throw DesignError(path, "no constant \"" + k.substr(10) + "\"");
        return &it->second;
    }
    if (k.empty() || k.find_first_of(".[") != std::string::npos)
        throw DesignError(path, "not a numeric parameter");
    const ElementType* t = findElementType(e->type);
    if (!t || !t->param(k))
        throw DesignError(path, "element type \"" + e->type + "\" has no parameter \"" + k + "\"");
    if (owner)
        *owner = e;
    if (key)
        *key = k;
    return &e->numbers[k]; // created for optional parameters
}

// A numeric design-level field ("payload.mass"), or nullptr (an element path, or nothing).
const DesignField* designNumber(const Design& d, const std::string& path) {
    const DesignField* f = findDesignField(path);
    if (!f || f->kind != FieldKind::Number)
        return nullptr;
    if (!f->existsIn(d))
        throw DesignError(path, "is not part of this design");
    return f;
}

} // namespace

double getParameter(const Design& d, const std::string& path) {
    if (const DesignField* f = designNumber(d, path))
        return f->get(d);
    Design copy = d; // locate() creates the slot of an optional parameter that is not written
    ElementData* owner = nullptr;
    std::string key;
    double* v = locate(copy, path, &owner, &key);
    if (!owner)
        return *v;
    if (owner->balance.count(key))
        throw DesignError(path, "is \"balance\": its value is solved when the design is built");
    // `copy` gained the key if it was missing: then the table default is the value. (locate
    // has validated the path: the element is there in `d` too.)
    if (!findElement(d, splitElementPath(path)->element)->numbers.count(key))
        return findElementType(owner->type)->param(key)->defaultValue;
    return *v;
}

void setParameter(Design& d, const std::string& path, double value) {
    if (const DesignField* f = designNumber(d, path)) {
        f->set(d, value);
        return;
    }
    ElementData* owner = nullptr;
    std::string key;
    double* v = locate(d, path, &owner, &key);
    *v = value;
    if (owner)
        owner->balance.erase(key);
}

void setBalance(Design& d, const std::string& path) {
    if (designNumber(d, path))
        throw DesignError(path, "only element parameters can be \"balance\"");
    ElementData* owner = nullptr;
    std::string key;
    locate(d, path, &owner, &key);
    if (!owner)
        throw DesignError(path, "only element parameters can be \"balance\"");
    const ParamSpec* spec = findElementType(owner->type)->param(key);
    if (!spec || !spec->balanceAllowed)
        throw DesignError(path, "\"balance\" is not allowed here");
    owner->numbers.erase(key);
    owner->balance.insert(key);
}

bool isBalanced(const Design& d, const std::string& path) {
    if (designNumber(d, path))
        return false;
    Design copy = d;
    ElementData* owner = nullptr;
    std::string key;
    locate(copy, path, &owner, &key);
    return owner && owner->balance.count(key) > 0;
}

std::vector<std::string> parameterPaths(const Design& d) {
    std::vector<std::string> out;
    for (const DesignField& f : designFields())
        if (f.sweep && f.appliesTo(d))
            out.push_back(f.path);
    auto addElement = [&](auto&& self, const ElementData& e, const std::string& p) -> void {
        const ElementType* t = findElementType(e.type);
        if (!t)
            return;
        for (const auto& spec : t->params)
            out.push_back(p + "." + spec.key);
        for (const auto& [name, value] : e.constants)
            out.push_back(p + ".constants." + name);
        for (std::size_t i = 0; i < e.children.size(); ++i)
            self(self, e.children[i], p + ".elements[" + std::to_string(i) + "]");
        out.push_back(p + ".center");
    };
    for (std::size_t i = 0; i < d.original.size(); ++i)
        addElement(addElement, d.original[i], "original[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < d.added.size(); ++i)
        addElement(addElement, d.added[i], "added[" + std::to_string(i) + "]");
    return out;
}

ParameterDescription describeParameter(const Design& d, const std::string& path) {
    ParameterDescription out;
    if (const DesignField* f = designNumber(d, path)) {
        out.label = f->label;
        out.quantity = f->quantity;
        out.inQUnits = f->inQUnits;
        out.unit = f->unitFor(d.payload.coordinate);
        out.wholeNumber = f->kind == FieldKind::Integer;
        return out;
    }
    Design copy = d;
    ElementData* owner = nullptr;
    std::string key;
    locate(copy, path, &owner, &key); // validates the path
    auto nameOf = [](const ElementData& x) {
        const ElementType* xt = findElementType(x.type);
        return !x.name.empty() ? x.name : xt ? xt->label : x.type;
    };
    // "series › linear spring": the element and, for a series child, its parents.
    const auto parts = splitElementPath(path);
    ElementAddress a{parts->element.added, parts->element.index, {}};
    const ElementData* e = findElement(copy, a);
    out.element = nameOf(*e);
    for (std::size_t k : parts->element.children) {
        a = a.child(k);
        e = findElement(copy, a);
        out.element += " › " + nameOf(*e);
    }
    const ElementType* t = findElementType(e->type);
    if (owner) {
        const ParamSpec* spec = t->param(key);
        out.label = spec->label;
        out.quantity = spec->quantity;
        out.wholeNumber = spec->integer;
        if (spec->quantity == Quantity::Coefficient)
            out.unit = spec->unit;
    } else if (parts->rest == "center") {
        out.label = "Centre";
        out.quantity = Quantity::Length;
        out.inQUnits = true;
    } else {
        out.label = "Constant " + parts->rest.substr(10); // "constants.k"
    }
    return out;
}

std::vector<std::string> continuousParameterPaths(const Design& d) {
    std::vector<std::string> out;
    for (auto& p : parameterPaths(d))
        if (!describeParameter(d, p).wholeNumber)
            out.push_back(std::move(p));
    return out;
}

} // namespace isolab
