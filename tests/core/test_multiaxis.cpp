// Multi-axis projects (SPEC §1.6): supported masses from the stack, the effective design of an
// axis (a pendulum axis's fn computed by hand from the mass it carries), same_as, validation
// with JSON paths, and axis-prefixed parameter paths.
#include "analysis/AxisSummary.hpp"
#include "analysis/Statics.hpp"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "model/MultiAxis.hpp"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;
constexpr double kLength = 0.8;   // pendulum length, m
constexpr double kSpring = 150.0; // positive horizontal spring beside it, N/m

/// A horizontal translation pendulum of length l with a linear spring k: K(0) = M g / l + k.
Design pendulumAxis() {
    Design d;
    d.payload.orientation = Orientation::Horizontal;
    ElementData p = defaultElement("pendulum");
    p.numbers["length"] = kLength;
    d.original.push_back(p);
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = kSpring;
    s.numbers["preload"] = 0;
    s.balance.clear();
    d.original.push_back(s);
    d.range = {-0.1, 0.1};
    return d;
}

/// A vertical spring of 4000 N/m with a balanced preload.
Design springAxis() {
    Design d;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = 4000;
    s.balance = {"preload"};
    d.original.push_back(s);
    d.range = {-0.05, 0.05};
    return d;
}

/// Payload 40 kg; stack x (ground), z, y (top); z stage 5 kg, x stage 7 kg, y same_as x.
MultiAxisDesign project() {
    MultiAxisDesign p;
    p.title = "stack";
    p.payloadMass = 40;
    p.gravity = g;
    p.stack = {Axis::X, Axis::Z, Axis::Y};
    p.axes[Axis::Z].design = springAxis();
    p.axes[Axis::Z].stageMass = 5;
    p.axes[Axis::X].design = pendulumAxis();
    p.axes[Axis::X].stageMass = 7;
    p.axes[Axis::Y].sameAs = Axis::X;
    return p;
}

double fnOf(const Design& d) {
    const StaticResult st = analyzeStatics(Model::build(d));
    return st.operatingPoint ? st.operatingPoint->fnHz : -1;
}

QString errorPath(const MultiAxisDesign& p) {
    try {
        validateMultiAxis(p);
    } catch (const DesignError& e) {
        return QString::fromStdString(e.path());
    }
    return {};
}

} // namespace

class TestMultiAxis : public QObject {
    Q_OBJECT
private slots:
    void supportedMassFollowsTheStack() {
        const MultiAxisDesign p = project();
        // y on top carries the payload only; z carries y's stage (7 kg, inherited from x through
        // same_as); x at the ground carries y's and z's stages.
        QCOMPARE(supportedMass(p, Axis::Y), 40.0);
        QCOMPARE(stageMass(p, Axis::Y), 7.0);
        QCOMPARE(supportedMass(p, Axis::Z), 40.0 + 7.0);
        QCOMPARE(supportedMass(p, Axis::X), 40.0 + 7.0 + 5.0);
    }

    void pendulumAxisFrequencyUsesTheSupportedMass() {
        const MultiAxisDesign p = project();
        for (const auto& [axis, mass] : {std::pair{Axis::X, 52.0}, std::pair{Axis::Y, 40.0}}) {
            const Design d = axisDesign(p, axis);
            QCOMPARE(d.payload.mass, mass);
            // fn = √((M g / l + k) / M) / 2π: the pendulum's stiffness grows with M, the spring's
            // does not, so the two stack positions give different frequencies.
            const double expected = std::sqrt((mass * g / kLength + kSpring) / mass) / (2 * pi);
            const double fn = fnOf(d);
            QVERIFY2(std::abs(fn - expected) < 1e-9 * expected,
                     qPrintable(QStringLiteral("axis %1: fn %2, expected %3")
                                    .arg(QString::fromUtf8(toString(axis).data()))
                                    .arg(fn, 0, 'g', 12)
                                    .arg(expected, 0, 'g', 12)));
        }
        QVERIFY(std::abs(fnOf(axisDesign(p, Axis::X)) - fnOf(axisDesign(p, Axis::Y))) > 1e-3);
    }

    void verticalAxisCarriesItsLoad() {
        const MultiAxisDesign p = project();
        const Design d = axisDesign(p, Axis::Z);
        const Model m = Model::build(d);
        // The balanced preload holds the supported weight: 47 kg·g.
        QVERIFY(m.balanced());
        QVERIFY(std::abs(m.balanced()->second - 47.0 * g) < 1e-9 * 47.0 * g);
        const double expected = std::sqrt(4000.0 / 47.0) / (2 * pi);
        QVERIFY(std::abs(fnOf(d) - expected) < 1e-9 * expected);
    }

    void sharedValuesReplaceTheAxisOwn() {
        MultiAxisDesign p = project();
        p.axes[Axis::X].design.gravity = 1.0;
        p.axes[Axis::X].design.title = "other";
        const Design d = axisDesign(p, Axis::X);
        QCOMPARE(d.gravity, g);
        QCOMPARE(d.title, std::string("stack"));
    }

    void ownStageMassOfASameAsAxis() {
        MultiAxisDesign p = project();
        p.axes[Axis::Y].stageMass = 2;
        QCOMPARE(supportedMass(p, Axis::X), 40.0 + 2.0 + 5.0);
        QCOMPARE(supportedMass(p, Axis::Z), 42.0);
    }

    void oneAxisProjectOfAnOldDesign() {
        Design d = pendulumAxis();
        d.payload.mass = 12;
        const MultiAxisDesign p = fromSingleDesign(d);
        QVERIFY(axesOf(p) == std::vector<Axis>{Axis::X});
        QVERIFY(axisDesign(p, Axis::X) == d);
        QVERIFY(singleAxisName(springAxis()) == Axis::Z);
        validateMultiAxis(p);
    }

    void validationNamesThePath() {
        QCOMPARE(errorPath(project()), QString());
        MultiAxisDesign p = project();
        p.stack = {Axis::X, Axis::Z};
        QCOMPARE(errorPath(p), QString("stack"));
        p.stack = {Axis::X, Axis::Z, Axis::Z};
        QCOMPARE(errorPath(p), QString("stack[2]"));
        p = project();
        p.axes.erase(Axis::Y);
        QCOMPARE(errorPath(p), QString("stack[2]")); // lists an axis the project lacks
        p = project();
        p.axes[Axis::X].stageMass = -1;
        QCOMPARE(errorPath(p), QString("axes.x.stage_mass"));
        p = project();
        p.axes[Axis::X].sameAs = Axis::Y; // x -> y -> x
        QCOMPARE(errorPath(p), QString("axes.x.same_as"));
        p = project();
        p.axes[Axis::Y].sameAs = Axis::Y;
        QCOMPARE(errorPath(p), QString("axes.y.same_as"));
        p = project();
        p.axes.erase(Axis::X);
        p.stack = {Axis::Z, Axis::Y};
        QCOMPARE(errorPath(p), QString("axes.y.same_as")); // names a missing axis
        p = project();
        p.axes.clear();
        p.stack.clear();
        QCOMPARE(errorPath(p), QString("axes"));
    }

    void summaryPerAxis() {
        MultiAxisDesign p = project();
        p.axes[Axis::Z].design.viscousDamping = 30;
        p.axes[Axis::Z].design.excitation.fMin = 0.3;
        const std::vector<AxisSummary> rows = summarizeProject(p);
        QCOMPARE(rows.size(), std::size_t(3));
        QVERIFY(rows[0].axis == Axis::Z && rows[1].axis == Axis::X && rows[2].axis == Axis::Y);
        const AxisSummary& z = rows[0];
        const double M = 47, K = 4000, c = 30;
        const double fn = std::sqrt(K / M) / (2 * pi);
        QVERIFY(z.fnHz && std::abs(*z.fnHz - fn) < 1e-9 * fn);
        QCOMPARE(z.supportedMassKg, M);
        QVERIFY(z.stability == StabilityClass::Stable);
        // T at the excitation frequency (f_min) from the closed form of a damped spring-mass.
        auto T = [&](double f) {
            const double w = 2 * pi * f;
            return std::sqrt((K * K + c * c * w * w) /
                             ((K - M * w * w) * (K - M * w * w) + c * c * w * w));
        };
        QCOMPARE(z.excitationHz, 0.3);
        QVERIFY(z.transmissibilityAtExcitation &&
                std::abs(*z.transmissibilityAtExcitation - T(0.3)) < 1e-12 * T(0.3));
        QVERIFY(z.isolationOnsetHz && std::abs(*z.isolationOnsetHz - std::sqrt(2.0) * fn) < 1e-9);
        // The peak against a fine scan of the closed form.
        double best = 0, bestF = 0;
        for (int i = 0; i <= 200000; ++i) {
            const double f = fn * (0.5 + i * 1e-5);
            if (T(f) > best)
                best = T(f), bestF = f;
        }
        QVERIFY(z.peakTransmissibility && std::abs(*z.peakTransmissibility - best) < 1e-8 * best);
        QVERIFY(z.peakFrequencyHz && std::abs(*z.peakFrequencyHz - bestF) < 2e-5 * fn);
        // Undamped axes: no finite peak, T(f_min) still defined.
        QVERIFY(!rows[1].peakTransmissibility && rows[1].transmissibilityAtExcitation);
    }

    void axisPrefixedPaths() {
        const AxisPath a = splitAxisPath("axes.z.added[0].stiffness");
        QVERIFY(a.axis == std::optional<Axis>(Axis::Z));
        QCOMPARE(a.path, std::string("added[0].stiffness"));
        const AxisPath b = splitAxisPath("added[0].stiffness");
        QVERIFY(!b.axis);
        QCOMPARE(b.path, std::string("added[0].stiffness"));
        QVERIFY_THROWS_EXCEPTION(DesignError, splitAxisPath("axes.w.added[0].stiffness"));
        QVERIFY_THROWS_EXCEPTION(DesignError, splitAxisPath("axes.x"));
    }
};

QTEST_APPLESS_MAIN(TestMultiAxis)
#include "test_multiaxis.moc"
