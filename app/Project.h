#pragma once
// The document: owns the core design, its file name, dirty state and the one undo stack. Every
// edit goes through the stack (generic commands); a drag previews without the stack and pushes
// exactly one command on release. Everything else observes designChanged().
#include "model/ParamChange.hpp"
#include "model/Design.hpp"

#include <QJsonObject>
#include <QObject>
#include <QStringList>

#include <optional>

class QUndoStack;

namespace isolab {

class Project : public QObject {
    Q_OBJECT
public:
    explicit Project(QObject* parent = nullptr);
    ~Project() override;

    /// The design views show: the preview while a drag is under way, else the committed one.
    const Design& design() const { return m_preview ? *m_preview : m_design; }
    const Design& committedDesign() const { return m_design; }
    bool isPreviewing() const { return m_preview.has_value(); }
    QUndoStack* undoStack() const { return m_undo; }

    QString filePath() const { return m_filePath; }
    /// File name without folder, or "Untitled"/the example's name.
    QString displayName() const;
    bool isDirty() const;
    bool isUntitled() const { return m_filePath.isEmpty(); }
    QJsonObject view() const { return m_view; }
    QStringList loadWarnings() const { return m_warnings; }
    /// Where the document came from: its file path, "example:NAME", or empty (new design).
    QString origin() const;
    /// The display name of an origin ("driver-seat.isolab" for a file or an example).
    static QString originDisplayName(const QString& origin);
    /// "seat spring: Stiffness": how undo texts and messages name the parameter at path.
    QString parameterTitle(const QString& path) const;

    // ---- edits (each one undo step) -----------------------------------------------------
    /// Sets parameters (validated: a value that makes a valid design invalid is refused with
    /// the reason in *error). One undo step named `text`.
    bool setParameters(const QList<ParamChange>& changes, const QString& text = {},
                       QString* error = nullptr);
    bool setParameter(const QString& path, double value, QString* error = nullptr);
    /// Makes a parameter "balance" (solved) or fixes it at its current solved value.
    bool setBalanced(const QString& path, bool balanced, QString* error = nullptr);
    /// Structural edit (add/remove/reorder/rename/enable): the whole design before → after.
    void editDesign(const Design& after, const QString& text);
    /// The same edit, refused (false, the reason in *why) when it would break a design that
    /// builds; an edit of a broken design is accepted so the user can repair it step by step.
    bool tryEditDesign(const Design& after, const QString& text, QString* why = nullptr);

    // ---- live preview (no undo) ----------------------------------------------------------
    void preview(const QList<ParamChange>& changes);
    void cancelPreview();
    /// Commits a preview as one undo step (the drag's release).
    bool commitPreview(const QList<ParamChange>& changes, QString* error = nullptr);

    // ---- files ---------------------------------------------------------------------------
    /// Opens a path or "example:NAME"; throws ProjectFileError. Examples open untitled.
    void open(const QString& pathOrExample);
    /// Replaces the document (new design): clean, untitled unless a path is given; an origin
    /// "example:NAME" keeps it untitled but named after the example.
    void reset(const Design& design, const QString& path = {}, const QJsonObject& view = {});
    /// Atomic save; throws ProjectFileError. The document stays dirty when it fails.
    void save(const QString& path);
    /// The current design as project-file bytes (autosave).
    QByteArray toBytes() const;

    /// Used by the commands only.
    void applyDesign(const Design& d);

signals:
    /// Any change of the design shown (edit, undo, preview, open).
    void designChanged();
    /// File name or dirty state changed.
    void fileStateChanged();

private:
    Design m_design;
    std::optional<Design> m_preview;
    QUndoStack* m_undo;
    QString m_filePath;
    QString m_exampleName;
    QJsonObject m_view;
    QStringList m_warnings;
};

} // namespace isolab
