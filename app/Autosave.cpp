#include "Autosave.h"

#include "Project.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

namespace isolab {
namespace {
constexpr int kTickMs = 1000;
}

QString Autosave::folder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/autosave");
}

Autosave::Autosave(Project* project, QObject* parent) : QObject(parent), m_project(project) {
    QDir().mkpath(folder());
    const QString base = folder() + QStringLiteral("/session-%1").arg(QCoreApplication::applicationPid());
    m_sessionFile = base + QStringLiteral(".isolab");
    m_lock = std::make_unique<QLockFile>(base + QStringLiteral(".lock"));
    m_lock->setStaleLockTime(0);
    m_lock->tryLock(100);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::tick);
    m_timer.start(kTickMs);
    // A clean document has nothing to recover.
    connect(project, &Project::fileStateChanged, this, [this] {
        if (!m_project->isDirty()) {
            m_dirtyMs = 0;
            discard();
        }
    });
}

Autosave::~Autosave() {
    discard();
    if (m_lock)
        m_lock->unlock();
}

void Autosave::tick() {
    if (!m_project->isDirty())
        return;
    m_dirtyMs += kTickMs;
    if (m_dirtyMs >= m_delayMs) {
        m_dirtyMs = 0;
        saveNow();
    }
}

bool Autosave::saveNow() {
    QSaveFile f(m_sessionFile);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    const QByteArray bytes = m_project->toBytes();
    // flush(): Qt 6.4's commit() does not see a short write (disk full) and would keep half a file.
    if (f.write(bytes) != bytes.size() || !f.flush()) {
        f.cancelWriting();
        return false;
    }
    if (!f.commit())
        return false;
    // Remember where it came from, so recovery can offer the original name.
    QSaveFile meta(m_sessionFile + QStringLiteral(".origin"));
    if (meta.open(QIODevice::WriteOnly)) {
        meta.write(m_project->origin().toUtf8()); // a path, or example:NAME
        meta.commit();
    }
    emit autosaved(m_sessionFile);
    return true;
}

void Autosave::discard() {
    QFile::remove(m_sessionFile);
    QFile::remove(m_sessionFile + QStringLiteral(".origin"));
}

QStringList Autosave::recoverable() {
    QDir dir(folder());
    QStringList out;
    const auto files = dir.entryInfoList({QStringLiteral("session-*.isolab")}, QDir::Files,
                                         QDir::Time);
    for (const QFileInfo& fi : files) {
        const QString lockPath = fi.absolutePath() + "/" + fi.completeBaseName() + ".lock";
        QLockFile lock(lockPath);
        lock.setStaleLockTime(0);
        // tryLock succeeds only when nobody holds it: its process is gone.
        if (lock.tryLock(0)) {
            lock.unlock();
            out << fi.absoluteFilePath();
        }
    }
    return out;
}

void Autosave::removeRecovered(const QString& file) {
    QFile::remove(file);
    QFile::remove(file + QStringLiteral(".origin"));
}

} // namespace isolab
