#include "model/ParamPath.hpp"

#include "model/Catalogue.hpp"
#include "model/DesignFields.hpp"

#include <charconv>
#include <cmath>

namespace isolab {
namespace {

// A parsed path: a chain of "name" or "name[index]" segments.
struct Segment {
    std::string name;
    int index = -1;
};

std::vector<Segment> parse(const std::string& path) {
    std::vector<Segment> out;
    std::size_t i = 0;
    while (i < path.size()) {
        Segment s;
        std::size_t j = i;
        while (j < path.size() && path[j] != '.' && path[j] != '[')
            ++j;
        s.name = path.substr(i, j - i);
        if (s.name.empty())
            throw DesignError(path, "not a parameter path");
        if (j < path.size() && path[j] == '[') {
            const std::size_t close = path.find(']', j);
            if (close == std::string::npos)
                throw DesignError(path, "unbalanced '[' in parameter path");
            int v = -1;
            auto r = std::from_chars(path.data() + j + 1, path.data() + close, v);
            if (r.ec != std::errc() || r.ptr != path.data() + close || v < 0)
                throw DesignError(path, "bad index in parameter path");
            s.index = v;
            j = close + 1;
        }
        out.push_back(s);
        if (j < path.size()) {
            if (path[j] != '.')
                throw DesignError(path, "not a parameter path");
            ++j;
        }
        i = j;
    }
    return out;
}

ElementData* elementAt(Design& d, const std::vector<Segment>& segs, std::size_t& pos,
                       const std::string& path) {
    const Segment& s = segs[pos];
    std::vector<ElementData>* list = nullptr;
    if (s.name == "original")
        list = &d.original;
    else if (s.name == "added")
        list = &d.added;
    else
        return nullptr;
    if (s.index < 0 || s.index >= static_cast<int>(list->size()))
        throw DesignError(path, "no element " + s.name + "[" + std::to_string(s.index) + "]");
    ElementData* e = &(*list)[static_cast<std::size_t>(s.index)];
    ++pos;
    while (pos < segs.size() && segs[pos].name == "elements") {
        const int k = segs[pos].index;
        if (k < 0 || k >= static_cast<int>(e->children.size()))
            throw DesignError(path, "no such series element");
        e = &e->children[static_cast<std::size_t>(k)];
        ++pos;
    }
    return e;
}

double* locate(Design& d, const std::string& path, ElementData** owner, std::string* key) {
    const auto segs = parse(path);
    if (segs.empty())
        throw DesignError(path, "empty parameter path");
    std::size_t pos = 0;
    if (ElementData* e = elementAt(d, segs, pos, path)) {
        if (pos + 1 == segs.size() && segs[pos].index < 0) {
            const std::string& k = segs[pos].name;
            if (k == "center")
                return &e->center;
            const ElementType* t = findElementType(e->type);
            if (!t || !t->param(k))
                throw DesignError(path, "element type \"" + e->type + "\" has no parameter \"" +
                                            k + "\"");
            if (owner)
                *owner = e;
            if (key)
                *key = k;
            return &e->numbers[k]; // created for optional parameters
        }
        if (pos + 2 == segs.size() && segs[pos].name == "constants") {
            auto it = e->constants.find(segs[pos + 1].name);
            if (it == e->constants.end())
                throw DesignError(path, "no constant \"" + segs[pos + 1].name + "\"");
            return &it->second;
        }
        throw DesignError(path, "not a numeric parameter");
    }
    throw DesignError(path, "not a numeric parameter of the design");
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
    // `copy` gained the key if it was missing: then the table default is the value.
    const auto segs = parse(path);
    std::size_t pos = 0;
    Design probe = d;
    const ElementData* original = elementAt(probe, segs, pos, path);
    if (original && !original->numbers.count(key))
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
        return out;
    }
    Design copy = d;
    ElementData* owner = nullptr;
    std::string key;
    locate(copy, path, &owner, &key); // validates the path
    const auto segs = parse(path);
    auto nameOf = [](const ElementData& x) {
        const ElementType* xt = findElementType(x.type);
        return !x.name.empty() ? x.name : xt ? xt->label : x.type;
    };
    const auto& list = segs[0].name == "original" ? copy.original : copy.added;
    const ElementData* e = &list[static_cast<std::size_t>(segs[0].index)];
    out.element = nameOf(*e);
    std::size_t pos = 1;
    for (; pos < segs.size() && segs[pos].name == "elements"; ++pos) { // series children
        e = &e->children[static_cast<std::size_t>(segs[pos].index)];
        out.element += " › " + nameOf(*e);
    }
    const ElementType* t = findElementType(e->type);
    if (owner) {
        const ParamSpec* spec = t->param(key);
        out.label = spec->label;
        out.quantity = spec->quantity;
        if (spec->quantity == Quantity::Coefficient)
            out.unit = spec->unit;
    } else if (segs[pos].name == "center") {
        out.label = "Centre";
        out.quantity = Quantity::Length;
        out.inQUnits = true;
    } else {
        out.label = "Constant " + segs.back().name;
    }
    return out;
}

} // namespace isolab
