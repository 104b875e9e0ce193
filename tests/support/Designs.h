#pragma once
// Designs the core tests and benchmarks share, built once in code (the core tests and the
// benchmarks link the core only, so they cannot read the example files), and the tolerance
// helpers they compare with.
#include "model/Catalogue.hpp"
#include "model/Design.hpp"

#include <cmath>
#include <numbers>

namespace isolab::test {

/// resources/examples/driver-seat.isolab: 80 kg on a 9128 N/m spring whose preload is
/// "balance", two oblique springs (free length 0.15 m, span 0.0602 m) of `obliqueStiffness`
/// each, range ±0.06 m. 2000 N/m lowers fn from 1.7 to 1.0 Hz; 4000 N/m makes q = 0 a barrier
/// between two symmetric wells.
inline Design driverSeat(double obliqueStiffness = 2000, double damping = 0) {
    Design d;
    d.payload.mass = 80;
    d.gravity = 9.81;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = 9128;
    s.balance = {"preload"};
    d.original.push_back(s);
    ElementData o = defaultElement("oblique_springs");
    o.numbers = {{"count", 2}, {"stiffness", obliqueStiffness}, {"free_length", 0.15}, {"span", 0.0602}};
    d.added.push_back(o);
    d.viscousDamping = damping;
    d.range = {-0.06, 0.06};
    return d;
}

/// resources/examples/carrella-qzs.isolab: 20 kg on a 10 000 N/m spring whose preload is
/// "balance", two oblique springs of 4950 N/m (free length 0.1 m, span 0.05 m), c = 10 N·s/m,
/// range ±0.05 m, base amplitude 1 mm over 0.05–20 Hz (200 points): a hardening QZS well
/// (K(0) = 100 N/m) whose sweeps jump.
inline Design carrellaQzs() {
    Design d;
    d.payload.mass = 20;
    ElementData v = defaultElement("linear_spring");
    v.numbers["stiffness"] = 10000;
    v.balance = {"preload"};
    d.original.push_back(v);
    ElementData o = defaultElement("oblique_springs");
    o.numbers = {{"count", 2}, {"stiffness", 4950}, {"free_length", 0.1}, {"span", 0.05}};
    d.added.push_back(o);
    d.viscousDamping = 10;
    d.range = {-0.05, 0.05};
    d.excitation = {0.001, 0.05, 20, 200};
    return d;
}

/// driverSeat() with a pair of magnets (moment_fixed 0.1, gap 0.2) added: three elements.
inline Design driverSeatWithMagnets() {
    Design d = driverSeat();
    ElementData m = defaultElement("magnets");
    m.numbers["moment_fixed"] = 0.1;
    m.numbers["gap"] = 0.2;
    d.added.push_back(m);
    return d;
}

/// 10 kg on a `stiffness` spring whose preload is "balance" (at 4000 N/m fn = √(k/m)/2π =
/// 3.183 Hz), vertical, damping ratio ζ, range ±0.05 m: the linear design of closed-form checks.
inline Design linearSpringMass(double zeta, double stiffness = 4000) {
    Design d;
    d.payload.mass = 10;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = stiffness;
    d.original.push_back(s);
    d.viscousDamping = 2 * zeta * std::sqrt(stiffness * 10);
    d.range = {-0.05, 0.05};
    return d;
}

/// A linear spring of `stiffness` with a fixed `preload` (no "balance").
inline ElementData fixedSpring(double stiffness, double preload = 0) {
    ElementData s = defaultElement("linear_spring");
    s.numbers = {{"stiffness", stiffness}, {"preload", preload}};
    s.balance.clear();
    return s;
}

/// 1 kg on a 100 N/m spring (preload "balance", named "main spring"), range ±0.01 m; added: a
/// series "chain" of a 50 N/m spring and `second` (thesis ch. 6).
inline Design springOverSeriesChain(const ElementData& second) {
    Design d;
    d.payload.mass = 1.0;
    d.range = {-0.01, 0.01};
    ElementData k = defaultElement("linear_spring");
    k.name = "main spring";
    k.numbers["stiffness"] = 100;
    k.balance = {"preload"};
    k.numbers.erase("preload");
    d.original.push_back(k);
    ElementData s;
    s.type = "series";
    s.name = "chain";
    s.children = {fixedSpring(50), second};
    d.added.push_back(s);
    return d;
}

/// Coaxial magnets of equal moments `moment` (A·m²) and gap `gap`, "attract" or "repel".
inline ElementData magnetPair(double moment, double gap, const char* arrangement) {
    ElementData m = defaultElement("magnets");
    m.numbers = {{"moment_payload", moment}, {"moment_fixed", moment}, {"gap", gap}};
    m.choices = {{"arrangement", arrangement}};
    return m;
}

/// `mass` moving horizontally (no weight on the coordinate) on fixedSpring(stiffness).
inline Design horizontalOnSpring(double mass, double stiffness) {
    Design d;
    d.payload.mass = mass;
    d.payload.orientation = Orientation::Horizontal;
    d.original.push_back(fixedSpring(stiffness));
    return d;
}

/// `mass` on a pendulum of `length`, horizontal orientation, range ±`range`: in translation
/// the bob's horizontal offset, in rotation the angle with the arm equal to the length.
inline Design pendulumDesign(double mass, double length, double range,
                             Coordinate coordinate = Coordinate::Translation) {
    Design d;
    d.payload.mass = mass;
    d.payload.coordinate = coordinate;
    d.payload.orientation = Orientation::Horizontal;
    if (coordinate == Coordinate::Rotation)
        d.payload.arm = length;
    ElementData p = defaultElement("pendulum");
    p.numbers["length"] = length;
    d.original.push_back(p);
    d.range = {-range, range};
    return d;
}

/// resources/examples/series-negative-stiffness.isolab: 5 kg on K0 = 150 N/m, in parallel a
/// 100 N/m spring in series with two oblique springs of negative stiffness.
inline Design seriesNegativeStiffness() {
    Design d;
    d.payload.mass = 5;
    ElementData k0 = defaultElement("linear_spring");
    k0.numbers["stiffness"] = 150;
    k0.balance = {"preload"};
    k0.numbers.erase("preload");
    d.original.push_back(k0);
    ElementData k1 = defaultElement("linear_spring");
    k1.numbers = {{"stiffness", 100}, {"preload", 0}};
    k1.balance.clear();
    ElementData n = defaultElement("oblique_springs");
    n.numbers = {{"count", 2}, {"stiffness", 50}, {"free_length", 0.05}, {"span", 0.032258}};
    ElementData s;
    s.type = "series";
    s.children = {k1, n};
    d.added.push_back(s);
    d.viscousDamping = 2;
    d.range = {-0.01, 0.01};
    d.excitation = {0.0005, 0.05, 10, 200};
    return d;
}

/// resources/examples/lacoste.isolab: a 1 kg boom (0.5 m, rotation) on a zero-length spring,
/// fn = 0.05 Hz, grid 0.005–2 Hz.
inline Design lacosteExample() {
    Design d;
    d.payload.mass = 1;
    d.payload.coordinate = Coordinate::Rotation;
    d.payload.arm = 0.5;
    ElementData z = defaultElement("zero_length_spring");
    z.numbers = {{"stiffness", 98.101241189}, {"free_length", 0}, {"anchor_radius", 0.2},
                 {"anchor_tilt", 0.005030337}, {"attach_radius", 0.25}};
    z.balance.clear();
    d.original.push_back(z);
    d.viscousDamping = 0.002;
    d.range = {-0.3, 0.3};
    d.excitation = {0.0001, 0.005, 2, 200};
    return d;
}

/// The NLvib Duffing example: q'' + 0.05 q' + q + 0.1 q³ = P cos Ωt (unit mass, a horizontal
/// polynomial element, force excited) over Ω = 0.5 … 2 rad/s, 100 points.
inline Design nlvibDuffing(double force = 0.18) {
    Design d;
    d.payload.mass = 1;
    d.payload.orientation = Orientation::Horizontal;
    ElementData p = defaultElement("polynomial");
    p.numbers = {{"k1", 1.0}, {"k2", 0}, {"k3", 0.1}, {"k5", 0}};
    d.original.push_back(p);
    d.viscousDamping = 0.05;
    d.range = {-20, 20};
    constexpr double twoPi = 2 * std::numbers::pi;
    d.excitation = {0.001, 0.5 / twoPi, 2.0 / twoPi, 100};
    d.excitation.kind = ExcitationKind::Force;
    d.excitation.force = force;
    return d;
}

/// |a − b| / |b|.
inline double relErr(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// |a − b| within `rel` of |b| plus `abs`.
inline bool near(double a, double b, double rel, double abs = 0) {
    return std::abs(a - b) <= rel * std::abs(b) + abs;
}

} // namespace isolab::test
