#pragma once
// The generic set-parameter command: one or several parameters (by JSON path) from their old to
// their new values, including the "balance" state, as one undo step.
#include "PotentialEditor.h"
#include "Project.h"

#include <QUndoCommand>

namespace isolab {

class Project;

class SetParameterCommand : public QUndoCommand {
public:
    struct Change {
        QString path;
        double oldValue = 0;
        bool oldBalanced = false;
        double newValue = 0;
        bool newBalanced = false;
    };
    SetParameterCommand(Project* project, QList<Change> changes, const QString& text);
    void undo() override;
    void redo() override;
    const QList<Change>& changes() const { return m_changes; }

private:
    void apply(bool forward);
    Project* m_project;
    QList<Change> m_changes;
    std::optional<Axis> m_axis; ///< multi-axis project: the axis edited
};

/// Structural edits (add, remove, duplicate, reorder, rename, enable): design before → after.
class EditDesignCommand : public QUndoCommand {
public:
    EditDesignCommand(Project* project, Design before, Design after, const QString& text);
    void undo() override;
    void redo() override;

private:
    Project* m_project;
    Design m_before, m_after;
    std::optional<Axis> m_axis; ///< multi-axis project: the axis edited
};

/// Adding or removing an axis of a multi-axis project: the whole axes state before → after.
class EditAxesCommand : public QUndoCommand {
public:
    EditAxesCommand(Project* project, AxesState before, AxesState after, const QString& text);
    void undo() override { m_project->applyAxesState(m_before); }
    void redo() override { m_project->applyAxesState(m_after); }

private:
    Project* m_project;
    AxesState m_before, m_after;
};

} // namespace isolab
