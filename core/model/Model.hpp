#pragma once
/// @file Model.hpp
/// A validated, ready-to-evaluate design: elements built, "balance" parameters solved.
/// Cheap to copy (elements are shared and immutable).

#include "model/Catalogue.hpp"
#include "model/Design.hpp"

#include <optional>
#include <string>
#include <vector>

namespace isolab {

/// Which potential: the original system (with the payload weight), the added system, or both.
enum class Group { Original, Added, Total };

/// Potential, generalized force F = dU/dq and stiffness K = d²U/dq² at a point.
struct PointValue {
    double U = 0, F = 0, K = 0;
};

class Model {
public:
    /// Validates the design and builds its elements; solves a "balance" parameter so that the
    /// operating point is an equilibrium. Throws DesignError naming the JSON path.
    static Model build(const Design& design);
    /// Builds without checking that the range contains the operating point and without
    /// resolving "balance" (used by analyses that move things, e.g. load sensitivity).
    static Model buildResolved(const Design& resolved);

    /// The design with every "balance" replaced by its solved value.
    const Design& design() const { return m_design; }
    const ElementContext& context() const { return m_ctx; }

    PointValue eval(Group g, double q) const;
    /// The generalized force F = dU/dq alone; with `magnitude`, also the sum of the |forces|
    /// of its terms (the weight and every element), the scale of F's rounding where they cancel.
    double force(Group g, double q, double* magnitude = nullptr) const;
    Jet6 jet(Group g, double q) const;
    double energy(Group g, double q) const;
    /// Generalized inertia A(q): payload plus elements.
    double inertia(double q) const;
    /// Largest |K| of the original elements over the design range (the stability scale).
    double stiffnessScale() const { return m_stiffnessScale; }
    /// A reason when a massless internal node (series chain) is unstable at q.
    std::optional<std::string> internalInstability(double q) const;
    bool hasAdded() const { return !m_added.empty(); }
    bool hasOriginal() const { return !m_original.empty(); }
    /// Whether every enabled element's force is analytic (Element::analytic).
    bool analyticForce() const;
    /// Range of q where every element is defined (intersection of their domains).
    std::pair<double, double> definedInterval() const;

    /// The solved value of the "balance" parameter, if there was one.
    std::optional<std::pair<std::string, double>> balanced() const { return m_balanced; }

private:
    struct Item {
        ElementPtr element;
        double center = 0;
        std::string path;
    };
    Model() = default;
    void buildElements();
    template <class S> S sum(Group g, const S& q) const;

    Design m_design;
    ElementContext m_ctx;
    std::vector<Item> m_original;
    std::vector<Item> m_added;
    double m_stiffnessScale = 1.0;
    std::optional<std::pair<std::string, double>> m_balanced;
};

/// Whether Model::build accepts the design; when not, `why` (if given) gets the DesignError's
/// one-line message (its JSON path first).
bool designBuilds(const Design& d, std::string* why = nullptr);

/// Checks the design-level values (payload, gravity, damping, range, excitation, recenter).
/// Throws DesignError naming the JSON path.
void validateDesignValues(const Design& d);

} // namespace isolab
