#pragma once
// The document: owns the core design, its file name, dirty state and the one undo stack. Every
// edit goes through the stack (generic commands); a drag previews without the stack and pushes
// exactly one command on release. Everything else observes designChanged().
#include "model/ParamChange.hpp"
#include "model/Design.hpp"
#include "model/MultiAxis.hpp"

#include <QJsonObject>
#include <QObject>
#include <QStringList>

#include <optional>

class QUndoStack;

namespace isolab {

struct ProjectDocument;

/// The whole document state an axis edit replaces (ProjectAxes.cpp): the project's axes and the
/// design of the axis shown.
struct AxesState {
    std::optional<MultiAxisDesign> multi;
    Axis axis = Axis::Z;
    Design design;
};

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

    // ---- axes of a multi-axis project (ProjectAxes.cpp) ----------------------------------
    // `design()` is always the effective one-DOF design of the axis shown (its payload mass
    // the mass that axis supports); the other axes wait in the project.
    bool isMultiAxis() const { return m_multi.has_value(); }
    /// The project's axes (z, x, y order); a one-axis design: its own axis.
    std::vector<Axis> axes() const;
    Axis currentAxis() const;
    /// Shows another axis (navigation, not an edit): the views follow.
    void setCurrentAxis(Axis a);
    /// The whole project with the shown axis's edits folded in; empty for a one-axis design.
    std::optional<MultiAxisDesign> multiAxisProject() const;
    /// Adds an axis (one undo step): a one-axis design becomes a multi-axis project. y is
    /// `same_as` x when x exists. False when it is there already.
    bool addAxis(Axis a);
    /// Removes an axis (one undo step); axes that were `same_as` it get its design. False when
    /// it is the last one.
    bool removeAxis(Axis a);
    /// Replaces the document with a read one (multi-axis or not), like reset().
    void resetDocument(const ProjectDocument& doc, const QString& path = {});
    /// Used by the commands only.
    AxesState axesState() const;
    void applyAxesState(const AxesState& s);
    /// Used by the commands only: shows axis `a` if the project has it (undo goes to the edit).
    void showAxisOf(std::optional<Axis> a);

signals:
    /// Any change of the design shown (edit, undo, preview, open).
    void designChanged();
    /// File name or dirty state changed.
    void fileStateChanged();
    /// The axes or the axis shown changed.
    void axesChanged();

private:
    /// `m_multi` with `m_design` (the shown axis) folded back in.
    MultiAxisDesign folded() const;
    ProjectDocument document() const;

    Design m_design;
    std::optional<MultiAxisDesign> m_multi; ///< set for a multi-axis project
    Axis m_axis = Axis::Z;                   ///< the axis shown (multi-axis)
    std::optional<Design> m_preview;
    QUndoStack* m_undo;
    QString m_filePath;
    QString m_exampleName;
    QJsonObject m_view;
    QStringList m_warnings;
};

} // namespace isolab
