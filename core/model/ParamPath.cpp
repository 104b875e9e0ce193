#include "model/ParamPath.hpp"

#include "model/Catalogue.hpp"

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
    const std::string& a = segs[0].name;
    const std::string b = segs.size() > 1 ? segs[1].name : "";
    if (segs.size() == 1) {
        if (a == "gravity")
            return &d.gravity;
        if (a == "operating_point")
            return &d.operatingPoint;
        if (a == "range" && segs[0].index >= 0 && segs[0].index < 2)
            return &d.range[static_cast<std::size_t>(segs[0].index)];
    } else if (segs.size() == 2) {
        if (a == "payload" && b == "mass")
            return &d.payload.mass;
        if (a == "payload" && b == "arm")
            return &d.payload.arm;
        if (a == "damping" && b == "viscous")
            return &d.viscousDamping;
        if (a == "excitation" && b == "amplitude")
            return &d.excitation.amplitude;
        if (a == "excitation" && b == "force")
            return &d.excitation.force;
        if (a == "excitation" && b == "f_min")
            return &d.excitation.fMin;
        if (a == "excitation" && b == "f_max")
            return &d.excitation.fMax;
        if (a == "added_recenter" && b == "step")
            return &d.recenter.step;
    }
    throw DesignError(path, "not a numeric parameter of the design");
}

} // namespace

double getParameter(const Design& d, const std::string& path) {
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
    ElementData* owner = nullptr;
    std::string key;
    double* v = locate(d, path, &owner, &key);
    *v = value;
    if (owner)
        owner->balance.erase(key);
}

void setBalance(Design& d, const std::string& path) {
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
    Design copy = d;
    ElementData* owner = nullptr;
    std::string key;
    locate(copy, path, &owner, &key);
    return owner && owner->balance.count(key) > 0;
}

std::vector<std::string> parameterPaths(const Design& d) {
    std::vector<std::string> out{"payload.mass", "damping.viscous", "gravity"};
    if (d.payload.coordinate == Coordinate::Rotation)
        out.push_back("payload.arm");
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
    Design copy = d;
    ElementData* owner = nullptr;
    std::string key;
    locate(copy, path, &owner, &key); // validates the path
    ParameterDescription out;
    const auto segs = parse(path);
    std::size_t pos = 0;
    if (const ElementData* e = elementAt(copy, segs, pos, path)) {
        const ElementType* t = findElementType(e->type);
        out.element = !e->name.empty() ? e->name : t ? t->label : e->type;
        if (owner) {
            const ParamSpec* spec = t->param(key);
            out.label = spec->label;
            out.quantity = spec->quantity;
        } else if (segs[pos].name == "center") {
            out.label = "Centre";
            out.quantity = Quantity::Length;
            out.inQUnits = true;
        } else {
            out.label = "Constant " + segs.back().name;
        }
        return out;
    }
    struct Known {
        const char* path;
        const char* label;
        Quantity quantity;
        bool inQ;
    };
    static const Known known[] = {
        {"gravity", "Gravity", Quantity::Dimensionless, false},
        {"operating_point", "Operating point", Quantity::Length, true},
        {"range[0]", "Range start", Quantity::Length, true},
        {"range[1]", "Range end", Quantity::Length, true},
        {"payload.mass", "Payload mass", Quantity::Mass, false},
        {"payload.arm", "Payload arm", Quantity::Length, false},
        {"damping.viscous", "Damping", Quantity::Dimensionless, false},
        {"excitation.amplitude", "Excitation amplitude", Quantity::Length, true},
        {"excitation.f_min", "Lowest frequency", Quantity::Dimensionless, false},
        {"excitation.f_max", "Highest frequency", Quantity::Dimensionless, false},
        {"added_recenter.step", "Ratchet step", Quantity::Length, true},
    };
    for (const Known& k : known)
        if (path == k.path) {
            out.label = k.label;
            out.quantity = k.quantity;
            out.inQUnits = k.inQ;
            return out;
        }
    out.label = path;
    return out;
}

} // namespace isolab
