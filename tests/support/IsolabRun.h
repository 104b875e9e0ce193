#pragma once
// Runs the built `isolab` executable as a user or a script would: exit code, standard output
// and error, whether it crashed or overran its time. One runner for every CLI test.
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <functional>

namespace isolab::test {

struct IsolabRun {
    int code = -1; ///< -1 when it crashed or did not start
    bool crashed = false;
    bool timedOut = false;
    QString out, err;
    qint64 ms = 0; ///< wall-clock time of the run
    QJsonObject json() const { return QJsonDocument::fromJson(out.toUtf8()).object(); }
};

/// `isolab ARGS`; killed after `timeoutMs`. `childSetup` runs in the child before exec (e.g. an
/// address-space limit).
inline IsolabRun runIsolab(const QStringList& args, int timeoutMs = 120000,
                           const std::function<void()>& childSetup = {}) {
    QProcess p;
    if (childSetup)
        p.setChildProcessModifier(childSetup);
    QElapsedTimer clock;
    clock.start();
    p.start(QStringLiteral(ISOLAB_EXE), args);
    IsolabRun r;
    if (!p.waitForStarted(30000)) {
        r.crashed = true;
        return r;
    }
    if (!p.waitForFinished(timeoutMs)) {
        r.timedOut = true;
        p.kill();
        p.waitForFinished(5000);
    }
    r.crashed = !r.timedOut && p.exitStatus() == QProcess::CrashExit;
    r.code = p.exitStatus() == QProcess::NormalExit && !r.timedOut ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    r.ms = clock.elapsed();
    return r;
}

/// A file of tests/data.
inline QString testData(const QString& name) { return QStringLiteral(ISOLAB_TEST_DATA "/") + name; }

/// The first line of a text file, trimmed ("" when it cannot be read): a CSV header.
inline QString firstLine(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readLine()).trimmed();
}

} // namespace isolab::test

/// The run ended with `expected`; otherwise the failure shows the exit code and stderr.
#define VERIFY_RUN(r, expected)                                                                   \
    QVERIFY2((r).code == (expected),                                                              \
             qPrintable(QString("exit %1, stderr: %2").arg((r).code).arg((r).err)))
