// Every element type of SPEC §1.1: derivatives against numerical differences of its own
// energy, jets against doubles; bad input names element and parameter.
#include "ElementTestSupport.h"

using namespace isolab;
using namespace isolab::elementtest;

class TestElementsCatalogue : public QObject {
    Q_OBJECT
private slots:
    void everyTypeDerivativesAgree() {
        QCOMPARE(elementCatalogue().size(), std::size_t(12));
        for (const auto& type : elementCatalogue()) {
            const bool rot = type.type == "zero_length_spring";
            const ElementContext ctx = rot ? rotation() : translation();
            const ElementPtr el = makeElement(buildable(type.type), ctx, "original[0]");
            const Domain dom = el->domain();
            const double r = rot ? 0.5 : 0.03;
            const double a = std::max(-r, dom.lo), b = std::min(r, dom.hi);
            const double w = b - a;
            checkDerivatives(*el, points(a + 0.1 * w, b - 0.1 * w), r * 3e-3,
                             QString::fromStdString(type.type), type.type == "expression");
        }
        // The same in rotation for the elements that change form there.
        for (const char* t : {"pendulum", "inverted_pendulum", "linear_spring"}) {
            const ElementPtr el = makeElement(buildable(t), rotation(), "original[0]");
            checkDerivatives(*el, points(-0.8, 0.8), 1e-3, QString(t) + " (rotation)");
        }
    }

    void badInputNamesElementAndParameter() {
        // A fixed preload: with a "balance" parameter the model's balance search would report
        // its own failure instead of the element's error.
        Design d = baseDesign();
        ElementData spring = buildable("linear_spring");
        d.original.push_back(spring);
        auto with = [&](ElementData e) {
            Design r = d;
            r.added = {e};
            return r;
        };
        // Non-physical parameters.
        ElementData ip = defaultElement("inverted_pendulum");
        ip.numbers["length"] = 0;
        expectError(with(ip), "added[0].length");
        ip = defaultElement("inverted_pendulum");
        ip.numbers["mass"] = -1;
        expectError(with(ip), "added[0].mass");
        ElementData ob = defaultElement("oblique_springs");
        ob.numbers["stiffness"] = std::nan("");
        expectError(with(ob), "added[0].stiffness");
        ElementData eu = defaultElement("euler_spring");
        eu.numbers["flexural_rigidity"] = -0.5;
        expectError(with(eu), "added[0].flexural_rigidity");
        eu = defaultElement("euler_spring");
        eu.numbers["length"] = 0.01;
        eu.numbers["precompression"] = 0.05; // beyond 2L
        expectError(with(eu), "added[0].precompression");
        // A range reaching a singularity.
        ElementData pe = defaultElement("pendulum");
        pe.numbers["length"] = 0.015; // |q| reaches l inside ±0.02
        {
            Design r = d;
            r.payload.orientation = Orientation::Horizontal;
            r.original = {pe};
            expectError(r, "original[0].length");
        }
        ElementData mg = defaultElement("magnets");
        mg.numbers["gap"] = 0.015;
        expectError(with(mg), "added[0].gap");
        eu = defaultElement("euler_spring");
        eu.numbers["precompression"] = 0.01; // the column straightens at q = 0.01 < 0.02
        expectError(with(eu), "added[0].precompression");
        // Tables.
        ElementData ft;
        ft.type = "force_table";
        ft.points = {{-0.05, -1}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.05, -1}, {0.0, 0}, {0.0, 0.5}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.05, -1}, {0.0, std::nan("")}, {0.05, 1}};
        expectError(with(ft), "added[0].points");
        ft.points = {{-0.01, -1}, {0.0, 0}, {0.01, 1}};
        expectError(with(ft), "added[0].points"); // range ±0.02 outside the table
        // Series: child count and a child's parameter.
        ElementData se = defaultElement("series");
        se.children.pop_back();
        expectError(with(se), "added[0].elements");
        se = defaultElement("series");
        se.children[1] = defaultElement("oblique_springs");
        se.children[1].numbers["span"] = -0.06;
        expectError(with(se), "added[0].elements[1].span");
        // LaCoste needs a rotation coordinate.
        expectError(with(defaultElement("zero_length_spring")), "added[0].type");
    }
};

QTEST_APPLESS_MAIN(TestElementsCatalogue)
#include "test_elements_catalogue.moc"
