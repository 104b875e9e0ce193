#pragma once
/// @file Element.hpp
/// The element interface: a potential U(x) in the element's local coordinate x = q − center,
/// evaluated exactly on doubles and on jets, plus optional generalized inertia.

#include "model/Design.hpp"
#include "numerics/Jet.hpp"

#include <memory>
#include <optional>
#include <string>

namespace isolab {

using Jet2 = Jet<2>;
using Jet6 = Jet<6>;

/// What an element may need to know about the design it sits in.
struct ElementContext {
    double mass = 1.0;     ///< payload mass, kg
    double gravity = 9.81; ///< m/s²
    Coordinate coordinate = Coordinate::Translation;
    Orientation orientation = Orientation::Vertical;
    double arm = 1.0; ///< payload arm (rotation)
};

/// Where an element is defined, in its local coordinate (open interval).
struct Domain {
    double lo = -1e300;
    double hi = 1e300;
    std::string param; ///< the parameter that sets the limit, e.g. "length"
    std::string why;   ///< e.g. "|q - center| must stay below the pendulum length"
};

class Element {
public:
    virtual ~Element() = default;
    /// Potential energy at local coordinate x (J, or J/rad² · rad² for rotation).
    virtual double energy(double x) const = 0;
    virtual Jet2 energy(const Jet2& x) const = 0;
    virtual Jet6 energy(const Jet6& x) const = 0;
    /// Generalized inertia the element adds (kg or kg·m²); may depend on x.
    virtual double inertia(double /*x*/) const { return 0.0; }
    /// Open interval of x where the element is defined.
    virtual Domain domain() const { return {}; }
    /// A reason when a massless internal node of the element is unstable at x (series chains).
    virtual std::optional<std::string> internalInstability(double /*x*/) const { return {}; }
    /// Whether the force is analytic wherever the element is defined, to the last digit: then
    /// a time integration may read it from a Chebyshev fit (analysis/ForceField.hpp). False for
    /// a measured table (only C¹ at its points) and a formula (numerical derivatives).
    virtual bool analytic() const { return true; }
};

/// CRTP helper: an element that writes `template <class S> S energyT(const S& x) const` once.
template <class Derived> class ElementT : public Element {
public:
    double energy(double x) const override { return self().energyT(x); }
    Jet2 energy(const Jet2& x) const override { return self().energyT(x); }
    Jet6 energy(const Jet6& x) const override { return self().energyT(x); }

private:
    const Derived& self() const { return static_cast<const Derived&>(*this); }
};

using ElementPtr = std::shared_ptr<const Element>;

} // namespace isolab
