// The multi-axis form of the project file (SPEC §2, version 2: payload, stack, axes,
// stage_mass, same_as): the 3d-table example, round trips (v1 stays v1 byte for byte, v2
// open-save-open), a one-axis v2 file saved as version 1, unknown keys inside an axis, and the
// JSON paths of refused files.
#include "ProjectFile.h"
#include "model/Model.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace isolab;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray exampleBytes(const QString& name) {
    return readAll(QStringLiteral(ISOLAB_EXAMPLES_DIR "/") + name + ".isolab");
}

/// The 3d-table example with `edit` applied to its JSON object.
template <class F> QByteArray edited(F edit) {
    QJsonObject o = QJsonDocument::fromJson(exampleBytes("3d-table")).object();
    edit(o);
    return QJsonDocument(o).toJson();
}

QJsonObject axisOf(const QJsonObject& root, const char* axis) {
    return root.value("axes").toObject().value(axis).toObject();
}

void setAxis(QJsonObject& root, const char* axis, const QJsonObject& value) {
    QJsonObject axes = root.value("axes").toObject();
    axes.insert(axis, value);
    root.insert("axes", axes);
}

/// The refusal of `json`: "path: reason" without the file name, or "" when accepted.
QString refusal(const QByteArray& json) {
    try {
        ProjectFile::fromJson(json, "t.isolab");
    } catch (const ProjectFileError& e) {
        return e.path() + ": " + e.reason();
    }
    return {};
}

} // namespace

class TestMultiAxisFile : public QObject {
    Q_OBJECT
private slots:
    void readsTheExample() {
        const ProjectDocument doc = ProjectFile::read("example:3d-table");
        QVERIFY2(doc.warnings.isEmpty(), qPrintable(doc.warnings.join("; ")));
        QVERIFY(doc.multiAxis);
        const MultiAxisDesign& p = *doc.multiAxis;
        QCOMPARE(p.payloadMass, 50.0);
        QVERIFY(p.stack == (std::vector<Axis>{Axis::X, Axis::Y, Axis::Z}));
        QVERIFY(axesOf(p) == (std::vector<Axis>{Axis::Z, Axis::X, Axis::Y}));
        QVERIFY(p.axes.at(Axis::Y).sameAs == std::optional<Axis>(Axis::X));
        QVERIFY(p.axes.at(Axis::Y).stageMass == std::optional<double>(4.0));
        QVERIFY(p.axes.at(Axis::Z).design.payload.orientation == Orientation::Vertical);
        QVERIFY(p.axes.at(Axis::X).design.payload.orientation == Orientation::Horizontal);
        // z carries the payload, y also z's stage (3 kg), x also y's (4 kg).
        QCOMPARE(supportedMass(p, Axis::Z), 50.0);
        QCOMPARE(supportedMass(p, Axis::Y), 53.0);
        QCOMPARE(supportedMass(p, Axis::X), 57.0);
        // The document's one design is the first axis, z, with its supported mass.
        QVERIFY(doc.design == axisDesign(p, Axis::Z));
        QCOMPARE(doc.design.title, p.title);
    }

    void exampleSavesByteForByte() {
        const QByteArray file = exampleBytes("3d-table");
        QVERIFY(!file.isEmpty());
        const QByteArray saved = ProjectFile::toJson(ProjectFile::read("example:3d-table"));
        QCOMPARE(QString::fromUtf8(saved), QString::fromUtf8(file));
    }

    void versionTwoOpenSaveOpen() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ProjectDocument doc = ProjectFile::read("example:3d-table");
        doc.multiAxis->axes.at(Axis::X).design.added[0].numbers["stiffness"] = 480;
        doc.multiAxis->axes.at(Axis::Z).stageMass.reset();
        doc.view = QJsonObject{{"tab", "x"}};
        const QString path = dir.filePath("t.isolab");
        ProjectFile::write(path, doc);
        const ProjectDocument again = ProjectFile::read(path);
        QVERIFY(again.multiAxis);
        QVERIFY(*again.multiAxis == *doc.multiAxis);
        QCOMPARE(again.view, doc.view);
        QCOMPARE(ProjectFile::toJson(again), readAll(path));
        QCOMPARE(supportedMass(*again.multiAxis, Axis::X), 54.0); // z's stage now 0
        QVERIFY(readAll(path).contains("\"version\": 2"));
    }

    void versionOneStaysVersionOne() {
        for (const char* name : {"horizontal-pendulum", "horizontal-zero-length", "lacoste"}) {
            const QByteArray file = exampleBytes(name);
            const ProjectDocument doc = ProjectFile::fromJson(file, name);
            QVERIFY(!doc.multiAxis);
            QCOMPARE(ProjectFile::toJson(doc), file);
            QVERIFY(file.contains("\"version\": 1"));
        }
    }

    void oneAxisVersionTwoSavesAsVersionOne() {
        // The z axis of the example alone, in the multi-axis form without a stage mass.
        const QByteArray json = edited([](QJsonObject& o) {
            QJsonObject z = axisOf(o, "z");
            z.remove("stage_mass");
            o.insert("axes", QJsonObject{{"z", z}});
            o.insert("stack", QJsonArray{"z"});
        });
        const ProjectDocument doc = ProjectFile::fromJson(json, "one");
        QVERIFY(doc.multiAxis);
        const QByteArray saved = ProjectFile::toJson(doc);
        QVERIFY2(saved.contains("\"version\": 1") && !saved.contains("\"axes\""),
                 saved.constData());
        const ProjectDocument again = ProjectFile::fromJson(saved, "again");
        QVERIFY(!again.multiAxis);
        QVERIFY(again.design == doc.design);
        // With a stage mass it is still a multi-axis file (version 2).
        const QByteArray staged = edited([](QJsonObject& o) {
            o.insert("axes", QJsonObject{{"z", axisOf(o, "z")}});
            o.insert("stack", QJsonArray{"z"});
        });
        QVERIFY(ProjectFile::toJson(ProjectFile::fromJson(staged, "s")).contains("\"axes\""));
    }

    void unknownKeysInsideAnAxisAreKept() {
        const QByteArray json = edited([](QJsonObject& o) {
            QJsonObject x = axisOf(o, "x");
            x.insert("colour", "red");
            QJsonObject payload = x.value("payload").toObject();
            payload.insert("label", 7);
            x.insert("payload", payload);
            setAxis(o, "x", x);
            o.insert("project_note", "kept");
        });
        const ProjectDocument doc = ProjectFile::fromJson(json, "u");
        const QString warnings = doc.warnings.join("\n");
        QVERIFY2(warnings.contains("axes.x.colour: unknown key"), qPrintable(warnings));
        QVERIFY2(warnings.contains("axes.x.payload.label: unknown key"), qPrintable(warnings));
        QVERIFY2(warnings.contains("project_note: unknown key"), qPrintable(warnings));
        const QByteArray saved = ProjectFile::toJson(doc);
        const QJsonObject back = QJsonDocument::fromJson(saved).object();
        QCOMPARE(axisOf(back, "x").value("colour").toString(), QString("red"));
        QCOMPARE(axisOf(back, "x").value("payload").toObject().value("label").toInt(), 7);
        QCOMPARE(back.value("project_note").toString(), QString("kept"));
        QCOMPARE(ProjectFile::toJson(ProjectFile::fromJson(saved, "again")), saved);
    }

    void refusalsNameTheJsonPath_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("same_as cycle") << edited([](QJsonObject& o) {
            setAxis(o, "x", QJsonObject{{"same_as", "y"}});
        }) << "axes.x.same_as: same_as cycle: x -> y -> x";
        QTest::newRow("unknown axis")
            << edited([](QJsonObject& o) { setAxis(o, "q", axisOf(o, "z")); })
            << "axes.q: unknown axis \"q\"";
        QTest::newRow("stack lacks y") << edited([](QJsonObject& o) {
            o.insert("stack", QJsonArray{"x", "z"});
        }) << "stack: axis y is missing";
        QTest::newRow("stack twice") << edited([](QJsonObject& o) {
            o.insert("stack", QJsonArray{"z", "x", "y", "z"});
        }) << "stack[3]: axis z is listed twice";
        QTest::newRow("negative stage mass") << edited([](QJsonObject& o) {
            QJsonObject z = axisOf(o, "z");
            z.insert("stage_mass", -0.5);
            setAxis(o, "z", z);
        }) << "axes.z.stage_mass: must be zero or positive (kg), got -0.5";
        QTest::newRow("element inside an axis") << edited([](QJsonObject& o) {
            QJsonObject z = axisOf(o, "z");
            QJsonArray added = z.value("added").toArray();
            QJsonObject e = added[0].toObject();
            e.remove("span");
            added[0] = e;
            z.insert("added", added);
            setAxis(o, "z", z);
        }) << "axes.z.added[0].span: missing";
        QTest::newRow("shared mass") << edited([](QJsonObject& o) {
            o.insert("payload", QJsonObject{{"mass", -3}});
        }) << "payload.mass: must be positive";
    }
    void refusalsNameTheJsonPath() {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const QString got = refusal(json);
        QVERIFY2(got.startsWith(expected), qPrintable(got));
    }

    /// The model's own checks of an axis (a range beyond the pendulum length) name the axis.
    void modelChecksNameTheAxis() {
        const QByteArray json = edited([](QJsonObject& o) {
            QJsonObject x = axisOf(o, "x");
            x.insert("range", QJsonArray{-1.2, 1.2});
            setAxis(o, "x", x);
        });
        QVERIFY2(refusal(json).startsWith("axes.x.original[0].length: the design range"),
                 qPrintable(refusal(json)));
    }
};

QTEST_GUILESS_MAIN(TestMultiAxisFile)
#include "test_multiaxis_file.moc"
