#include "commands/SetParameterCommand.h"

#include "Project.h"
#include "model/ParamPath.hpp"

namespace isolab {

namespace {
void setBalanceFlag(Design& d, const QString& path, bool on, double value) {
    const std::string p = path.toStdString();
    if (on)
        setBalance(d, p);
    else
        setParameter(d, p, value); // also clears the balance flag
}
} // namespace

SetParameterCommand::SetParameterCommand(Project* project, QList<Change> changes,
                                         const QString& text)
    : m_project(project), m_changes(std::move(changes)) {
    if (project->isMultiAxis())
        m_axis = project->currentAxis();
    setText(text);
}

void SetParameterCommand::apply(bool forward) {
    m_project->showAxisOf(m_axis);
    Design design = m_project->committedDesign();
    for (const Change& c : m_changes) {
        if (forward)
            setBalanceFlag(design, c.path, c.newBalanced, c.newValue);
        else
            setBalanceFlag(design, c.path, c.oldBalanced, c.oldValue);
    }
    m_project->applyDesign(design);
}

void SetParameterCommand::undo() { apply(false); }
void SetParameterCommand::redo() { apply(true); }

EditDesignCommand::EditDesignCommand(Project* project, Design before, Design after,
                                     const QString& text)
    : m_project(project), m_before(std::move(before)), m_after(std::move(after)) {
    if (project->isMultiAxis())
        m_axis = project->currentAxis();
    setText(text);
}
void EditDesignCommand::undo() {
    m_project->showAxisOf(m_axis);
    m_project->applyDesign(m_before);
}
void EditDesignCommand::redo() {
    m_project->showAxisOf(m_axis);
    m_project->applyDesign(m_after);
}

EditAxesCommand::EditAxesCommand(Project* project, AxesState before, AxesState after,
                                 const QString& text)
    : m_project(project), m_before(std::move(before)), m_after(std::move(after)) {
    setText(text);
}

} // namespace isolab
