#include "Project.h"

#include "ProjectFile.h"
#include "commands/SetParameterCommand.h"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QFileInfo>
#include <QUndoStack>

namespace isolab {

namespace {
bool builds(const Design& d, QString* error) {
    try {
        Model::build(d);
        return true;
    } catch (const DesignError& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}
} // namespace

Project::Project(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
    connect(m_undo, &QUndoStack::cleanChanged, this, &Project::fileStateChanged);
}

Project::~Project() = default;

QString Project::displayName() const {
    if (!m_filePath.isEmpty())
        return QFileInfo(m_filePath).fileName();
    if (!m_exampleName.isEmpty())
        return m_exampleName + QStringLiteral(".isolab");
    return tr("Untitled.isolab");
}

bool Project::isDirty() const { return !m_undo->isClean(); }

void Project::applyDesign(const Design& d) {
    m_design = d;
    m_preview.reset();
    emit designChanged();
}

bool Project::setParameters(const QList<ParamChange>& changes, const QString& text,
                            QString* error) {
    if (changes.isEmpty())
        return true;
    m_preview.reset();
    QList<SetParameterCommand::Change> list;
    Design candidate = m_design;
    try {
        for (const ParamChange& c : changes) {
            SetParameterCommand::Change ch;
            ch.path = c.path;
            const std::string p = c.path.toStdString();
            ch.oldBalanced = isBalanced(m_design, p);
            ch.oldValue = ch.oldBalanced ? 0.0 : getParameter(m_design, p);
            ch.newValue = c.value;
            isolab::setParameter(candidate, p, c.value);
            list.push_back(ch);
        }
    } catch (const DesignError& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        emit designChanged(); // a preview may have been dropped
        return false;
    }
    // Refuse a value that breaks a design that was fine; accept edits of a broken design so the
    // user can repair it step by step.
    QString why;
    if (!builds(candidate, &why) && builds(m_design, nullptr)) {
        if (error)
            *error = why;
        emit designChanged();
        return false;
    }
    QString name = text;
    if (name.isEmpty())
        name = changes.size() == 1 ? tr("Set %1").arg(changes.front().path)
                                   : tr("Set %1 parameters").arg(changes.size());
    m_undo->push(new SetParameterCommand(this, list, name));
    return true;
}

bool Project::setParameter(const QString& path, double value, QString* error) {
    return setParameters({{path, value}}, {}, error);
}

bool Project::setBalanced(const QString& path, bool balanced, QString* error) {
    const std::string p = path.toStdString();
    try {
        const bool was = isBalanced(m_design, p);
        if (was == balanced)
            return true;
        SetParameterCommand::Change ch;
        ch.path = path;
        ch.oldBalanced = was;
        ch.newBalanced = balanced;
        if (was) {
            // Fix it at the value the balance solved.
            const Model m = Model::build(m_design);
            ch.newValue = getParameter(m.design(), p);
        } else {
            ch.oldValue = getParameter(m_design, p);
            ch.newValue = ch.oldValue;
        }
        m_undo->push(new SetParameterCommand(
            this, {ch}, balanced ? tr("Balance %1").arg(path) : tr("Fix %1").arg(path)));
        return true;
    } catch (const DesignError& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

void Project::editDesign(const Design& after, const QString& text) {
    m_preview.reset();
    m_undo->push(new EditDesignCommand(this, m_design, after, text));
}

void Project::preview(const QList<ParamChange>& changes) {
    Design d = m_design;
    try {
        for (const ParamChange& c : changes)
            isolab::setParameter(d, c.path.toStdString(), c.value);
    } catch (const DesignError&) {
        return;
    }
    m_preview = std::move(d);
    emit designChanged();
}

void Project::cancelPreview() {
    if (!m_preview)
        return;
    m_preview.reset();
    emit designChanged();
}

bool Project::commitPreview(const QList<ParamChange>& changes, QString* error) {
    return setParameters(changes, changes.size() == 1 ? tr("Drag %1").arg(changes.front().path)
                                                      : tr("Drag handle"),
                         error);
}

void Project::open(const QString& pathOrExample) {
    const ProjectDocument doc = ProjectFile::read(pathOrExample);
    const bool example = pathOrExample.startsWith(QStringLiteral("example:"));
    reset(doc.design, example ? QString() : QFileInfo(pathOrExample).absoluteFilePath(), doc.view);
    m_exampleName = example ? pathOrExample.mid(8) : QString();
    m_warnings = doc.warnings;
    emit fileStateChanged();
}

void Project::reset(const Design& design, const QString& path, const QJsonObject& view) {
    m_undo->clear();
    m_design = design;
    m_preview.reset();
    m_filePath = path;
    m_exampleName.clear();
    m_view = view;
    m_warnings.clear();
    m_undo->setClean();
    emit designChanged();
    emit fileStateChanged();
}

QByteArray Project::toBytes() const {
    ProjectDocument doc;
    doc.design = m_design;
    doc.view = m_view;
    return ProjectFile::toJson(doc);
}

void Project::save(const QString& path) {
    ProjectDocument doc;
    doc.design = m_design;
    doc.view = m_view;
    ProjectFile::write(path, doc); // throws: the document stays dirty and keeps its old name
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_exampleName.clear();
    m_undo->setClean();
    emit fileStateChanged();
}

} // namespace isolab
