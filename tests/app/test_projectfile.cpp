// ProjectFile: the .isolab format of SPEC §2 (read, validate, migrate, write, examples).
#include "PointsCsv.h"
#include "ProjectFile.h"
#include "model/Model.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

using namespace isolab;

namespace {

QString data(const QString& name) { return QStringLiteral(ISOLAB_TEST_DATA "/") + name; }

QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

/// The message of the error reading `path`, or "" when it reads fine.
QString errorOf(const QString& path) {
    try {
        ProjectFile::read(path);
    } catch (const ProjectFileError& e) {
        return e.message();
    }
    return {};
}

} // namespace

class TestProjectFile : public QObject {
    Q_OBJECT
private slots:
    void readsTheSpecExample() {
        const ProjectDocument doc = ProjectFile::read("example:driver-seat");
        const Design& d = doc.design;
        QCOMPARE(doc.sourceName, QString("example:driver-seat"));
        QVERIFY(doc.warnings.isEmpty());
        QCOMPARE(d.payload.mass, 80.0);
        QCOMPARE(d.viscousDamping, 60.0);
        QCOMPARE(d.original.size(), std::size_t(1));
        QCOMPARE(d.original[0].type, std::string("linear_spring"));
        QCOMPARE(d.original[0].name, std::string("seat spring"));
        QVERIFY(d.original[0].balance.count("preload"));
        QCOMPARE(d.added[0].number("span"), 0.0602);
        QCOMPARE(d.added[0].number("count"), 2.0);
        QCOMPARE(d.range[0], -0.06);
        QCOMPARE(d.excitation.points, 200);
        QCOMPARE(ProjectFile::defaultExample(), QString("driver-seat"));
    }

    void everyExampleRoundTripsByteStable_data() {
        QTest::addColumn<QString>("name");
        for (const QString& n : ProjectFile::exampleNames())
            QTest::newRow(qPrintable(n)) << n;
    }
    void everyExampleRoundTripsByteStable() {
        QFETCH(QString, name);
        ProjectDocument a;
        try {
            a = ProjectFile::read("example:" + name);
        } catch (const ProjectFileError& e) {
            QFAIL(qPrintable(e.message()));
        }
        QVERIFY2(a.warnings.isEmpty(), qPrintable(a.warnings.join("; ")));
        QVERIFY2(!a.design.title.empty(), "an example has a title");
        QVERIFY2(!a.design.description.empty(), "an example has a description");
        const QByteArray first = ProjectFile::toJson(a);
        const ProjectDocument b = ProjectFile::fromJson(first, "round trip");
        QVERIFY(a.design == b.design);
        QCOMPARE(b.view, a.view);
        QCOMPARE(ProjectFile::toJson(b), first);
        // The shipped file is already in the canonical layout.
        QCOMPARE(QString::fromUtf8(readAll(QStringLiteral(ISOLAB_EXAMPLES_DIR "/") + name +
                                           ".isolab")),
                 QString::fromUtf8(first));
    }

    void examplesAreListedWithTitles() {
        const QStringList names = ProjectFile::exampleNames();
        QVERIFY(names.contains("driver-seat"));
        QCOMPARE(names.first(), QString("driver-seat"));
        for (const auto& n : names)
            QVERIFY2(!ProjectFile::exampleTitle(n).isEmpty(), qPrintable(n));
        QVERIFY(ProjectFile::exampleTitle("no-such-example").isEmpty());
        QVERIFY(errorOf("example:no-such-example").contains("no bundled example"));
    }

    void writerKeepsKeyOrderOfSpec() {
        const QByteArray out = ProjectFile::toJson(ProjectFile::read("example:driver-seat"));
        const QStringList order = {"\"format\"",  "\"version\"",        "\"title\"",
                                   "\"payload\"", "\"gravity\"",        "\"damping\"",
                                   "\"original\"", "\"added\"",         "\"added_recenter\"",
                                   "\"operating_point\"", "\"range\"", "\"excitation\"",
                                   "\"view\""};
        qsizetype at = -1;
        for (const auto& k : order) {
            const qsizetype i = out.indexOf(k.toUtf8());
            QVERIFY2(i > at, qPrintable(k));
            at = i;
        }
        QVERIFY(out.contains("\"preload\": \"balance\""));
        QVERIFY(QJsonDocument::fromJson(out).isObject());
    }

    // One test per class of validation message; each names the JSON path.
    void malformedFilesNameThePath_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("reason");
        auto row = [](const char* f, const char* p, const char* r) {
            QTest::newRow(f) << QString(f) << QString(p) << QString(r);
        };
        row("bad-number-is-text.isolab", "added[0].stiffness", "expected a number, got \"abc\"");
        row("bad-negative-mass.isolab", "payload.mass", "must be positive");
        row("bad-nan-literal.isolab", "added[0].stiffness", "invalid JSON");
        row("bad-infinite.isolab", "added[0].stiffness", "");
        row("bad-missing-parameter.isolab", "added[0].span", "missing parameter");
        row("bad-unknown-type.isolab", "original[0].type", "unknown element type \"coil_spring\"");
        row("bad-range-excludes-operating-point.isolab", "operating_point", "inside range");
        row("bad-wrong-format.isolab", "format", "not an Isolab project");
        row("bad-newer-version.isolab", "version", "newer than this program");
        row("bad-excitation-kind.isolab", "excitation.kind", "expected one of base, force");
        row("bad-force-missing.isolab", "excitation.force", "must be positive for a force excitation");
        row("bad-balance-not-allowed.isolab", "original[0].stiffness", "\"balance\" is not allowed");
        row("bad-range-reversed.isolab", "range", "min < max");
        row("bad-range-one-value.isolab", "range", "expected [min, max]");
        row("bad-negative-damping.isolab", "damping.viscous", "must not be negative");
        row("bad-bad-coordinate.isolab", "payload.coordinate", "expected one of translation");
        row("bad-count-not-whole.isolab", "added[0].count", "whole number");
        row("bad-negative-stiffness.isolab", "original[0].stiffness", "must not be negative");
        row("bad-element-not-object.isolab", "added[0]", "expected an object");
        row("bad-enabled-not-bool.isolab", "original[0].enabled", "expected true or false");
        row("bad-points-not-whole.isolab", "excitation.points", "whole number");
        row("bad-missing-mass.isolab", "payload.mass", "missing");
        row("bad-bad-choice.isolab", "added[0].arrangement", "expected one of attract, repel");
        row("bad-range-beyond-pendulum.isolab", "original[0].length", "singularity");
        row("bad-series-one-element.isolab", "added[0].elements", "exactly two");
        row("bad-table-not-increasing.isolab", "added[0].points[2][0]", "must increase");
        row("bad-table-csv-missing.isolab", "added[0].points", "cannot read the CSV file");
        row("bad-gravity-text.isolab", "gravity", "expected a number, got \"9.81\"");
        row("bad-mode-unknown.isolab", "added_recenter.mode", "expected one of none");
        row("bad-not-json.isolab", "payload", "invalid JSON at line 4");
    }
    void malformedFilesNameThePath() {
        QFETCH(QString, file);
        QFETCH(QString, path);
        QFETCH(QString, reason);
        const QString msg = errorOf(data(file));
        QVERIFY2(!msg.isEmpty(), qPrintable(file + " was accepted"));
        QVERIFY2(!msg.contains('\n'), qPrintable(msg));
        QVERIFY2(msg.startsWith(data(file) + ": "), qPrintable(msg)); // names the file
        QVERIFY2(msg.contains(": " + path + ": "), qPrintable(msg));  // then the JSON path
        QVERIFY2(msg.contains(reason), qPrintable(msg));
        try {
            ProjectFile::read(data(file));
        } catch (const ProjectFileError& e) {
            QCOMPARE(e.path(), path);
            QCOMPARE(e.file(), data(file));
        }
    }
    void thereAreAtLeastFifteenMalformedFiles() {
        const QStringList bad =
            QDir(ISOLAB_TEST_DATA).entryList({"bad-*.isolab"}, QDir::Files);
        QVERIFY2(bad.size() >= 15, qPrintable(QString::number(bad.size())));
    }
    void exactMessageForTextNumber() {
        QCOMPARE(errorOf(data("bad-number-is-text.isolab")),
                 data("bad-number-is-text.isolab") +
                     ": added[0].stiffness: expected a number, got \"abc\"");
    }

    void unknownKeysAreKeptAndWarned() {
        const ProjectDocument doc = ProjectFile::read(data("unknown-keys.isolab"));
        QCOMPARE(doc.warnings.size(), 3);
        const QString all = doc.warnings.join("\n");
        QVERIFY2(all.contains("color: unknown key"), qPrintable(all));
        QVERIFY2(all.contains("payload.seat_color: unknown key"), qPrintable(all));
        QVERIFY2(all.contains("added[0].supplier: unknown key"), qPrintable(all));
        const QByteArray out = ProjectFile::toJson(doc);
        QVERIFY(out.contains("\"color\": \"teal\""));
        QVERIFY(out.contains("\"seat_color\": \"black\""));
        QVERIFY(out.contains("\"supplier\": {\"name\": \"ACME\", \"part\": [1, 2, 3]}"));
        const ProjectDocument again = ProjectFile::fromJson(out, "again");
        QVERIFY(again.design == doc.design);
        QCOMPARE(again.warnings.size(), 3);
        QCOMPARE(ProjectFile::toJson(again), out);
        // The kept values are the file's values.
        const QJsonObject o = QJsonDocument::fromJson(out).object();
        QCOMPARE(o.value("payload").toObject().value("seat_color").toString(), QString("black"));
        QCOMPARE(o.value("added").toArray()[0].toObject().value("supplier").toObject()
                     .value("part").toArray().size(), 3);
    }

    void versionZeroIsMigrated() {
        const ProjectDocument old = ProjectFile::read(data("version-0.isolab"));
        QCOMPARE(old.warnings.size(), 1);
        QVERIFY2(old.warnings[0].contains("migrated from format version 0 to 1"),
                 qPrintable(old.warnings[0]));
        QCOMPARE(old.design.viscousDamping, 60.0);
        QCOMPARE(old.design.original[0].type, std::string("linear_spring"));
        QCOMPARE(old.design.added[0].type, std::string("oblique_springs"));
        const QByteArray out = ProjectFile::toJson(old);
        QVERIFY(out.contains("\"version\": 1"));
        QVERIFY(out.contains("\"damping\": {\"viscous\": 60}"));
        QVERIFY(!out.contains("\"recenter\""));
        QVERIFY(!out.contains("\"kind\""));
        const ProjectDocument now = ProjectFile::fromJson(out, "migrated");
        QVERIFY(now.warnings.isEmpty());
        QVERIFY(now.design == old.design);
        // The same design as the version-1 spec example (title aside).
        Design spec = ProjectFile::read("example:driver-seat").design;
        spec.title = now.design.title;
        spec.description = now.design.description;
        spec.original[0].name = now.design.original[0].name;
        spec.added[0].name = now.design.added[0].name;
        spec.excitation.random.reset(); // the example's version-2 floor spectrum
        QVERIFY(spec == now.design);
    }

    void forceExcitationIsVersionTwoOnlyWhenUsed() {
        // excitation.kind/force make a file version 2; without them it stays version 1.
        ProjectDocument doc = ProjectFile::read("example:machine-mount");
        QCOMPARE(doc.design.excitation.kind, ExcitationKind::Force);
        QCOMPARE(doc.design.excitation.force, 50.0);
        QVERIFY(doc.warnings.isEmpty());
        QByteArray out = ProjectFile::toJson(doc);
        QVERIFY(out.contains("\"version\": 2"));
        QVERIFY(out.contains("\"kind\": \"force\", \"force\": 50"));
        doc.design.excitation.kind = ExcitationKind::Base;
        doc.design.excitation.force = 0;
        out = ProjectFile::toJson(doc);
        QVERIFY(out.contains("\"version\": 1"));
        QVERIFY(!out.contains("\"kind\""));
        // A version-1 file reads without a migration note.
        QVERIFY(ProjectFile::fromJson(out, "v1").warnings.isEmpty());
    }

    void forceTableFromCsvKeepsThePath() {
        ProjectDocument doc;
        try {
            doc = ProjectFile::read(data("force-table-csv.isolab"));
        } catch (const ProjectFileError& e) {
            QFAIL(qPrintable(e.message()));
        }
        const ElementData& t = doc.design.added[0];
        QCOMPARE(t.pointsFile, std::string("force-table.csv"));
        QCOMPARE(t.points.size(), std::size_t(13));
        QCOMPARE(t.points[6][0], 0.0);
        const QByteArray out = ProjectFile::toJson(doc);
        QVERIFY(out.contains("\"points\": \"force-table.csv\""));
        const ProjectDocument again = ProjectFile::fromJson(out, "again", ISOLAB_TEST_DATA);
        QVERIFY(again.design == doc.design);
    }

    void writeSavesAndReadsBack() {
        QTemporaryDir dir;
        const QString path = dir.filePath("seat.isolab");
        ProjectDocument doc = ProjectFile::read("example:driver-seat");
        doc.view = QJsonObject{{"plot", "potentials"}, {"zoom", 1.5}};
        ProjectFile::write(path, doc);
        const ProjectDocument back = ProjectFile::read(path);
        QVERIFY(back.design == doc.design);
        QCOMPARE(back.view, doc.view);
        QCOMPARE(readAll(path), ProjectFile::toJson(doc));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void failedWriteLeavesTheOriginalUntouched() {
        QTemporaryDir dir;
        // A name so long that the temporary file beside it (name + ".XXXXXX") cannot exist:
        // the save fails even for root, after the original was written.
        const QString path = dir.filePath(QString(244, 'p') + ".isolab");
        QFile original(path);
        QVERIFY(original.open(QIODevice::WriteOnly));
        original.write("original content\n");
        original.close();
        ProjectDocument doc = ProjectFile::read("example:driver-seat");
        bool threw = false;
        try {
            ProjectFile::write(path, doc);
        } catch (const ProjectFileError& e) {
            threw = true;
            QVERIFY2(e.message().contains("cannot save"), qPrintable(e.message()));
        }
        QVERIFY(threw);
        QCOMPARE(readAll(path), QByteArray("original content\n"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
        // A directory that does not exist: nothing is created.
        QVERIFY_THROWS_EXCEPTION(ProjectFileError,
                                 ProjectFile::write(dir.filePath("no/such/dir/x.isolab"), doc));
    }

    void fileSizeLimit() {
        QTemporaryDir dir;
        const QString path = dir.filePath("huge.isolab");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(ProjectFile::maxFileSize() + 1));
        f.close();
        const QString msg = errorOf(path);
        QVERIFY2(msg.startsWith(path + ": ") && msg.contains("16 MiB"), qPrintable(msg));
        QByteArray big(int(ProjectFile::maxFileSize() + 10), ' ');
        try {
            ProjectFile::fromJson(big, "big");
            QFAIL("accepted");
        } catch (const ProjectFileError& e) {
            QVERIFY(e.message().contains("16 MiB"));
        }
    }

    void missingFileAndNonObject() {
        QVERIFY(errorOf(data("no-such-file.isolab")).contains("no such file"));
        try {
            ProjectFile::fromJson("[1, 2]", "list.isolab");
            QFAIL("accepted");
        } catch (const ProjectFileError& e) {
            QVERIFY(e.message().startsWith("list.isolab: "));
        }
    }

    void everyKindOfElementRoundTrips() {
        const QByteArray json = R"({
  "format": "isolab", "version": 1, "title": "All kinds",
  "payload": {"mass": 12.5, "coordinate": "translation", "orientation": "vertical"},
  "damping": {"viscous": 3},
  "original": [
    {"type": "linear_spring", "name": "main", "stiffness": 2000, "preload": "balance"},
    {"type": "expression", "name": "user", "center": 0.001, "energy": "0.5*k*q^2 + c*q^4",
     "constants": {"k": 100, "c": 1e6}},
    {"type": "polynomial", "enabled": false, "k1": 10, "k3": 5e5}
  ],
  "added": [
    {"type": "series", "elements": [{"type": "linear_spring", "stiffness": 500, "preload": 0},
                                    {"type": "polynomial", "k1": -200, "k3": 1e6}]},
    {"type": "force_table", "points": [[-0.02, -2], [-0.01, -0.9], [0, 0], [0.01, 0.9], [0.02, 2]]},
    {"type": "magnets", "moment_payload": 0.5, "moment_fixed": 0.5, "gap": 0.05, "arrangement": "repel"}
  ],
  "added_recenter": {"mode": "ratchet", "step": 0.002},
  "operating_point": 0.0, "range": [-0.015, 0.015],
  "excitation": {"amplitude": 0.001, "f_min": 0.5, "f_max": 50, "points": 64},
  "view": {"tab": "potentials", "zoom": [1, 2]}
})";
        ProjectDocument a;
        try {
            a = ProjectFile::fromJson(json, "all.isolab");
        } catch (const ProjectFileError& e) {
            QFAIL(qPrintable(e.message()));
        }
        QVERIFY(a.warnings.isEmpty());
        const Design& d = a.design;
        QCOMPARE(d.original[1].expression, std::string("0.5*k*q^2 + c*q^4"));
        QCOMPARE(d.original[1].constants.at("c"), 1e6);
        QCOMPARE(d.original[1].center, 0.001);
        QVERIFY(!d.original[2].enabled);
        QCOMPARE(d.added[0].children.size(), std::size_t(2));
        QCOMPARE(d.added[0].children[1].number("k1"), -200.0);
        QCOMPARE(d.added[1].points.size(), std::size_t(5));
        QCOMPARE(d.added[2].choice("arrangement"), std::string("repel"));
        QCOMPARE(d.recenter.mode, RecenterMode::Ratchet);
        QCOMPARE(d.recenter.step, 0.002);
        QCOMPARE(d.excitation.points, 64);
        const QByteArray out = ProjectFile::toJson(a);
        const ProjectDocument b = ProjectFile::fromJson(out, "again");
        QVERIFY(b.design == a.design);
        QCOMPARE(b.view, a.view);
        QCOMPARE(ProjectFile::toJson(b), out);
    }

    void numbersRoundTripExactly() {
        ProjectDocument doc = ProjectFile::read("example:driver-seat");
        doc.design.added[0].numbers["stiffness"] = 0.1 + 0.2;
        doc.design.payload.mass = 1.0 / 3.0;
        doc.design.original[0].numbers["stiffness"] = 3e5;
        doc.design.added[0].numbers["span"] = 1.25663706212e-6;
        doc.design.added[0].numbers["free_length"] = 1e-3;
        const ProjectDocument back = ProjectFile::fromJson(ProjectFile::toJson(doc), "x");
        QVERIFY(back.design == doc.design);
    }

    // One CSV reader for the project file, the force-table dialog and the comfort dock's
    // spectrum import: the same separators, header skipping and line-numbered messages.
    void csvReadersShareTheProjectReader() {
        QTemporaryDir dir;
        const QString path = dir.filePath("s.csv");
        auto writeFile = [&](const QByteArray& text) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        };
        writeFile("f_hz;S\n1;0.5\n# comment\n10;0.25\n");
        const auto psd = ProjectFile::readSpectrumCsv(path);
        QCOMPARE(psd.size(), std::size_t(2));
        QCOMPARE(psd[1][0], 10.0);
        QCOMPARE(psd[1][1], 0.25);
        writeFile("f_hz, S\n1, 0.5\n2, x\n");
        try {
            ProjectFile::readSpectrumCsv(path);
            QFAIL("accepted");
        } catch (const ProjectFileError& e) {
            QCOMPARE(e.file(), path);
            QVERIFY2(e.reason().contains("line 3: expected two numbers f_hz, S"), qPrintable(e.message()));
        }
        writeFile("q F\n0 0\n0 1\n"); // the same file as a force table: q does not increase
        try {
            ProjectFile::readPointsCsv(path);
            QFAIL("accepted");
        } catch (const ProjectFileError& e) {
            QCOMPARE(e.path(), QStringLiteral("points[1][0]"));
            QVERIFY2(e.reason().contains("must increase"), qPrintable(e.message()));
        }
        QVERIFY_THROWS_EXCEPTION(ProjectFileError, ProjectFile::readSpectrumCsv(dir.filePath("none.csv")));
    }
};

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_projectfile.moc"
