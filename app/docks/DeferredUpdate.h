#pragma once
// A rebuild that deletes widgets must never run under a signal one of those widgets is still
// emitting (a check box click inside QTreeWidgetItem::setData, a spin box's editingFinished):
// that is a use after free (issue 13). The dock counts its own handlers on the stack with
// scope(); request() then runs the update at once when no handler is running, else once, when
// the event loop is back.
#include <QMetaObject>
#include <QObject>

#include <functional>

namespace isolab {

class DeferredUpdate {
public:
    /// `update` is what request() runs; `context` owns the queued call (deleted with it).
    DeferredUpdate(QObject* context, std::function<void()> update)
        : m_context(context), m_update(std::move(update)) {}

    class Scope {
    public:
        explicit Scope(int& depth) : m_depth(depth) { ++m_depth; }
        ~Scope() { --m_depth; }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        int& m_depth;
    };
    /// Marks a handler of the dock's own widgets as running until the scope ends.
    [[nodiscard]] Scope scope() { return Scope(m_depth); }
    bool inHandler() const { return m_depth > 0; }
    /// Whether an update waits for the event loop.
    bool isQueued() const { return m_queued; }

    /// Runs the update now, or queues it once when called from inside a handler.
    void request() {
        if (m_depth == 0) {
            run();
            return;
        }
        if (m_queued)
            return;
        m_queued = true;
        QMetaObject::invokeMethod(
            m_context,
            [this] {
                if (m_queued)
                    run();
            },
            Qt::QueuedConnection);
    }
    /// Runs the update now (also clears a queued one).
    void run() {
        m_queued = false;
        m_update();
    }
    /// Forgets a queued update (the caller has just done it).
    void clearQueued() { m_queued = false; }

private:
    QObject* m_context;
    std::function<void()> m_update;
    int m_depth = 0;
    bool m_queued = false;
};

} // namespace isolab
