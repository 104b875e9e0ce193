// expression: a user formula for the energy U(q) (muparser), with named constants. `q` in the
// formula is the element's local coordinate (q − center), like every other element.
//
// This is the one element whose derivatives are numerical (SPEC §1): 4th-order central
// differences, one step per derivative order, each near its optimum for double rounding
// (h_k ≈ ε^(1/(k+4)) · scale). The scale is max(|q|, 0.01 m) for translation and
// max(|q|, 0.1 rad) for rotation, the typical stroke of an isolator. Jet2 carries U, U', U'';
// Jet6 carries up to U'''' and leaves the 5th and 6th coefficients 0.
//
// muparser's Parser is not thread-safe and the GUI and worker threads evaluate the same Model
// concurrently, so each thread keeps its own compiled parsers in a small thread_local cache
// keyed by the formula and its constants (identical elements rebuilt on every drag share one).
#include "elements/Elements.hpp"

#include <muParser.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <unordered_map>

namespace isolab::elements {
namespace {

struct Compiled {
    mu::Parser parser;
    double q = 0.0; // muparser reads the variable through this address
};

/// Sets up a parser; throws mu::ParserError (or DesignError for a bad constant name).
void setup(Compiled& c, const std::string& expression, const std::map<std::string, double>& constants,
           const std::string& path) {
    for (const auto& [name, value] : constants) {
        if (name == "q")
            throw DesignError(path + ".constants.q",
                              "\"q\" is the coordinate and cannot be a constant");
        if (!std::isfinite(value))
            throw DesignError(path + ".constants." + name, "must be a finite number");
        try {
            c.parser.DefineConst(name, value);
        } catch (const mu::Parser::exception_type& err) {
            throw DesignError(path + ".constants." + name, err.GetMsg());
        }
    }
    c.parser.DefineVar("q", &c.q);
    c.parser.SetExpr(expression);
}

std::string cacheKey(const std::string& expression, const std::map<std::string, double>& constants) {
    std::string key = expression;
    char buf[64];
    for (const auto& [name, value] : constants) {
        std::snprintf(buf, sizeof buf, "%a", value); // exact
        key += '\n' + name + '=' + buf;
    }
    return key;
}

class Expression : public Element {
public:
    Expression(std::string expression, std::map<std::string, double> constants, double scale)
        : m_expression(std::move(expression)), m_constants(std::move(constants)),
          m_key(cacheKey(m_expression, m_constants)), m_scale(scale) {}

    double energy(double x) const override { return eval(x); }
    Jet2 energy(const Jet2& x) const override { return jetEnergy(x); }
    Jet6 energy(const Jet6& x) const override { return jetEnergy(x); }
    bool analytic() const override { return false; } // derivatives by differences

private:
    Compiled& compiled() const {
        thread_local std::unordered_map<std::string, std::unique_ptr<Compiled>> cache;
        auto it = cache.find(m_key);
        if (it != cache.end())
            return *it->second;
        if (cache.size() >= 32) // formulas edited many times: start afresh rather than grow
            cache.clear();
        auto c = std::make_unique<Compiled>();
        setup(*c, m_expression, m_constants, {}); // validated when the element was made
        return *cache.emplace(m_key, std::move(c)).first->second;
    }

    double eval(double x) const {
        Compiled& c = compiled();
        c.q = x;
        try {
            return c.parser.Eval();
        } catch (const mu::Parser::exception_type&) {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    template <int N> Jet<N> jetEnergy(const Jet<N>& xin) const {
        const double x0 = xin.c[0];
        const double scale = std::max(std::abs(x0), m_scale);
        Jet<N> t; // Taylor coefficients about x0
        t.c[0] = eval(x0);
        auto f = [&](double h) { return eval(x0 + h); };
        if constexpr (N >= 1) {
            const double h = 7e-4 * scale;
            t.c[1] = (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
        }
        if constexpr (N >= 2) {
            const double h = 2.5e-3 * scale;
            t.c[2] = (-f(-2 * h) + 16 * f(-h) - 30 * t.c[0] + 16 * f(h) - f(2 * h)) /
                     (12 * h * h) / 2.0;
        }
        if constexpr (N >= 3) {
            const double h = 6e-3 * scale;
            t.c[3] = (-f(3 * h) + 8 * f(2 * h) - 13 * f(h) + 13 * f(-h) - 8 * f(-2 * h) +
                      f(-3 * h)) /
                     (8 * h * h * h) / 6.0;
        }
        if constexpr (N >= 4) {
            const double h = 1.1e-2 * scale;
            t.c[4] = (-f(3 * h) + 12 * f(2 * h) - 39 * f(h) + 56 * t.c[0] - 39 * f(-h) +
                      12 * f(-2 * h) - f(-3 * h)) /
                     (6 * h * h * h * h) / 24.0;
        }
        return compose(t, xin);
    }

    std::string m_expression;
    std::map<std::string, double> m_constants;
    std::string m_key;
    double m_scale;
};

} // namespace

ElementPtr makeExpression(const ElementData& e, const ElementContext& ctx,
                          const std::string& path) {
    bool blank = true;
    for (const char ch : e.expression)
        blank = blank && std::isspace(static_cast<unsigned char>(ch));
    if (blank)
        throw DesignError(path + ".energy", "the energy formula is empty");
    // Compile and evaluate once, so a bad formula is reported now with muparser's message.
    Compiled c;
    try {
        setup(c, e.expression, e.constants, path);
        c.q = 0.0;
        (void)c.parser.Eval();
    } catch (const mu::Parser::exception_type& err) {
        throw DesignError(path + ".energy", err.GetMsg());
    }
    const double scale = ctx.coordinate == Coordinate::Rotation ? 0.1 : 0.01;
    return std::make_shared<Expression>(e.expression, e.constants, scale);
}

} // namespace isolab::elements
