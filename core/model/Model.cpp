#include "model/Model.hpp"
#include "numerics/Format.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace isolab {
namespace {

std::string fmt(double v) { return formatNumber(v); }

struct BalanceRef {
    std::vector<ElementData>* list;
    std::size_t index;
    std::string key;
    std::string path;
};

} // namespace

template <class S> S Model::sum(Group g, const S& q) const {
    S u(0.0);
    if (g != Group::Added) {
        if (m_ctx.orientation == Orientation::Vertical) {
            const double w = m_ctx.mass * m_ctx.gravity;
            if (m_ctx.coordinate == Coordinate::Translation) {
                u += w * q;
            } else {
                using std::sin;
                u += w * m_ctx.arm * sin(q);
            }
        }
        for (const auto& it : m_original)
            u += it.element->energy(q - it.center);
    }
    if (g != Group::Original)
        for (const auto& it : m_added)
            u += it.element->energy(q - it.center);
    return u;
}

PointValue Model::eval(Group g, double q) const {
    const Jet2 j = sum(g, Jet2::variable(q));
    return {j.c[0], j.c[1], 2.0 * j.c[2]};
}

double Model::force(Group g, double q, double* magnitude) const {
    if (!magnitude)
        return eval(g, q).F;
    // The same terms as sum(), one by one.
    double f = 0, mag = 0;
    auto add = [&](double v) {
        f += v;
        mag += std::abs(v);
    };
    if (g != Group::Added && m_ctx.orientation == Orientation::Vertical) {
        const double w = m_ctx.mass * m_ctx.gravity;
        add(m_ctx.coordinate == Coordinate::Translation ? w : w * m_ctx.arm * std::cos(q));
    }
    auto elements = [&](const std::vector<Item>& list) {
        for (const auto& it : list)
            add(it.element->energy(Jet2::variable(q - it.center)).c[1]);
    };
    if (g != Group::Added)
        elements(m_original);
    if (g != Group::Original)
        elements(m_added);
    *magnitude = mag;
    return f;
}

Jet6 Model::jet(Group g, double q) const { return sum(g, Jet6::variable(q)); }

double Model::energy(Group g, double q) const { return sum(g, q); }

double Model::inertia(double q) const {
    double a = m_ctx.coordinate == Coordinate::Translation ? m_ctx.mass
                                                           : m_ctx.mass * m_ctx.arm * m_ctx.arm;
    for (const auto& it : m_original)
        a += it.element->inertia(q - it.center);
    for (const auto& it : m_added)
        a += it.element->inertia(q - it.center);
    return a;
}

std::optional<std::string> Model::internalInstability(double q) const {
    for (const auto* list : {&m_original, &m_added})
        for (const auto& it : *list)
            if (auto r = it.element->internalInstability(q - it.center))
                return it.path + ": " + *r;
    return {};
}

bool Model::analyticForce() const {
    for (const auto* list : {&m_original, &m_added})
        for (const auto& it : *list)
            if (!it.element->analytic())
                return false;
    return true;
}

std::pair<double, double> Model::definedInterval() const {
    double lo = -1e300, hi = 1e300;
    for (const auto* list : {&m_original, &m_added})
        for (const auto& it : *list) {
            const Domain dom = it.element->domain();
            lo = std::max(lo, dom.lo + it.center);
            hi = std::min(hi, dom.hi + it.center);
        }
    return {lo, hi};
}

void Model::buildElements() {
    m_ctx.mass = m_design.payload.mass;
    m_ctx.gravity = m_design.gravity;
    m_ctx.coordinate = m_design.payload.coordinate;
    m_ctx.orientation = m_design.payload.orientation;
    m_ctx.arm = m_design.payload.arm;
    m_original.clear();
    m_added.clear();
    auto buildList = [&](const std::vector<ElementData>& src, std::vector<Item>& dst,
                         const char* name) {
        for (std::size_t i = 0; i < src.size(); ++i) {
            const std::string path = std::string(name) + "[" + std::to_string(i) + "]";
            if (!src[i].enabled) {
                validateElementData(src[i], path);
                continue;
            }
            Item it{makeElement(src[i], m_ctx, path), src[i].center, path};
            const Domain dom = it.element->domain();
            const double lo = m_design.range[0] - it.center, hi = m_design.range[1] - it.center;
            if (!(lo > dom.lo && hi < dom.hi))
                throw DesignError(path + (dom.param.empty() ? "" : "." + dom.param),
                                  "the design range [" + fmt(m_design.range[0]) + ", " +
                                      fmt(m_design.range[1]) + "] reaches a singularity: " +
                                      dom.why);
            dst.push_back(std::move(it));
        }
    };
    buildList(m_design.original, m_original, "original");
    buildList(m_design.added, m_added, "added");

    // Stability scale: the largest |K| of the original elements over the range.
    double scale = 0;
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
        const double q = m_design.range[0] + (m_design.range[1] - m_design.range[0]) * i / n;
        for (const auto& it : m_original) {
            const Jet2 j = it.element->energy(Jet2::variable(q - it.center));
            scale = std::max(scale, std::abs(2.0 * j.c[2]));
        }
    }
    if (!(scale > 0) || !std::isfinite(scale)) {
        // No original stiffness (e.g. a pure added system): fall back to the total's.
        for (int i = 0; i <= n; ++i) {
            const double q = m_design.range[0] + (m_design.range[1] - m_design.range[0]) * i / n;
            scale = std::max(scale, std::abs(eval(Group::Total, q).K));
        }
    }
    m_stiffnessScale = (scale > 0 && std::isfinite(scale)) ? scale : 1.0;
}

Model Model::buildResolved(const Design& resolved) {
    Model m;
    m.m_design = resolved;
    m.buildElements();
    return m;
}

bool designBuilds(const Design& d, std::string* why) {
    try {
        (void)Model::build(d);
        return true;
    } catch (const DesignError& e) {
        if (why)
            *why = e.what();
        return false;
    }
}

Model Model::build(const Design& design) {
    validateDesignValues(design);
    Design d = design;

    std::vector<BalanceRef> refs;
    for (auto [list, name] : {std::pair{&d.original, "original"}, std::pair{&d.added, "added"}})
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string path = std::string(name) + "[" + std::to_string(i) + "]";
            validateElementData((*list)[i], path);
            for (const auto& key : (*list)[i].balance)
                refs.push_back({list, i, key, path + "." + key});
        }
    if (refs.size() > 1)
        throw DesignError(refs[1].path, "only one parameter of a design may be \"balance\" (" +
                                            refs[0].path + " is already)");

    std::optional<std::pair<std::string, double>> solved;
    if (refs.size() == 1) {
        const BalanceRef r = refs[0];
        ElementData& el = (*r.list)[r.index];
        const ParamSpec* spec = findElementType(el.type)->param(r.key);
        el.balance.erase(r.key);
        const double q0 = d.operatingPoint;
        // Residual: the total generalized force at the operating point for a trial value.
        auto residual = [&](double v) {
            el.numbers[r.key] = v;
            Model trial = buildResolved(d);
            return trial.eval(Group::Total, q0).F;
        };
        auto scaleAt = [&](double v) {
            el.numbers[r.key] = v;
            Model trial = buildResolved(d);
            return std::abs(trial.eval(Group::Original, q0).F) +
                   std::abs(trial.eval(Group::Added, q0).F) + d.payload.mass * d.gravity + 1e-30;
        };
        double v0 = spec->defaultValue != 0 ? spec->defaultValue : 1.0;
        std::optional<DesignError> firstError;
        double value = std::numeric_limits<double>::quiet_NaN();
        // Secant first: exact in one step for the parameters that enter linearly (preload,
        // pressure); a bracketed root for the others (Euler precompression).
        try {
            double a = v0, b = v0 * 1.5;
            double fa = residual(a), fb = residual(b);
            for (int it = 0; it < 60 && std::isfinite(fa) && std::isfinite(fb) && fb != fa; ++it) {
                const double c = b - fb * (b - a) / (fb - fa);
                if (spec->bound == Bound::Positive && !(c > 0))
                    break;
                a = b;
                fa = fb;
                b = c;
                fb = residual(b);
                if (std::abs(fb) <= 1e-13 * scaleAt(b)) {
                    value = b;
                    break;
                }
            }
        } catch (const DesignError& e) {
            firstError = e;
        }
        if (!std::isfinite(value) && spec->bound != Bound::Any) {
            // Geometric bracket search over many decades, then TOMS 748.
            double prev = 0, fprev = 0;
            bool have = false;
            for (int i = -60; i <= 60 && !std::isfinite(value); ++i) {
                const double v = v0 * std::pow(10.0, i / 10.0);
                double f;
                try {
                    f = residual(v);
                } catch (const DesignError& e) {
                    if (!firstError)
                        firstError = e;
                    have = false;
                    continue;
                }
                if (!std::isfinite(f)) {
                    have = false;
                    continue;
                }
                if (have && (f == 0 || (f > 0) != (fprev > 0))) {
                    boost::uintmax_t iters = 200;
                    auto tol = boost::math::tools::eps_tolerance<double>(50);
                    auto root = boost::math::tools::toms748_solve(residual, prev, v, fprev, f,
                                                                  tol, iters);
                    value = 0.5 * (root.first + root.second);
                }
                prev = v;
                fprev = f;
                have = true;
            }
        }
        // An element that cannot be built at all (a range reaching its singularity, a wrong
        // coordinate) says so itself, rather than hiding behind "nothing balances".
        if (!std::isfinite(value) && firstError && firstError->path() != r.path)
            throw *firstError;
        if (!std::isfinite(value))
            throw DesignError(r.path, "no value of " + spec->label +
                                          " balances the load at the operating point");
        el.numbers[r.key] = value;
        solved = std::pair{r.path, value};
    }
    Model m = buildResolved(d);
    m.m_balanced = solved;
    return m;
}

} // namespace isolab
