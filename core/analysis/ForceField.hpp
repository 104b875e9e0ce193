#pragma once
/// @file ForceField.hpp
/// The force law a time integration reads on every right-hand-side call (SteppedSine.cpp);
/// not public API.
///
/// The integrator needs F(q) only, and K(q) for the variational equations of the shooting
/// start and for the linear extension past the well's bounds. When every element is analytic
/// (Model::analyticForce) F is read from a piecewise Chebyshev fit of the total force over the
/// well, built once per sweep with a checked error bound (numerics/Chebyshev.hpp): an elastica
/// or a series chain then costs the same as a polynomial. Otherwise, or where a piece could not
/// be fitted, F comes from the model itself. Immutable after construction: both sweep threads
/// share one.

#include "analysis/DynamicsInternal.hpp"
#include "numerics/Chebyshev.hpp"

namespace isolab::detail {

class ForceField {
public:
    /// Relative error bound of the fit (PiecewiseChebyshev::Options::tol): relative to the
    /// larger of |F| on a piece and the sum of the |forces| that cancel in F.
    static constexpr double kFitTol = 1e-12;

    /// `approximate` false: every call goes to the model (the reference path of the tests).
    ForceField(const Model& model, const WellBounds& bounds, bool approximate = true);

    /// F_total(q); past the bounds, the linear extension from the nearer bound (Runge–Kutta
    /// stages may probe there before an accepted step is tested for escape).
    double force(double q) const;
    /// F_total(q) and K_total(q), extended the same way.
    void forceStiffness(double q, double& f, double& k) const;
    /// The same at n points (f[i], k[i] as forceStiffness(q[i], …) gives them), the fit read
    /// eight points at a time (PiecewiseChebyshev's batch): the harmonic balance's samples.
    void forceStiffness(const double* q, double* f, double* k, std::size_t n) const;

    /// Whether a fit is in use, and the fit itself (tests).
    bool approximated() const { return !m_fit.empty(); }
    const PiecewiseChebyshev& fit() const { return m_fit; }
    const WellBounds& bounds() const { return m_bounds; }

private:
    void exact(double q, double& f, double& k) const;

    const Model* m_model;
    WellBounds m_bounds;
    PiecewiseChebyshev m_fit;
};

} // namespace isolab::detail
