// isolab tolerance and isolab merge through the built executable (SPEC §1.7): shards merged
// equal the unsharded run (JSON text), same seed same bytes, statistics recomputed here from the
// sample lines, missing and disagreeing samples, bad usage (exit 2 naming it).
#include "support/IsolabRun.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace isolab;
using test::IsolabRun;
using test::runIsolab;

namespace {

const QStringList kStudy = {"tolerance", "example:carrella-qzs",
                            "--vary",    "added[0].stiffness=normal:1%",
                            "--vary",    "original[0].stiffness=uniform:+-0.5%",
                            "--samples", "12",
                            "--seed",    "5"};

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QList<QJsonObject> jsonLines(const QString& path) {
    QList<QJsonObject> out;
    for (const QByteArray& l : readAll(path).split('\n'))
        if (!l.trimmed().isEmpty())
            out << QJsonDocument::fromJson(l).object();
    return out;
}

bool writeText(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

} // namespace

class TestCliTolerance : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_whole;    ///< unsharded --json
    QString m_wholeOut; ///< its --out file
    QStringList m_shards;

    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const IsolabRun r = runIsolab(kStudy + QStringList{"--json", "--out", path("whole.jsonl")});
        VERIFY_RUN(r, 0);
        m_whole = r.out;
        m_wholeOut = path("whole.jsonl");
        for (int k = 0; k < 4; ++k) {
            const QString f = path(QString("shard-%1.jsonl").arg(k));
            const IsolabRun s =
                runIsolab(kStudy + QStringList{"--shard", QString("%1/4").arg(k), "--out", f});
            VERIFY_RUN(s, 0);
            m_shards << f;
        }
    }

    void shards_mergeToTheUnshardedSummary() {
        const IsolabRun m = runIsolab(QStringList{"merge", "--json"} + m_shards);
        VERIFY_RUN(m, 0);
        QCOMPARE(m.out, m_whole); // exactly, as text
        // In any order, and with a shard given twice.
        QStringList shuffled = {m_shards[2], m_shards[0], m_shards[3], m_shards[1], m_shards[2]};
        const IsolabRun m2 = runIsolab(QStringList{"merge", "--json"} + shuffled);
        VERIFY_RUN(m2, 0);
        QCOMPARE(m2.out, m_whole);
        // A shard holds exactly its samples.
        const QList<QJsonObject> lines = jsonLines(m_shards[1]);
        QCOMPARE(lines.size(), 1 + 3);
        QCOMPARE(lines[0]["isolab_tolerance"].toInt(), 1);
        QCOMPARE(lines[0]["shard"].toArray(), (QJsonArray{1, 4}));
        for (int j = 1; j < lines.size(); ++j)
            QCOMPARE(lines[j]["i"].toInt(), 1 + 4 * (j - 1));
    }

    void sameSeed_sameBytes_anyThreads() {
        const QString a = path("a.jsonl"), b = path("b.jsonl"), c = path("c.jsonl");
        VERIFY_RUN(runIsolab(kStudy + QStringList{"--threads", "1", "--out", a}), 0);
        VERIFY_RUN(runIsolab(kStudy + QStringList{"--threads", "2", "--out", b}), 0);
        QCOMPARE(readAll(a), readAll(m_wholeOut));
        QCOMPARE(readAll(b), readAll(m_wholeOut));
        QStringList other = kStudy;
        other[other.indexOf("5")] = "6";
        VERIFY_RUN(runIsolab(other + QStringList{"--out", c}), 0);
        QVERIFY(readAll(c) != readAll(m_wholeOut));
    }

    void summary_isTheStatisticsOfTheLines() {
        const QList<QJsonObject> lines = jsonLines(m_wholeOut);
        QCOMPARE(lines.size(), 13);
        std::vector<double> fn, peak;
        int stable = 0;
        for (int j = 1; j < lines.size(); ++j) {
            const QJsonObject& o = lines[j];
            for (const char* k :
                 {"i", "values", "built", "stable", "fn_hz", "peak_t", "jump_down_hz"})
                QVERIFY2(o.contains(k), k);
            QVERIFY(o["values"].toObject().contains("added[0].stiffness"));
            if (!o["stable"].toBool())
                continue;
            ++stable;
            fn.push_back(o["fn_hz"].toDouble());
            if (o["peak_t"].isDouble())
                peak.push_back(o["peak_t"].toDouble());
        }
        const QJsonObject s = QJsonDocument::fromJson(m_whole.toUtf8()).object();
        QCOMPARE(s["count"].toInt(), 12);
        QCOMPARE(s["samples"].toInt(), 12);
        QCOMPARE(s["stable_fraction"].toDouble(), stable / 12.0);
        QVERIFY(fn.size() >= 2 && peak.size() >= 2);
        for (auto [key, v] : {std::pair{"fn_hz", fn}, std::pair{"peak_t", peak}}) {
            const QJsonObject st = s[key].toObject();
            double mean = 0, var = 0;
            for (double x : v)
                mean += x;
            mean /= double(v.size());
            for (double x : v)
                var += (x - mean) * (x - mean);
            var /= double(v.size() - 1);
            std::sort(v.begin(), v.end());
            const double h = 0.5 * double(v.size() - 1);
            const std::size_t j = std::size_t(h);
            const double median =
                v[j] + (h - double(j)) * (v[std::min(j + 1, v.size() - 1)] - v[j]);
            QVERIFY2(std::abs(st["mean"].toDouble() - mean) < 1e-12 * std::abs(mean), key);
            QVERIFY2(std::abs(st["std"].toDouble() - std::sqrt(var)) < 1e-9 * std::sqrt(var), key);
            QVERIFY2(std::abs(st["p50"].toDouble() - median) < 1e-12 * std::abs(median), key);
            QVERIFY(st["p5"].toDouble() >= v.front() && st["p95"].toDouble() <= v.back());
            QCOMPARE(st["count"].toInt(), int(v.size()));
        }
        QVERIFY(s["worst"].toArray().size() >= 1);
    }

    void sample_peakIsTheFrfOfThatDesign() {
        // Sample 0's peak_t and jump_down_hz are those of `frf --method hb` on its design.
        const QJsonObject line = jsonLines(m_wholeOut).at(1);
        QFile ex(QStringLiteral(ISOLAB_EXAMPLES_DIR "/carrella-qzs.isolab"));
        QVERIFY(ex.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(ex.readAll()).object();
        const QJsonObject values = line["values"].toObject();
        QJsonArray added = doc["added"].toArray(), original = doc["original"].toArray();
        QJsonObject a0 = added[0].toObject(), o0 = original[0].toObject();
        a0["stiffness"] = values["added[0].stiffness"];
        o0["stiffness"] = values["original[0].stiffness"];
        added[0] = a0;
        original[0] = o0;
        doc["added"] = added;
        doc["original"] = original;
        const QString f = path("sample0.isolab");
        QVERIFY(writeText(f, QJsonDocument(doc).toJson()));
        const IsolabRun r = runIsolab({"frf", f, "--method", "hb", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject frf = r.json();
        QCOMPARE(line["peak_t"].toDouble(), frf["peak_transmissibility"].toDouble());
        QCOMPARE(line["jump_down_hz"].isNull(), frf["jump_down_hz"].isNull());
        if (!frf["jump_down_hz"].isNull())
            QCOMPARE(line["jump_down_hz"].toDouble(), frf["jump_down_hz"].toDouble());
        const IsolabRun a = runIsolab({"analyze", f, "--json"});
        VERIFY_RUN(a, 0);
        QCOMPARE(line["fn_hz"].toDouble(),
                 a.json()["operating_point"].toObject()["fn_hz"].toDouble());
    }

    void merge_listsTheMissingSamples() {
        const IsolabRun m = runIsolab({"merge", "--json", m_shards[0], m_shards[1], m_shards[3]});
        VERIFY_RUN(m, 1);
        QJsonArray expected;
        QStringList text;
        for (int i = 0; i < 12; ++i)
            if (i % 4 == 2) {
                expected.append(i);
                text << QString::number(i);
            }
        const QJsonObject o = m.json();
        QCOMPARE(o["status"].toString(), QString("incomplete"));
        QCOMPARE(o["missing"].toArray(), expected);
        QVERIFY2(m.err.contains("3 of 12 samples are missing: " + text.join(", ")),
                 qPrintable(m.err));
        QVERIFY2(m.err.contains("--shard 2/4"), qPrintable(m.err));
        // Re-running the missing shard completes it.
        const QString again = path("again-2.jsonl");
        VERIFY_RUN(runIsolab(kStudy + QStringList{"--shard", "2/4", "--out", again}), 0);
        const IsolabRun done =
            runIsolab({"merge", "--json", m_shards[0], m_shards[1], m_shards[3], again});
        VERIFY_RUN(done, 0);
        QCOMPARE(done.out, m_whole);
    }

    void merge_refusesDisagreeingOrForeignShards() {
        // Sample 0 again with the last digit of its fn_hz changed (one bit of difference).
        QList<QByteArray> lines = readAll(m_shards[0]).split('\n');
        QString l1 = QString::fromUtf8(lines[1]);
        const QRegularExpression fnNumber("\"fn_hz\": ([0-9.e+-]+)");
        const QRegularExpressionMatch mt = fnNumber.match(l1);
        QVERIFY(mt.hasMatch());
        QString digits = mt.captured(1);
        const qsizetype last = digits.lastIndexOf(QRegularExpression("[0-9]"));
        digits[last] = digits[last] == '9' ? '8' : QChar(digits[last].unicode() + 1);
        l1.replace(mt.capturedStart(1), mt.capturedLength(1), digits);
        lines[1] = l1.toUtf8();
        const QString bad = path("bad.jsonl");
        QVERIFY(writeText(bad, lines.join('\n')));
        const IsolabRun m = runIsolab({"merge", m_shards[0], bad});
        VERIFY_RUN(m, 2);
        QVERIFY2(m.err.contains("sample 0 differs"), qPrintable(m.err));

        const QString other = path("other.jsonl");
        QStringList study = kStudy;
        study[study.indexOf("12")] = "13";
        VERIFY_RUN(runIsolab(study + QStringList{"--shard", "1/4", "--out", other}), 0);
        const IsolabRun f = runIsolab({"merge", m_shards[0], other});
        VERIFY_RUN(f, 2);
        QVERIFY2(f.err.contains("not shards of one study"), qPrintable(f.err));

        const QString junk = path("junk.jsonl");
        QVERIFY(writeText(junk, "{\"i\": 0}\n"));
        const IsolabRun j = runIsolab({"merge", junk});
        VERIFY_RUN(j, 2);
        QVERIFY2(j.err.contains("no header line"), qPrintable(j.err));
    }

    void badUsage_exits2NamingIt() {
        const QString file = "example:carrella-qzs";
        const QList<std::pair<QStringList, QString>> cases = {
            {{"--vary", "added[0].stiffness=gauss:3%", "--samples", "4"}, "gauss:3%"},
            {{"--vary", "added[0].stiffness=uniform:5:1", "--samples", "4"}, "uniform:5:1"},
            {{"--vary", "added[0].stiffness", "--samples", "4"}, "PATH=DIST"},
            {{"--vary", "added[7].stiffness=normal:1%", "--samples", "4"}, "added[7]"},
            {{"--vary", "added[0].stiffness=normal:1%", "--samples", "4", "--shard", "4/4"},
             "--shard"},
            {{"--vary", "added[0].stiffness=normal:1%", "--samples", "4", "--shard", "x"},
             "--shard"},
            {{"--vary", "added[0].stiffness=normal:1%", "--samples", "0"}, "--samples"},
            {{"--samples", "4"}, "--vary"},
            {{"--vary", "added[0].stiffness=normal:1%"}, "--samples"},
        };
        for (const auto& [args, needle] : cases) {
            const IsolabRun r = runIsolab(QStringList{"tolerance", file} + args);
            QVERIFY2(r.code == 2, qPrintable(args.join(' ') + " → " + QString::number(r.code)));
            QVERIFY2(r.err.contains(needle), qPrintable(args.join(' ') + ": " + r.err));
        }
        const IsolabRun m = runIsolab({"merge", path("does-not-exist.jsonl")});
        VERIFY_RUN(m, 2);
        const IsolabRun h = runIsolab({"tolerance", "--help"});
        VERIFY_RUN(h, 0);
        QVERIFY(h.out.contains("--vary PATH=DIST") && h.out.contains("uniform:LO:HI"));
    }
};

QTEST_GUILESS_MAIN(TestCliTolerance)
#include "test_cli_tolerance.moc"
