// The closed-form elements of SPEC §1.1. Each writes its potential once (energyT); force and
// stiffness follow exactly from jets. Constants are chosen so that U(0) = 0 where that is cheap,
// which keeps the three potentials of the editor comparable.
#include "elements/Elements.hpp"
#include "elements/ParamValues.hpp"

#include <cmath>
#include <numbers>

namespace isolab::elements {
namespace {

using std::sqrt;

class LinearSpring : public ElementT<LinearSpring> {
public:
    LinearSpring(double k, double p) : m_k(k), m_p(p) {}
    template <class S> S energyT(const S& x) const { return 0.5 * m_k * x * x - m_p * x; }

private:
    double m_k, m_p;
};

class ObliqueSprings : public ElementT<ObliqueSprings> {
public:
    ObliqueSprings(int n, double k, double l0, double a) : m_n(n), m_k(k), m_l0(l0), m_a(a) {}
    template <class S> S energyT(const S& x) const {
        using std::sqrt;
        const S stretch = sqrt(x * x + m_a * m_a) - m_l0;
        const double s0 = m_a - m_l0;
        return 0.5 * m_n * m_k * (stretch * stretch - s0 * s0);
    }

private:
    int m_n;
    double m_k, m_l0, m_a;
};

/// Pendulum (original) or inverted pendulum (added): sign +1 / −1.
class Pendulum : public ElementT<Pendulum> {
public:
    Pendulum(double sign, double mass, double g, double l, bool rotation, double ownInertiaMass)
        : m_sign(sign), m_mass(mass), m_g(g), m_l(l), m_rotation(rotation),
          m_inertiaMass(ownInertiaMass) {}
    template <class S> S energyT(const S& x) const {
        using std::cos;
        using std::sqrt;
        if (m_rotation)
            return m_sign * m_mass * m_g * m_l * (1.0 - cos(x));
        return m_sign * m_mass * m_g * (m_l - sqrt(m_l * m_l - x * x));
    }
    double inertia(double x) const override {
        // Translation: the mass moves on a circle; its inertia along q is m l²/(l² − q²).
        // For the pendulum that carries the payload, the payload's own mass is already
        // counted once by the model, so only the excess is added here.
        if (m_rotation)
            return m_inertiaMass * m_l * m_l;
        const double l2 = m_l * m_l;
        const double full = m_mass * l2 / (l2 - x * x);
        return m_sign > 0 ? full - m_mass : full;
    }
    Domain domain() const override {
        if (m_rotation)
            return {};
        return {-m_l, m_l, "length", "|q - center| must stay below the pendulum length"};
    }

private:
    double m_sign, m_mass, m_g, m_l;
    bool m_rotation;
    double m_inertiaMass;
};

class AirSpring : public ElementT<AirSpring> {
public:
    AirSpring(double ae, double v0, double p0, double pa, double n)
        : m_ae(ae), m_v0(v0), m_p0(p0), m_pa(pa), m_n(n) {}
    template <class S> S energyT(const S& x) const {
        using isolab::log;
        using isolab::pow;
        using std::log;
        using std::pow;
        const S ratio = m_v0 / (m_v0 + m_ae * x); // V0 / V
        // U = −∫ up-force dq with up-force (p0 (V0/V)^n − pa) Ae, U(0) = 0.
        if (std::abs(m_n - 1.0) < 1e-12)
            return m_p0 * m_v0 * log(ratio) + m_pa * m_ae * x;
        return m_p0 * m_v0 / (m_n - 1.0) * (pow(ratio, m_n - 1.0) - 1.0) + m_pa * m_ae * x;
    }
    Domain domain() const override {
        return {-m_v0 / m_ae, 1e300, "volume", "the air volume V0 + area·q must stay positive"};
    }

private:
    double m_ae, m_v0, m_p0, m_pa, m_n;
};

class Magnets : public ElementT<Magnets> {
public:
    Magnets(double c, double gap, bool attract) : m_c(c), m_g(gap), m_sign(attract ? -1.0 : 1.0) {}
    template <class S> S energyT(const S& x) const {
        const S a = m_g - x;
        const S b = m_g + x;
        const double u0 = 2.0 / (m_g * m_g * m_g);
        return m_sign * m_c * (1.0 / (a * a * a) + 1.0 / (b * b * b) - u0);
    }
    Domain domain() const override {
        return {-m_g, m_g, "gap", "|q - center| must stay below the magnet gap"};
    }

private:
    double m_c, m_g, m_sign;
};

class ZeroLengthSpring : public ElementT<ZeroLengthSpring> {
public:
    ZeroLengthSpring(double k, double l0, double a, double beta, double b)
        : m_k(k), m_l0(l0), m_a(a), m_beta(beta), m_b(b) {}
    template <class S> S energyT(const S& theta) const {
        using std::sin;
        using std::sqrt;
        const S l2 = m_a * m_a + m_b * m_b - 2.0 * m_a * m_b * sin(theta + m_beta);
        if (m_l0 == 0.0)
            return 0.5 * m_k * l2; // ideal spring: no square root, smooth even at L = 0
        const S d = sqrt(l2) - m_l0;
        return 0.5 * m_k * d * d;
    }

private:
    double m_k, m_l0, m_a, m_beta, m_b;
};

class Polynomial : public ElementT<Polynomial> {
public:
    Polynomial(double k1, double k2, double k3, double k5) : m_k1(k1), m_k2(k2), m_k3(k3), m_k5(k5) {}
    template <class S> S energyT(const S& x) const {
        const S x2 = x * x;
        const S x3 = x2 * x;
        return 0.5 * m_k1 * x2 + m_k2 / 3.0 * x3 + 0.25 * m_k3 * x2 * x2 +
               m_k5 / 6.0 * x3 * x3;
    }

private:
    double m_k1, m_k2, m_k3, m_k5;
};

} // namespace

ElementPtr makeLinearSpring(const ElementData& e, const ElementContext&, const std::string&) {
    const ParamValues p(e);
    return std::make_shared<LinearSpring>(p["stiffness"], p["preload"]);
}

ElementPtr makeObliqueSprings(const ElementData& e, const ElementContext&, const std::string&) {
    const ParamValues p(e);
    return std::make_shared<ObliqueSprings>(p.integer("count"), p["stiffness"], p["free_length"],
                                            p["span"]);
}

ElementPtr makePendulum(const ElementData& e, const ElementContext& ctx, const std::string&) {
    const ParamValues p(e);
    const bool rot = ctx.coordinate == Coordinate::Rotation;
    return std::make_shared<Pendulum>(+1.0, ctx.mass, ctx.gravity, p["length"], rot, 0.0);
}

ElementPtr makeInvertedPendulum(const ElementData& e, const ElementContext& ctx,
                                const std::string&) {
    const ParamValues p(e);
    const bool rot = ctx.coordinate == Coordinate::Rotation;
    const double mp = p["mass"];
    return std::make_shared<Pendulum>(-1.0, mp, ctx.gravity, p["length"], rot, mp);
}

ElementPtr makeAirSpring(const ElementData& e, const ElementContext&, const std::string&) {
    const ParamValues p(e);
    return std::make_shared<AirSpring>(p["area"], p["volume"], p["pressure"], p["ambient"],
                                       p["polytropic"]);
}

ElementPtr makeMagnets(const ElementData& e, const ElementContext&, const std::string&) {
    const ParamValues p(e);
    const double c = kMu0 * p["moment_payload"] * p["moment_fixed"] / (2.0 * std::numbers::pi);
    return std::make_shared<Magnets>(c, p["gap"], p.choice("arrangement") == "attract");
}

ElementPtr makeZeroLengthSpring(const ElementData& e, const ElementContext& ctx,
                                const std::string& path) {
    if (ctx.coordinate != Coordinate::Rotation)
        throw DesignError(path + ".type",
                          "zero_length_spring needs payload.coordinate \"rotation\" (q is the "
                          "boom angle)");
    const ParamValues p(e);
    return std::make_shared<ZeroLengthSpring>(p["stiffness"], p["free_length"], p["anchor_radius"],
                                              p["anchor_tilt"], p["attach_radius"]);
}

ElementPtr makePolynomial(const ElementData& e, const ElementContext&, const std::string&) {
    const ParamValues p(e);
    return std::make_shared<Polynomial>(p["k1"], p["k2"], p["k3"], p["k5"]);
}

} // namespace isolab::elements
