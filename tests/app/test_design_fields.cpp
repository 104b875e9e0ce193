// The table of design-level fields (model/DesignFields.hpp) and its consumers: every row is
// written where its path says, read back to the same value, checked against its bound with an
// error naming its path, and addressed by ParamPath. The rows are iterated, so a new row is
// tested without a new test.
#include "ParameterInfo.h"
#include "ProjectFile.h"
#include "model/DesignFields.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <algorithm>
#include <functional>
#include <set>

using namespace isolab;

namespace {

/// A design in which every conditional field is in use: a rotation (arm), ratchet re-centring
/// (step), a force excitation (kind, force) and a random excitation (duration, seed).
Design richDesign() {
    Design d;
    d.title = "Every field";
    d.description = "Rotation, ratchet, force and random excitation";
    d.payload.mass = 80;
    d.payload.coordinate = Coordinate::Rotation;
    d.payload.arm = 0.5;
    d.gravity = 9.81;
    d.viscousDamping = 5;
    ElementData spring;
    spring.type = "linear_spring";
    spring.numbers["stiffness"] = 1000;
    d.original.push_back(spring);
    d.recenter.mode = RecenterMode::Ratchet;
    d.recenter.step = 0.004;
    d.range = {-0.05, 0.05};
    d.operatingPoint = 0;
    d.excitation.kind = ExcitationKind::Force;
    d.excitation.force = 10;
    d.excitation.harmonics = 9;
    RandomExcitation r;
    r.psd = {{{1.0, 0.1}}, {{10.0, 0.1}}};
    r.duration = 60;
    r.seed = 7;
    d.excitation.random = r;
    return d;
}

/// A value for the field that differs from the current one and keeps `d` valid.
void changeValue(const DesignField& f, Design& d) {
    switch (f.kind) {
    case FieldKind::Text: *f.text(d) = "x " + *f.text(d) + " \"quoted\" é"; break;
    case FieldKind::Choice: f.set(d, double((int(f.get(d)) + 1) % int(f.choices.size()))); break;
    case FieldKind::Integer: f.set(d, f.get(d) + 1); break;
    case FieldKind::Number: {
        const double v = f.get(d);
        f.set(d, v != 0 ? v * 1.1 : 0.1 * d.range[1]);
        break;
    }
    }
}

/// Makes `f` apply to `d` by trying the values of the choice fields (e.g. the amplitude needs
/// a base excitation).
void makeApply(const DesignField& f, Design& d) {
    for (const DesignField& c : designFields()) {
        if (f.appliesTo(d))
            return;
        if (c.kind != FieldKind::Choice)
            continue;
        for (std::size_t i = 0; i < c.choices.size() && !f.appliesTo(d); ++i) {
            Design copy = d;
            c.set(copy, double(i));
            if (f.appliesTo(copy))
                d = copy;
        }
    }
}

/// The JSON value at a field's path in a written file (undefined when it is not there).
QJsonValue valueAt(const QJsonObject& root, const DesignField& f) {
    QJsonValue v = root;
    const QString path = QString::fromLatin1(f.path);
    for (const QString& part : path.split('.')) {
        const QString key = part.section('[', 0, 0);
        v = v.toObject().value(key);
        if (part.contains('['))
            v = v.toArray().at(f.index());
    }
    return v;
}

/// Sets the JSON value at a field's path.
void setAt(QJsonObject& root, const DesignField& f, const QJsonValue& value) {
    const QStringList parts = QString::fromLatin1(f.path).split('.');
    std::function<void(QJsonObject&, int)> go = [&](QJsonObject& o, int i) {
        const QString key = parts[i].section('[', 0, 0);
        if (i + 1 < parts.size()) {
            QJsonObject child = o.value(key).toObject();
            go(child, i + 1);
            o.insert(key, child);
        } else if (parts[i].contains('[')) {
            QJsonArray a = o.value(key).toArray();
            a[f.index()] = value;
            o.insert(key, a);
        } else {
            o.insert(key, value);
        }
    };
    go(root, 0);
}

QJsonObject written(const Design& d) {
    ProjectDocument doc;
    doc.design = d;
    return QJsonDocument::fromJson(ProjectFile::toJson(doc)).object();
}

Design readBack(const Design& d, QStringList* warnings = nullptr) {
    ProjectDocument doc;
    doc.design = d;
    const ProjectDocument back = ProjectFile::fromJson(ProjectFile::toJson(doc), "again");
    if (warnings)
        *warnings = back.warnings;
    return back.design;
}

/// One data row ("path") per field of the table that `keep` accepts.
void fieldRows(const std::function<bool(const DesignField&)>& keep) {
    QTest::addColumn<QString>("path");
    for (const DesignField& f : designFields())
        if (keep(f))
            QTest::newRow(f.path) << QString::fromLatin1(f.path);
}

/// The path and message validateDesignValues reports ("" when the design passes).
std::pair<std::string, std::string> designError(const Design& d) {
    try {
        validateDesignValues(d);
    } catch (const DesignError& e) {
        return {e.path(), e.message()};
    }
    return {};
}

} // namespace

class TestDesignFields : public QObject {
    Q_OBJECT
private slots:
    void richDesignIsValid() {
        const Design d = richDesign();
        validateDesignValues(d);
        (void)Model::build(d);
        for (const DesignField& f : designFields())
            QVERIFY2(f.existsIn(d) && f.writtenFor(d), f.path);
    }

    void pathsAreUniqueAndEveryTopKeyIsInTheFileLayout() {
        std::set<std::string> paths;
        std::set<std::string> top(fileTopLevelKeys().begin(), fileTopLevelKeys().end());
        for (const DesignField& f : designFields()) {
            QVERIFY2(paths.insert(f.path).second, f.path);
            // A section the layout does not list would be neither written nor read.
            QVERIFY2(top.count(topKey(f.path)), f.path);
            QVERIFY2(holdsDesignFields(topKey(f.path)), f.path);
            QVERIFY2(*f.label, f.path);
            QVERIFY2(f.version >= 1 && f.version <= ProjectFile::currentVersion(), f.path);
            if (f.kind == FieldKind::Choice)
                QVERIFY2(f.choices.size() >= 2 && f.get && f.set, f.path);
            else if (f.kind == FieldKind::Text)
                QVERIFY2(f.text, f.path);
            else
                QVERIFY2(f.get && f.set, f.path);
            QCOMPARE(findDesignField(f.path), &f);
        }
        QVERIFY(!findDesignField("payload.colour"));
    }

    // Every row, changed from its value, is written at its path and read back unchanged.
    void everyFieldRoundTrips_data() { fieldRows([](const DesignField&) { return true; }); }
    void everyFieldRoundTrips() {
        QFETCH(QString, path);
        const DesignField& f = designField(path.toStdString());
        Design d = richDesign();
        changeValue(f, d);
        validateDesignValues(d);

        // Written where the path says, as the value of the design (the writer has the field).
        const QJsonValue v = valueAt(written(d), f);
        switch (f.kind) {
        case FieldKind::Text: QCOMPARE(v.toString().toStdString(), *f.text(d)); break;
        case FieldKind::Choice: QCOMPARE(v.toString().toStdString(), f.choiceText(d)); break;
        default: QVERIFY2(v.isDouble(), f.path); QCOMPARE(v.toDouble(), f.get(d));
        }

        // Read back to the same design, without an "unknown key" (the reader has the field).
        QStringList warnings;
        const Design back = readBack(d, &warnings);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join("; ")));
        QVERIFY(back == d);
        if (f.kind == FieldKind::Text)
            QCOMPARE(*f.text(const_cast<Design&>(back)), *f.text(d));
        else
            QCOMPARE(f.get(back), f.get(d));
    }

    // A field the writer leaves out (e.g. the arm of a translation at its default) is read as
    // the default: reading an absent key must not change the design.
    void omittedFieldsReadAsTheirDefault() {
        Design d; // defaults: translation, no ratchet, base excitation, no random part
        ElementData spring;
        spring.type = "linear_spring";
        spring.numbers["stiffness"] = 1000;
        d.original.push_back(spring);
        const QJsonObject json = written(d);
        QCOMPARE(json.value("version").toInt(), 1); // no version-2 field in use
        QVERIFY(readBack(d) == d);
        QCOMPARE(written(richDesign()).value("version").toInt(), 2);
    }

    // Each bound gives an error naming the JSON path, in validation and when reading a file.
    void everyBoundNamesItsPath_data() {
        fieldRows([](const DesignField& f) { return f.bound != Bound::Any; });
    }
    void everyBoundNamesItsPath() {
        QFETCH(QString, path);
        const DesignField& f = designField(path.toStdString());
        Design d = richDesign();
        makeApply(f, d);
        QVERIFY2(f.appliesTo(d), f.path);
        const double bad = f.bound == Bound::Positive ? 0.0 : f.bound == Bound::NonNegative ? -1.0 : 0.5;
        const std::string expected = boundProblem(f, bad);
        QVERIFY(!expected.empty());

        QJsonObject json = written(d);
        setAt(json, f, bad);
        try {
            ProjectFile::fromJson(QJsonDocument(json).toJson(), "bad.isolab");
            QFAIL("accepted");
        } catch (const ProjectFileError& e) {
            QCOMPARE(e.path(), path);
            QCOMPARE(e.reason(), QString::fromStdString(expected));
        }

        if (f.kind == FieldKind::Number) { // an Integer cannot hold the value in a Design
            f.set(d, bad);
            const auto [where, why] = designError(d);
            QCOMPARE(QString::fromStdString(where), path);
            QCOMPARE(why, expected);
        }
    }

    void relationsNameTheirPath() {
        Design d = richDesign();
        d.excitation.fMax = d.excitation.fMin / 2;
        QCOMPARE(designError(d), std::make_pair(std::string("excitation.f_max"),
                                                std::string("must be above f_min (0.2), got 0.1")));
        d = richDesign();
        d.range = {0.05, -0.05};
        QCOMPARE(designError(d).first, std::string("range"));
        d = richDesign();
        d.operatingPoint = 0.06;
        QCOMPARE(designError(d).first, std::string("operating_point"));
        d = richDesign();
        d.excitation.random->duration = 4000;
        QCOMPARE(designError(d), std::make_pair(std::string("excitation.random.duration"),
                                                std::string("at most one hour (3600 s), got 4000")));
        d = richDesign();
        d.excitation.points = 1;
        QCOMPARE(designError(d).first, std::string("excitation.points"));
        QCOMPARE(designError(richDesign()), std::make_pair(std::string(), std::string()));
    }

    void enumStringsAreTheChoices() {
        const auto& c = designField("payload.coordinate");
        QCOMPARE(std::string(toString(Coordinate::Rotation)), std::string(c.choices[1]));
        QCOMPARE(choiceIndex(c, "rotation"), std::optional<int>(1));
        QCOMPARE(choiceIndex(c, "diagonal"), std::optional<int>());
        QCOMPARE(std::string(toString(Orientation::Horizontal)), std::string("horizontal"));
        QCOMPARE(std::string(toString(ExcitationKind::Force)), std::string("force"));
        QCOMPARE(std::string(toString(RecenterMode::Continuous)), std::string("continuous"));
    }

    // ParamPath addresses every numeric field through the table; the names come from it too.
    void paramPathUsesTheTable() {
        Design d = richDesign();
        const auto paths = parameterPaths(d);
        for (const DesignField& f : designFields()) {
            if (f.kind != FieldKind::Number)
                continue;
            QCOMPARE(getParameter(d, f.path), f.get(d));
            setParameter(d, f.path, f.get(d) * 1.5);
            QCOMPARE(getParameter(d, f.path), f.get(d));
            const ParameterDescription p = describeParameter(d, f.path);
            QCOMPARE(p.label, std::string(f.label));
            QCOMPARE(p.inQUnits, f.inQUnits);
            QVERIFY(p.element.empty());
            QCOMPARE(std::count(paths.begin(), paths.end(), f.path) == 1, f.sweep && f.appliesTo(d));
            QVERIFY(!isBalanced(d, f.path));
            QVERIFY_THROWS_EXCEPTION(DesignError, setBalance(d, f.path));
        }
        Design plain = richDesign();
        plain.excitation.random.reset();
        QVERIFY_THROWS_EXCEPTION(DesignError, getParameter(plain, "excitation.random.duration"));
        QVERIFY_THROWS_EXCEPTION(DesignError, getParameter(plain, "excitation.points"));
    }

    // widgets/ParameterInfo names a parameter from core's description, in display units.
    void parameterInfoComesFromCore() {
        const Design d = richDesign();
        const ParameterInfo mass = parameterInfo(d, "payload.mass");
        QCOMPARE(mass.title(), QStringLiteral("Payload mass (kg)"));
        QCOMPARE(parameterInfo(d, "damping.viscous").unit.symbol, QStringLiteral("N·m·s/rad"));
        QCOMPARE(parameterInfo(d, "excitation.f_max").unit.symbol, QStringLiteral("Hz"));
        QCOMPARE(parameterInfo(d, "operating_point").unit.symbol, QStringLiteral("°")); // q units
        const ParameterDescription k = describeParameter(d, "original[0].stiffness");
        QCOMPARE(parameterInfo(d, "original[0].stiffness").name,
                 QString::fromStdString(k.element + " · " + k.label));
        QCOMPARE(parameterInfo(d, "no.such").name, QStringLiteral("no.such"));
        QCOMPARE(fieldText(designField("payload.coordinate"), d), QStringLiteral("rotation"));
        QCOMPARE(fieldText(designField("excitation.random.seed"), d), QStringLiteral("7"));
    }
};

QTEST_GUILESS_MAIN(TestDesignFields)
#include "test_design_fields.moc"
