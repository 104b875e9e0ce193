#include "model/Catalogue.hpp"
#include "numerics/Format.hpp"

#include "model/CatalogueRows.hpp"

#include <cmath>
#include <sstream>

namespace isolab {

const ParamSpec* ElementType::param(std::string_view key) const {
    for (const auto& p : params)
        if (p.key == key)
            return &p;
    return nullptr;
}

const ChoiceSpec* ElementType::choice(std::string_view key) const {
    for (const auto& c : choices)
        if (c.key == key)
            return &c;
    return nullptr;
}

namespace {

std::string fmt(double v) { return formatNumber(v, 12); }

} // namespace

const char* boundText(Bound b) {
    switch (b) {
    case Bound::Positive:
        return "> 0";
    case Bound::NonNegative:
        return "≥ 0";
    case Bound::AtLeastOne:
        return "≥ 1";
    case Bound::Any:
        break;
    }
    return "any";
}

const char* roleText(Role r) {
    switch (r) {
    case Role::Original:
        return "original";
    case Role::Added:
        return "added";
    case Role::Either:
        break;
    }
    return "either";
}

const std::vector<ElementType>& elementCatalogue() {
    static const std::vector<ElementType> catalogue = [] {
        std::vector<ElementType> c = physicalElementTypes();
        for (ElementType& t : characteristicElementTypes())
            c.push_back(std::move(t));
        return c;
    }();
    return catalogue;
}

const ElementType* findElementType(std::string_view type) {
    for (const auto& t : elementCatalogue())
        if (t.type == type)
            return &t;
    return nullptr;
}

ElementData defaultElement(std::string_view type) {
    ElementData e;
    e.type = std::string(type);
    const ElementType* t = findElementType(type);
    if (!t)
        return e;
    for (const auto& p : t->params)
        e.numbers[p.key] = p.initialValue();
    for (const auto& c : t->choices)
        e.choices[c.key] = c.defaultValue;
    if (type == "linear_spring") { // the preload is solved; a number beside it is not saved
        e.balance.insert("preload");
        e.numbers.erase("preload");
    }
    if (type == "series") {
        e.children.push_back(defaultElement("linear_spring"));
        e.children.back().balance.clear();
        e.children.back().numbers["preload"] = 0;
        ElementData ns = defaultElement("polynomial");
        ns.numbers["k1"] = -500;
        ns.numbers["k3"] = 1e7;
        e.children.push_back(ns);
    }
    if (type == "expression") {
        e.expression = "0.5*k*q^2";
        e.constants["k"] = 1000;
    }
    if (type == "force_table") {
        for (int i = -5; i <= 5; ++i) {
            const double q = 0.01 * i;
            e.points.push_back({q, 1000 * q + 2e6 * q * q * q});
        }
    }
    return e;
}

ElementData withDefaults(const ElementData& e) {
    ElementData out = e;
    if (const ElementType* t = findElementType(e.type)) {
        for (const auto& p : t->params)
            if (p.optional && !e.balance.count(p.key))
                out.numbers.try_emplace(p.key, p.defaultValue);
        for (const auto& c : t->choices)
            out.choices.try_emplace(c.key, c.defaultValue);
    }
    for (auto& c : out.children)
        c = withDefaults(c);
    return out;
}

void validateElementData(const ElementData& e, const std::string& path) {
    const ElementType* t = findElementType(e.type);
    if (!t)
        throw DesignError(path + ".type", "unknown element type \"" + e.type + "\"");
    if (!std::isfinite(e.center))
        throw DesignError(path + ".center", "must be a finite number");
    for (const auto& p : t->params) {
        const std::string ppath = path + "." + p.key;
        if (e.balance.count(p.key)) {
            if (!p.balanceAllowed)
                throw DesignError(ppath, "\"balance\" is not allowed here");
            continue;
        }
        auto it = e.numbers.find(p.key);
        if (it == e.numbers.end()) {
            if (p.optional)
                continue;
            throw DesignError(ppath, "missing parameter (" + p.label + ", " +
                                         (p.unit.empty() ? "no unit" : p.unit) + ")");
        }
        const double v = it->second;
        if (!std::isfinite(v))
            throw DesignError(ppath, "must be a finite number");
        if (p.integer && v != std::floor(v))
            throw DesignError(ppath, "must be a whole number, got " + fmt(v));
        switch (p.bound) {
        case Bound::Positive:
            if (!(v > 0))
                throw DesignError(ppath, "must be positive, got " + fmt(v));
            break;
        case Bound::NonNegative:
            if (!(v >= 0))
                throw DesignError(ppath, "must not be negative, got " + fmt(v));
            break;
        case Bound::AtLeastOne:
            if (!(v >= 1))
                throw DesignError(ppath, "must be at least 1, got " + fmt(v));
            break;
        case Bound::Any:
            break;
        }
    }
    for (const auto& c : t->choices) {
        auto it = e.choices.find(c.key);
        if (it == e.choices.end())
            continue; // default applies
        bool ok = false;
        std::string list;
        for (const auto& v : c.values) {
            ok = ok || v == it->second;
            list += (list.empty() ? "" : ", ") + v;
        }
        if (!ok)
            throw DesignError(path + "." + c.key,
                              "expected one of " + list + ", got \"" + it->second + "\"");
    }
    if (t->extra == ElementExtra::Children) {
        if (e.children.size() != 2)
            throw DesignError(path + ".elements",
                              "a series chain needs exactly two elements, got " +
                                  std::to_string(e.children.size()));
        for (std::size_t i = 0; i < e.children.size(); ++i)
            validateElementData(e.children[i], path + ".elements[" + std::to_string(i) + "]");
    }
}

ElementPtr makeElement(const ElementData& e, const ElementContext& ctx, const std::string& path) {
    validateElementData(e, path);
    if (!e.balance.empty())
        throw DesignError(path + "." + *e.balance.begin(),
                          "\"balance\" must be resolved before the element is built");
    return findElementType(e.type)->make(withDefaults(e), ctx, path);
}

} // namespace isolab
