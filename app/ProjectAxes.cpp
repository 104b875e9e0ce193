// Project: the axes of a multi-axis project (SPEC §1.6, §5). The shown axis's effective design
// is the document's `m_design`, so every editor, view and drag handle works on it unchanged; it
// is folded back into the project when the axis changes, the file is saved or autosaved.
#include "Project.h"

#include "ProjectFile.h"
#include "commands/SetParameterCommand.h"
#include "model/BalanceFix.hpp"
#include "model/ElementDefaults.hpp"
#include "model/Model.hpp"

#include <QUndoStack>

namespace isolab {
namespace {

/// `view.axis`: the axis shown when the file was saved (GUI state, like the rest of "view").
const QString kViewAxis = QStringLiteral("axis");

/// The starting design of a new axis: the shown one turned horizontal for x and y. It must
/// build, or the saved project could not be opened again (the monkey, seed 17: a horizontal
/// Euler spring has no load to balance). Else the balanced values fixed as solved; else the
/// starter design (a spring), turned the same way.
Design newAxisDesign(const Design& from, Axis a) {
    const Orientation o = a == Axis::Z ? Orientation::Vertical : Orientation::Horizontal;
    Design d = from;
    d.payload.orientation = o;
    d.extra.clear();
    if (designBuilds(d))
        return d;
    try {
        const Design solved = Model::build(from).design();
        Design fixed = d;
        for (auto* list : {&fixed.original, &fixed.added}) {
            const auto& solvedList = list == &fixed.original ? solved.original : solved.added;
            for (std::size_t i = 0; i < list->size(); ++i)
                fixBalance((*list)[i], i < solvedList.size() ? &solvedList[i] : nullptr);
        }
        if (designBuilds(fixed))
            return fixed;
    } catch (const DesignError&) {
    }
    Design starter = starterDesign(from.title);
    starter.payload.mass = from.payload.mass;
    starter.payload.orientation = o;
    starter.description = from.description;
    starter.gravity = from.gravity;
    return starter;
}

} // namespace

std::vector<Axis> Project::axes() const {
    if (!m_multi)
        return {singleAxisName(m_design)};
    return axesOf(*m_multi);
}

Axis Project::currentAxis() const {
    return m_multi ? m_axis : singleAxisName(m_design);
}

MultiAxisDesign Project::folded() const {
    MultiAxisDesign p = *m_multi;
    const Design& d = m_design;
    // Shared values: the payload mass shown is the mass this axis supports.
    p.payloadMass = d.payload.mass - (supportedMass(p, m_axis) - p.payloadMass);
    p.title = d.title;
    p.description = d.description;
    p.gravity = d.gravity;
    AxisEntry& e = p.axes[m_axis];
    // A `same_as` axis stays a copy until its design is changed; then it is a design of its own.
    if (!e.sameAs || !(axisDesign(p, m_axis) == d)) {
        e.design = d;
        e.sameAs.reset();
    }
    shareValues(p);
    return p;
}

std::optional<MultiAxisDesign> Project::multiAxisProject() const {
    if (!m_multi)
        return std::nullopt;
    return folded();
}

ProjectDocument Project::document() const {
    ProjectDocument doc;
    doc.design = m_design;
    doc.multiAxis = multiAxisProject();
    doc.view = m_view;
    // The axis shown comes back on open; the first axis (shown by default) is not written, so a
    // file saved as opened keeps its bytes.
    doc.view.remove(kViewAxis);
    if (m_multi && m_axis != axesOf(*m_multi).front())
        doc.view.insert(kViewAxis, QString::fromUtf8(toString(m_axis).data()));
    return doc;
}

void Project::setCurrentAxis(Axis a) {
    if (!m_multi || a == m_axis || !m_multi->axes.count(a))
        return;
    m_multi = folded();
    m_axis = a;
    m_design = axisDesign(*m_multi, a);
    m_preview.reset();
    emit axesChanged();
    emit designChanged();
}

void Project::showAxisOf(std::optional<Axis> a) {
    if (a)
        setCurrentAxis(*a);
}

AxesState Project::axesState() const {
    return {m_multi ? std::optional(folded()) : std::nullopt, currentAxis(), m_design};
}

void Project::applyAxesState(const AxesState& s) {
    m_multi = s.multi;
    m_axis = s.axis;
    m_design = s.design;
    m_preview.reset();
    emit axesChanged();
    emit designChanged();
}

bool Project::addAxis(Axis a) {
    const AxesState before = axesState();
    MultiAxisDesign p = before.multi ? *before.multi : fromSingleDesign(m_design);
    if (p.axes.count(a))
        return false;
    if (a == Axis::Y && p.axes.count(Axis::X)) {
        p.axes[a].sameAs = Axis::X;
    } else {
        p.axes[a].design = newAxisDesign(axisDesign(p, currentAxis()), a);
    }
    // z on top of the stack, a horizontal stage at the ground.
    if (a == Axis::Z)
        p.stack.push_back(a);
    else
        p.stack.insert(p.stack.begin(), a);
    const AxesState after{p, a, axisDesign(p, a)};
    m_undo->push(new EditAxesCommand(this, before, after,
                                     tr("Add axis %1").arg(QString::fromUtf8(toString(a).data()))));
    return true;
}

bool Project::removeAxis(Axis a) {
    if (!m_multi)
        return false;
    const AxesState before = axesState();
    MultiAxisDesign p = *before.multi;
    if (!p.axes.count(a) || p.axes.size() < 2)
        return false;
    for (auto& [other, e] : p.axes)
        if (e.sameAs == a) { // a copy of the removed axis keeps its design
            e.design = axisDesign(p, other);
            e.sameAs.reset();
        }
    p.axes.erase(a);
    std::erase(p.stack, a);
    const Axis shown = a == before.axis ? axesOf(p).front() : before.axis;
    const AxesState after{p, shown, axisDesign(p, shown)};
    m_undo->push(new EditAxesCommand(
        this, before, after, tr("Remove axis %1").arg(QString::fromUtf8(toString(a).data()))));
    return true;
}

void Project::resetDocument(const ProjectDocument& doc, const QString& path) {
    reset(doc.design, path, doc.view);
    if (doc.multiAxis && doc.multiAxis->axes.size() > 1) {
        m_multi = doc.multiAxis;
        shareValues(*m_multi);
        const auto shown = axisFromString(doc.view.value(kViewAxis).toString().toStdString());
        m_axis = shown && m_multi->axes.count(*shown) ? *shown : axesOf(*m_multi).front();
        m_design = axisDesign(*m_multi, m_axis);
        emit axesChanged();
        emit designChanged();
    }
}

} // namespace isolab
