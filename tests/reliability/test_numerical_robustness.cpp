// Numerical robustness (issue 10): awkward designs through every analysis sub-command of the
// real binary. Each run ends (timeout), does not crash, exits 0/1/2 with a clear status, and
// never prints NaN or infinity as a result.
#include "support/IsolabRun.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

constexpr int kTimeoutMs = 240000;

struct Case {
    const char* name;
    const char* json;
    const char* stiffness; // original[0].stiffness, for sweep and solve
    const char* mass;      // payload mass, for load-sensitivity
    const char* fn;        // a target fn for solve, Hz
    const char* freqs;     // a few frequencies for the time FRF
    const char* initial;   // --initial of the free response ("" = default)
};

// The driver seat with its spring's preload fixed at 0: the 80 kg payload sags 86 mm, outside
// the ±60 mm range. No equilibrium in range.
const char* kNoEquilibrium = R"({"format": "isolab", "version": 1, "title": "no equilibrium",
 "payload": {"mass": 80}, "gravity": 9.81, "damping": {"viscous": 60},
 "original": [{"type": "linear_spring", "stiffness": 9128, "preload": 0}],
 "added": [], "operating_point": 0, "range": [-0.06, 0.06],
 "excitation": {"amplitude": 0.002, "f_min": 0.2, "f_max": 20, "points": 50}})";

// A weak spring with a strong inverted pendulum: every equilibrium is unstable.
const char* kUnstable = R"({"format": "isolab", "version": 1, "title": "only unstable",
 "payload": {"mass": 10, "orientation": "horizontal"}, "gravity": 9.81, "damping": {"viscous": 1},
 "original": [{"type": "linear_spring", "stiffness": 100, "preload": 0}],
 "added": [{"type": "inverted_pendulum", "mass": 100, "length": 1}],
 "operating_point": 0, "range": [-0.5, 0.5],
 "excitation": {"amplitude": 0.001, "f_min": 0.1, "f_max": 10, "points": 50}})";

// Oblique springs whose span is almost zero: the geometry is singular at q = 0.
const char* kSpanTiny = R"({"format": "isolab", "version": 1, "title": "span to zero",
 "payload": {"mass": 80}, "gravity": 9.81, "damping": {"viscous": 60},
 "original": [{"type": "linear_spring", "stiffness": 9128, "preload": "balance"}],
 "added": [{"type": "oblique_springs", "count": 2, "stiffness": 2000, "free_length": 0.15,
            "span": 1e-12}],
 "operating_point": 0, "range": [-0.06, 0.06],
 "excitation": {"amplitude": 0.002, "f_min": 0.2, "f_max": 20, "points": 50}})";

// The same with span exactly 0 (refused or analysed, but clearly).
const char* kSpanZero = R"({"format": "isolab", "version": 1, "title": "span zero",
 "payload": {"mass": 80}, "gravity": 9.81, "damping": {"viscous": 60},
 "original": [{"type": "linear_spring", "stiffness": 9128, "preload": "balance"}],
 "added": [{"type": "oblique_springs", "count": 2, "stiffness": 2000, "free_length": 0.15,
            "span": 0}],
 "operating_point": 0, "range": [-0.06, 0.06],
 "excitation": {"amplitude": 0.002, "f_min": 0.2, "f_max": 20, "points": 50}})";

// Micrometres and milligrams: 1 mg on 10 N/m, range ±1 µm, fn ≈ 500 Hz.
const char* kMicro = R"({"format": "isolab", "version": 1, "title": "micro",
 "payload": {"mass": 1e-6}, "gravity": 9.81, "damping": {"viscous": 1e-6},
 "original": [{"type": "linear_spring", "stiffness": 10, "preload": "balance"}],
 "added": [{"type": "oblique_springs", "count": 2, "stiffness": 2, "free_length": 3e-6,
            "span": 2e-6}],
 "operating_point": 0, "range": [-1e-6, 1e-6],
 "excitation": {"amplitude": 1e-8, "f_min": 10, "f_max": 5000, "points": 50}})";

// Kilometres and tonnes: 20 t on 2 N/m with km-sized oblique springs, fn ≈ 1.6 mHz.
const char* kMacro = R"({"format": "isolab", "version": 1, "title": "macro",
 "payload": {"mass": 20000}, "gravity": 9.81, "damping": {"viscous": 10},
 "original": [{"type": "linear_spring", "stiffness": 2, "preload": "balance"}],
 "added": [{"type": "oblique_springs", "count": 2, "stiffness": 0.1, "free_length": 2500,
            "span": 2000}],
 "operating_point": 0, "range": [-1000, 1000],
 "excitation": {"amplitude": 10, "f_min": 1e-4, "f_max": 0.1, "points": 50}})";

// A shallow well (oblique springs cancel most of the spring) shaken hard and released far
// out: trajectories escape the well.
const char* kEscape = R"({"format": "isolab", "version": 1, "title": "escaping",
 "payload": {"mass": 80}, "gravity": 9.81, "damping": {"viscous": 5},
 "original": [{"type": "linear_spring", "stiffness": 9128, "preload": "balance"}],
 "added": [{"type": "oblique_springs", "count": 2, "stiffness": 4000, "free_length": 0.15,
            "span": 0.07}],
 "operating_point": 0, "range": [-0.06, 0.06],
 "excitation": {"amplitude": 0.05, "f_min": 0.2, "f_max": 20, "points": 50}})";

const Case kCases[] = {
    {"no-equilibrium", kNoEquilibrium, "9128", "80", "1", "0.5,1,2", ""},
    {"only-unstable", kUnstable, "100", "10", "1", "0.5,1,2", ""},
    {"span-1e-12", kSpanTiny, "9128", "80", "1", "0.5,1,2", ""},
    {"span-0", kSpanZero, "9128", "80", "1", "0.5,1,2", ""},
    {"micro", kMicro, "10", "1e-6", "400", "100,500,1000", "5e-7"},
    {"macro", kMacro, "2", "20000", "0.001", "0.001,0.002,0.005", "500"},
    {"escape", kEscape, "9128", "80", "1", "0.5,1,2", "0.059"},
};

using Run = isolab::test::IsolabRun;

Run run(const QStringList& args) { return isolab::test::runIsolab(args, kTimeoutMs); }

} // namespace

class TestNumericalRobustness : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        for (const Case& c : kCases) {
            QFile f(m_dir.filePath(QString::fromUtf8(c.name) + ".isolab"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(c.json);
        }
    }

    void everyCommand_data() {
        QTest::addColumn<QStringList>("args");
        for (const Case& c : kCases) {
            const QString file = m_dir.filePath(QString::fromUtf8(c.name) + ".isolab");
            const double k = QByteArray(c.stiffness).toDouble();
            const double m = QByteArray(c.mass).toDouble();
            const QString kLo = QString::number(k * 0.5), kHi = QString::number(k * 2);
            const QString mLo = QString::number(m * 0.5), mHi = QString::number(m * 2);
            auto row = [&](const char* what, const QStringList& args) {
                QTest::newRow(qPrintable(QString("%1 %2").arg(c.name, what))) << args;
            };
            row("analyze", {"analyze", file});
            row("analyze --json", {"analyze", file, "--json"});
            row("frf linear", {"frf", file, "--method", "linear", "--json"});
            row("frf linear text", {"frf", file, "--method", "linear"});
            row("frf time", {"frf", file, "--method", "time", "--frequencies", c.freqs, "--json"});
            row("free", {"free", file, "--json"});
            if (*c.initial)
                row("free --initial", {"free", file, "--initial", c.initial, "--json"});
            row("sweep", {"sweep", file, "--param", "original[0].stiffness", "--from", kLo, "--to",
                          kHi, "--steps", "5", "--json"});
            row("sweep --frf", {"sweep", file, "--param", "original[0].stiffness", "--from", kLo,
                                "--to", kHi, "--steps", "3", "--frf", "--json"});
            row("solve", {"solve", file, "--param", "original[0].stiffness", "--target-fn", c.fn,
                          "--json"});
            row("load-sensitivity", {"load-sensitivity", file, "--from", mLo, "--to", mHi,
                                     "--steps", "5", "--json"});
        }
    }

    void everyCommand() {
        QFETCH(QStringList, args);
        const Run r = run(args);
        const QString all = r.out + r.err;
        qInfo("exit %d in %lld ms: %s", r.code, r.ms,
              qPrintable(r.err.trimmed().left(300).replace('\n', " | ")));
        QVERIFY2(!r.timedOut, "hang");
        QVERIFY2(!r.crashed, qPrintable("crash: " + r.err.right(3000)));
        QVERIFY2(r.code >= 0 && r.code <= 2, qPrintable(QString::number(r.code)));
        static const QRegularExpression bad(
            QStringLiteral(R"((?<![A-Za-z])(nan|-?inf|infinity)(?![A-Za-z]))"),
            QRegularExpression::CaseInsensitiveOption);
        const auto m = bad.match(all);
        QVERIFY2(!m.hasMatch(), qPrintable("prints " + m.captured(0) + ":\n" + all.left(3000)));
        if (r.code != 0)
            QVERIFY2(!r.err.trimmed().isEmpty(), "a failure without a message on stderr");
        if (args.contains("--json") && r.code != 2) {
            QJsonParseError e;
            const QJsonDocument d = QJsonDocument::fromJson(r.out.toUtf8(), &e);
            QVERIFY2(e.error == QJsonParseError::NoError, qPrintable(e.errorString() + ": " + r.out.left(500)));
            if (d.isObject() && d.object().contains("status")) {
                const QString status = d.object().value("status").toString();
                QVERIFY2(!status.isEmpty(), qPrintable(r.out.left(500)));
                if (r.code == 1)
                    QVERIFY2(status != "ok" && !d.object().value("reason").toString().isEmpty(),
                             qPrintable(r.out.left(500)));
            }
        }
        if (r.code == 2)
            QVERIFY2(!r.err.trimmed().contains('\n'), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestNumericalRobustness)
#include "test_numerical_robustness.moc"
