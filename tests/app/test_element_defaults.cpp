// New elements are valid in the design they are added to: every catalogue type added to every
// bundled example builds (core/model/ElementDefaults), and the scaling keeps the physics: a
// scaled element's force at f·q is w times the default's force at q.
#include "ProjectFile.h"
#include "model/Catalogue.hpp"
#include "model/ElementDefaults.hpp"
#include "model/Model.hpp"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;

class TestElementDefaults : public QObject {
    Q_OBJECT
    static bool builds(const Design& d, QString* why) {
        try {
            Model::build(d);
            return true;
        } catch (const DesignError& e) {
            *why = QString::fromStdString(e.what());
            return false;
        }
    }
    /// Whether the type can exist with the design's coordinate at all (a zero-length spring
    /// needs a rotation): its own factory says so with a ".type" error.
    static bool fitsCoordinate(const ElementType& t, const Design& d) {
        ElementContext ctx;
        ctx.coordinate = d.payload.coordinate;
        ctx.orientation = d.payload.orientation;
        ElementData e = defaultElement(t.type);
        for (const auto& key : e.balance)
            e.numbers[key] = 1.0;
        e.balance.clear();
        try {
            makeElement(e, ctx, "e");
        } catch (const DesignError& err) {
            return err.path() != "e.type";
        }
        return true;
    }
    static bool allowed(const ElementType& t, bool added) {
        return t.role == Role::Either || (t.role == Role::Added) == added;
    }
private slots:
    void everyTypeIsValidInEveryExample() {
        int checked = 0, wrongCoordinate = 0;
        for (const QString& name : ProjectFile::exampleNames()) {
            const Design d = ProjectFile::read("example:" + name).design;
            QString why;
            QVERIFY2(builds(d, &why), qPrintable(name + ": " + why));
            for (const ElementType& t : elementCatalogue())
                for (const bool added : {false, true}) {
                    if (!allowed(t, added))
                        continue;
                    Design with = d;
                    (added ? with.added : with.original)
                        .push_back(defaultElementFor(t.type, d, added));
                    if (!fitsCoordinate(t, d)) {
                        // The type itself does not fit the coordinate (a zero-length spring
                        // needs a rotation): no parameter values could make it valid.
                        ++wrongCoordinate;
                        continue;
                    }
                    QVERIFY2(builds(with, &why),
                             qPrintable(QString("%1 + %2 (%3): %4")
                                            .arg(name, QString::fromStdString(t.type),
                                                 added ? "added" : "original", why)));
                    ++checked;
                }
        }
        QVERIFY(checked > 100);
        QVERIFY(wrongCoordinate <= 2 * ProjectFile::exampleNames().size()); // one type per example
    }

    void unscaledDefaultsWereInvalid() {
        // What the issue saw: the catalogue's magnets (30 mm gap), Euler spring and force table
        // (±50 mm) do not build in driver-seat's ±60 mm range; the scaled ones do.
        const Design d = ProjectFile::read("example:driver-seat").design;
        for (const char* type : {"magnets", "force_table"}) {
            Design raw = d;
            raw.added.push_back(defaultElement(type));
            QString why;
            QVERIFY2(!builds(raw, &why), type);
            Design scaled = d;
            scaled.added.push_back(defaultElementFor(type, d, true));
            QVERIFY2(builds(scaled, &why), qPrintable(why));
        }
        const ElementData m = defaultElementFor("magnets", d, true);
        QVERIFY(m.number("gap") > 0.06);
        const ElementData table = defaultElementFor("force_table", d, true);
        QVERIFY(table.points.front()[0] < -0.06 && table.points.back()[0] > 0.06);
    }

    // A new air spring beside the balanced one got pressure 0, which its "> 0" bound refuses.
    void droppedBalanceTakesTheDefault() {
        const Design d = ProjectFile::read("example:air-spring").design; // balanced pressure
        const ElementData a = defaultElementFor("air_spring", d, false);
        QVERIFY(a.balance.empty());
        QVERIFY2(a.number("pressure") > 0, qPrintable(QString::number(a.number("pressure"))));
        Design with = d;
        with.original.push_back(a);
        QString why;
        QVERIFY2(builds(with, &why), qPrintable(why));
    }
    // File ▸ New: valid, its payload balanced on the spring, fn = √(k/m)/2π.
    void starterDesignBuilds() {
        const Model m = Model::build(starterDesign("New design"));
        QCOMPARE(m.design().title, std::string("New design"));
        QVERIFY(std::abs(m.eval(Group::Total, 0.0).F) < 1e-9);
        const double fn = std::sqrt(m.eval(Group::Total, 0.0).K / m.inertia(0.0)) / (2 * std::numbers::pi);
        QVERIFY(std::abs(fn - std::sqrt(5000.0 / 50.0) / (2 * std::numbers::pi)) < 1e-12);
    }
    void balanceIsDroppedWhenTheDesignHasOne() {
        const Design d = ProjectFile::read("example:driver-seat").design; // balanced preload
        const ElementData s = defaultElementFor("linear_spring", d, false);
        QVERIFY(s.balance.empty());
        Design free = d;
        free.original.clear();
        QVERIFY(!defaultElementFor("linear_spring", free, false).balance.empty());
        QVERIFY(defaultElementFor("linear_spring", free, true).balance.empty());
    }

    void scalingKeepsForcesProportional() {
        // Independent of the scaling table: F_scaled(f q) = w F_default(q) for every element
        // whose parameters all have a physical quantity (not a user formula), with the payload
        // weight scaled by w too (a pendulum's force is the payload's weight).
        const double f = 1.7, w = 3.2;
        int compared = 0;
        for (const ElementType& t : elementCatalogue()) {
            if (t.extra == ElementExtra::Expression)
                continue;
            ElementData e = defaultElement(t.type);
            for (const auto& key : e.balance)
                e.numbers[key] = 100.0;
            e.balance.clear();
            ElementContext ctx;
            ctx.mass = 80;
            ElementContext scaledCtx = ctx;
            scaledCtx.mass *= w;
            ElementPtr a, b;
            try {
                a = makeElement(e, ctx, "e");
                b = makeElement(scaleElementDefaults(e, f, w), scaledCtx, "e");
            } catch (const DesignError&) {
                continue; // needs another coordinate (zero-length spring): not comparable here
            }
            const Domain dom = a->domain();
            for (const double q : {-0.02, 0.004, 0.015, 0.03}) {
                if (!(q > dom.lo && q < dom.hi))
                    continue;
                const double fa = a->energy(Jet2::variable(q)).c[1];
                const double fb = b->energy(Jet2::variable(f * q)).c[1];
                QVERIFY2(std::abs(fb - w * fa) <= 1e-8 * (std::abs(w * fa) + 1e-9),
                         qPrintable(QString("%1 at %2: %3 vs %4")
                                        .arg(QString::fromStdString(t.type))
                                        .arg(q)
                                        .arg(fb)
                                        .arg(w * fa)));
                ++compared;
            }
        }
        QVERIFY(compared >= 30);
    }
};

QTEST_GUILESS_MAIN(TestElementDefaults)
#include "test_element_defaults.moc"
