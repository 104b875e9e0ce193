#include "commands/SetParameterCommand.h"

#include "Project.h"
#include "model/ParamPath.hpp"

namespace isolab {

namespace {
// Marks or unmarks a parameter as "balance" on a design (the path's last segment is the key).
void setBalanceFlag(Design& d, const QString& path, bool on, double value) {
    setParameter(d, path.toStdString(), value); // also clears the balance flag
    if (!on)
        return;
    // Re-mark: find the element through a probe set (ParamPath has no element accessor).
    const int dot = path.lastIndexOf('.');
    const std::string key = path.mid(dot + 1).toStdString();
    const std::string elementPath = path.left(dot).toStdString();
    auto mark = [&](std::vector<ElementData>& list, const char* name) {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (elementPath == std::string(name) + "[" + std::to_string(i) + "]") {
                list[i].balance.insert(key);
                list[i].numbers.erase(key);
            }
    };
    mark(d.original, "original");
    mark(d.added, "added");
}
} // namespace

SetParameterCommand::SetParameterCommand(Project* project, QList<Change> changes,
                                         const QString& text)
    : m_project(project), m_changes(std::move(changes)) {
    setText(text);
}

void SetParameterCommand::apply(bool forward) {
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
    setText(text);
}
void EditDesignCommand::undo() { m_project->applyDesign(m_before); }
void EditDesignCommand::redo() { m_project->applyDesign(m_after); }

} // namespace isolab
