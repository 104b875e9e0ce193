// Rotation elements: the inverted pendulum with a torsion spring and the LaCoste
// zero-length spring (neutral and tilted) against closed forms.
#include "ElementTestSupport.h"

using namespace isolab;
using namespace isolab::elementtest;

namespace {

/// baseDesign(mass) on a rotation coordinate with lever `arm`, range ±`range`.
Design rotationDesign(double mass, double arm, Orientation orientation, double range) {
    Design d = baseDesign(mass);
    d.payload.coordinate = Coordinate::Rotation;
    d.payload.orientation = orientation;
    d.payload.arm = arm;
    d.range = {-range, range};
    return d;
}

} // namespace

class TestElementsRotation : public QObject {
    Q_OBJECT
private slots:
    void invertedPendulumWithTorsionSpring() {
        // Rotation, horizontal orientation: only the inverted pendulum's weight acts.
        // K = kt − mp g l, A = M arm² + mp l²; with the bob as the only mass (M → the payload
        // itself at the pendulum's end, mp = M, arm = l) ω² = (kt − m g l)/(2 m l²) would double
        // count, so the general form is checked with separate payload and bob.
        const double m = 3, mp = 2, l = 0.4, arm = 0.25, g = 9.81, kt = 40;
        Design d = rotationDesign(m, arm, Orientation::Horizontal, 0.3);
        ElementData t = defaultElement("linear_spring");
        t.balance.clear();
        t.numbers = {{"stiffness", kt}, {"preload", 0}};
        d.original.push_back(t);
        ElementData ip = defaultElement("inverted_pendulum");
        ip.numbers = {{"mass", mp}, {"length", l}};
        d.added.push_back(ip);
        const Model model = Model::build(d);
        const double k = model.eval(Group::Total, 0.0).K;
        QVERIFY(near(k, kt - mp * g * l, 1e-12 * kt));
        const double omega2 = k / model.inertia(0.0);
        QVERIFY(near(omega2, (kt - mp * g * l) / (m * arm * arm + mp * l * l), 1e-12 * omega2));
        // The bob is the payload: tiny payload mass, the formula of the brief.
        d.payload.mass = 1e-12;
        const Model bob = Model::build(d);
        const double w2 = bob.eval(Group::Total, 0.0).K / bob.inertia(0.0);
        QVERIFY(near(w2, (kt - mp * g * l) / (mp * l * l), 1e-9 * w2));
        // Exact potential at an angle: U = ½ kt θ² − mp g l (1 − cos θ).
        const double th = 0.2;
        QVERIFY(near(model.energy(Group::Total, th),
                     0.5 * kt * th * th - mp * g * l * (1 - std::cos(th)), 1e-12));
    }

    void lacosteNeutralAndTilted() {
        const double mass = 2, arm = 0.3, g = 9.81, a = 0.25, b = 0.2;
        const double k = mass * g * arm / (a * b);
        Design d = rotationDesign(mass, arm, Orientation::Vertical, 0.6);
        ElementData z = defaultElement("zero_length_spring");
        z.numbers = {{"stiffness", k}, {"free_length", 0}, {"anchor_radius", a},
                     {"anchor_tilt", 0}, {"attach_radius", b}};
        d.original.push_back(z);
        const Model neutral = Model::build(d);
        for (double th = -0.55; th <= 0.55; th += 0.05) {
            const PointValue v = neutral.eval(Group::Total, th);
            QVERIFY2(std::abs(v.F) < 1e-12 * mass * g * arm, qPrintable(num(v.F)));
            QVERIFY(std::abs(v.K) < 1e-12 * mass * g * arm);
        }
        // Small tilt β and a slightly stiffer spring: equilibrium θe by bisection on the total
        // force, then ω² = g sin β / (l cos(θe + β)).
        const double beta = 0.03;
        z.numbers["anchor_tilt"] = beta;
        z.numbers["stiffness"] = 1.01 * k;
        d.original[0] = z;
        const Model tilted = Model::build(d);
        double lo = -0.55, hi = 0.55;
        const double flo = tilted.eval(Group::Total, lo).F;
        QVERIFY(flo * tilted.eval(Group::Total, hi).F < 0);
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            ((tilted.eval(Group::Total, mid).F > 0) == (flo > 0) ? lo : hi) = mid;
        }
        const double te = 0.5 * (lo + hi);
        // Independent: cos θ = 1.01 cos(θ + β), i.e. tan θe = (1.01 cos β − 1)/(1.01 sin β).
        QVERIFY(near(te, std::atan((1.01 * std::cos(beta) - 1) / (1.01 * std::sin(beta))), 1e-12));
        const double omega2 = tilted.eval(Group::Total, te).K / tilted.inertia(te);
        const double expect = g * std::sin(beta) / (arm * std::cos(te + beta));
        QVERIFY2(near(omega2, expect, 1e-9 * expect),
                 qPrintable(num(omega2) + " vs " + num(expect)));
        QVERIFY(omega2 > 0);
    }
};

QTEST_APPLESS_MAIN(TestElementsRotation)
#include "test_elements_rotation.moc"
