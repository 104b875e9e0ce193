#include "model/ElementPath.hpp"

#include <charconv>

namespace isolab {
namespace {

// Reads "[n]" at path[pos]; advances pos past it.
std::size_t readIndex(std::string_view path, std::size_t& pos) {
    const std::string p(path);
    if (pos >= path.size() || path[pos] != '[')
        throw DesignError(p, "expected [index] in the path");
    const std::size_t close = path.find(']', pos);
    if (close == std::string_view::npos)
        throw DesignError(p, "unbalanced '[' in the path");
    std::size_t v = 0;
    const auto r = std::from_chars(path.data() + pos + 1, path.data() + close, v);
    if (r.ec != std::errc() || r.ptr != path.data() + close)
        throw DesignError(p, "bad index in the path");
    pos = close + 1;
    return v;
}

bool startsWith(std::string_view s, std::size_t pos, std::string_view prefix) {
    return s.substr(pos, prefix.size()) == prefix;
}

std::string where(const ElementAddress& a) { return a.path(); }

} // namespace

std::string ElementAddress::path() const {
    std::string s = (added ? "added[" : "original[") + std::to_string(index) + "]";
    for (std::size_t k : children)
        s += ".elements[" + std::to_string(k) + "]";
    return s;
}

ElementAddress ElementAddress::child(std::size_t k) const {
    ElementAddress c = *this;
    c.children.push_back(k);
    return c;
}

std::optional<ElementPathParts> splitElementPath(std::string_view path) {
    ElementPathParts out;
    std::size_t pos = 0;
    if (startsWith(path, 0, "added["))
        out.element.added = true, pos = 5;
    else if (startsWith(path, 0, "original["))
        pos = 8;
    else
        return std::nullopt;
    out.element.index = readIndex(path, pos);
    while (startsWith(path, pos, ".elements[")) {
        pos += 9;
        out.element.children.push_back(readIndex(path, pos));
    }
    if (pos < path.size()) {
        if (path[pos] != '.' || pos + 1 == path.size())
            throw DesignError(std::string(path), "not a parameter path");
        out.rest = std::string(path.substr(pos + 1));
    }
    return out;
}

ElementData* findElement(Design& d, const ElementAddress& a) {
    auto& list = a.added ? d.added : d.original;
    if (a.index >= list.size())
        return nullptr;
    ElementData* e = &list[a.index];
    for (std::size_t k : a.children) {
        if (k >= e->children.size())
            return nullptr;
        e = &e->children[k];
    }
    return e;
}

const ElementData* findElement(const Design& d, const ElementAddress& a) {
    return findElement(const_cast<Design&>(d), a); // read only: the non-const walk changes nothing
}

ElementData& elementAt(Design& d, std::string_view path) {
    const std::string p(path);
    const auto parts = splitElementPath(path);
    if (!parts)
        throw DesignError(p, "not an element path");
    if (!parts->rest.empty())
        throw DesignError(p, "names a parameter, not an element");
    // Walk again step by step to say which part is missing.
    ElementAddress a{parts->element.added, parts->element.index, {}};
    if (!findElement(d, a))
        throw DesignError(p, "no element " + where(a));
    for (std::size_t k : parts->element.children) {
        const ElementAddress c = a.child(k);
        if (!findElement(d, c))
            throw DesignError(p, "no series element " + std::to_string(k) + " in " + where(a));
        a = c;
    }
    return *findElement(d, a);
}

const ElementData& elementAt(const Design& d, std::string_view path) {
    return elementAt(const_cast<Design&>(d), path);
}

} // namespace isolab
