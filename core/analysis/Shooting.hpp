#pragma once
/// @file Shooting.hpp
/// The periodic orbit of the forced oscillator nearest to a state, by Newton on the period map
/// (SteppedSine.cpp: a start for each frequency without the transient); not public API.
///
///     A z'' + c z' + f(z) = P sin ωt,  f(z) = F(q_op + z) − F(q_op).
///
/// One Newton step integrates one period from (z0, z0') together with the variational
/// equations A ξ'' + c ξ' + K(q_op + z) ξ = 0 (Boost.Odeint dopri5, the state controlled with
/// the sweep's tolerances, the monodromy matrix with a looser one: it only sets the Newton
/// direction, not the fixed point).

#include "analysis/ForceField.hpp"

#include <array>
#include <complex>

namespace isolab::detail {

struct ShootingProblem {
    const ForceField* field = nullptr;
    double qOp = 0, fOp = 0, A = 1, c = 0, P = 0, w = 1;
    double absTol = 1e-12, relTol = 1e-8; ///< for z, z' (absTol in q units)
};

struct ShootingResult {
    bool converged = false;
    std::array<double, 2> state{};       ///< (z, z') at t = 0 on the orbit
    std::array<std::complex<double>, 2> multipliers{}; ///< of the monodromy matrix there
    double correction = 0;               ///< |orbit − start| in (z, z'/ω)
    double size = 0;                     ///< |orbit| in (z, z'/ω): about the amplitude of z
    int iterations = 0;
    long steps = 0;                      ///< integration steps spent
};

/// Newton from `start` = (z, z') at t = 0 (a whole number of periods); stops after
/// `maxIterations` or when a period leaves the field's bounds.
ShootingResult shootPeriodicOrbit(const ShootingProblem& p, std::array<double, 2> start,
                                  int maxIterations = 6);

} // namespace isolab::detail
