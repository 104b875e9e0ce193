#pragma once
// Autosave and crash recovery. Each running instance owns a session file in the app data
// location, guarded by a lock file; after 30 s of dirty time the design is written there
// (atomically). A session file whose lock is stale (the process died) is offered for recovery.
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

namespace isolab {

class Project;

class Autosave : public QObject {
    Q_OBJECT
public:
    explicit Autosave(Project* project, QObject* parent = nullptr);
    ~Autosave() override;

    /// Dirty time before a write (default 30 s).
    void setDelay(int ms) { m_delayMs = ms; }
    /// The file this instance writes.
    QString sessionFile() const { return m_sessionFile; }
    /// Folder of the session files.
    static QString folder();
    /// Session files left by instances that died (stale locks), newest first.
    static QStringList recoverable();
    /// Writes now (used by the timer and tests). Returns false on failure.
    bool saveNow();
    /// Removes this instance's session file (clean save or clean exit).
    void discard();
    /// Removes a recovered file after it was accepted or declined.
    static void removeRecovered(const QString& file);

signals:
    void autosaved(const QString& file);

private:
    void tick();
    Project* m_project;
    QTimer m_timer;
    int m_delayMs = 30000;
    int m_dirtyMs = 0;
    QString m_sessionFile;
    std::unique_ptr<QLockFile> m_lock;
};

} // namespace isolab
