#include "Project.h"

#include "DesignText.h"
#include "ProjectFile.h"
#include "commands/SetParameterCommand.h"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QFileInfo>
#include <QUndoStack>

namespace isolab {

namespace {
bool builds(const Design& d, QString* error) {
    std::string why;
    if (designBuilds(d, error ? &why : nullptr))
        return true;
    if (error)
        *error = QString::fromStdString(why);
    return false;
}
} // namespace

Project::Project(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
    connect(m_undo, &QUndoStack::cleanChanged, this, &Project::fileStateChanged);
}

Project::~Project() = default;

QString Project::parameterTitle(const QString& path) const {
    return DesignText::parameterTitle(m_design, path);
}

QString Project::displayName() const { return originDisplayName(origin()); }

QString Project::origin() const {
    if (!m_filePath.isEmpty())
        return m_filePath;
    if (!m_exampleName.isEmpty())
        return QStringLiteral("example:") + m_exampleName;
    return {};
}

QString Project::originDisplayName(const QString& origin) {
    if (origin.startsWith(QStringLiteral("example:")))
        return origin.mid(8) + QStringLiteral(".isolab");
    if (!origin.isEmpty())
        return QFileInfo(origin).fileName();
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
            ch.path = QString::fromStdString(c.path);
            const std::string& p = c.path;
            ch.oldBalanced = isBalanced(m_design, p);
            ch.oldValue = ch.oldBalanced ? 0.0 : getParameter(m_design, p);
            ch.newValue = c.value;
            isolab::setParameter(candidate, p, c.value);
            list.push_back(ch);
        }
    } catch (const DesignError& e) {
        if (error)
            *error = DesignText::displayError(QString::fromStdString(e.what()), m_design);
        emit designChanged(); // a preview may have been dropped
        return false;
    }
    // Refuse a value that breaks a design that was fine; accept edits of a broken design so the
    // user can repair it step by step.
    QString why;
    if (!builds(candidate, &why) && builds(m_design, nullptr)) {
        if (error)
            *error = DesignText::displayError(why, candidate);
        emit designChanged();
        return false;
    }
    QString name = text;
    if (name.isEmpty())
        name = changes.size() == 1 ? tr("Set %1").arg(
                                         parameterTitle(QString::fromStdString(changes.front().path)))
                                   : tr("Set %1 parameters").arg(changes.size());
    m_undo->push(new SetParameterCommand(this, list, name));
    return true;
}

bool Project::setParameter(const QString& path, double value, QString* error) {
    return setParameters({{path.toStdString(), value}}, {}, error);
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
            this, {ch},
            (balanced ? tr("Balance %1") : tr("Fix %1")).arg(parameterTitle(path))));
        return true;
    } catch (const DesignError& e) {
        if (error)
            *error = DesignText::displayError(QString::fromStdString(e.what()), m_design);
        return false;
    }
}

void Project::editDesign(const Design& after, const QString& text) {
    m_preview.reset();
    m_undo->push(new EditDesignCommand(this, m_design, after, text));
}

bool Project::tryEditDesign(const Design& after, const QString& text, QString* why) {
    QString reason;
    if (!builds(after, &reason) && builds(m_design, nullptr)) {
        if (why)
            *why = DesignText::displayError(reason, after);
        return false;
    }
    editDesign(after, text);
    return true;
}

void Project::preview(const QList<ParamChange>& changes) {
    Design d = m_design;
    try {
        for (const ParamChange& c : changes)
            isolab::setParameter(d, c.path, c.value);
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
    // Name what the drag changed (a two-way handle also reports the axis that did not move).
    QStringList moved;
    for (const ParamChange& c : changes) {
        const QString path = QString::fromStdString(c.path);
        try {
            if (isBalanced(m_design, c.path) || getParameter(m_design, c.path) != c.value)
                moved << parameterTitle(path);
        } catch (const DesignError&) {
            moved << path; // setParameters reports it
        }
    }
    QString text = tr("Drag handle");
    if (moved.size() == 1)
        text = tr("Drag %1").arg(moved.front());
    else if (moved.size() == 2)
        text = tr("Drag %1 and %2").arg(moved[0], moved[1]);
    return setParameters(changes, text, error);
}

void Project::open(const QString& pathOrExample) {
    const ProjectDocument doc = ProjectFile::read(pathOrExample);
    const bool example = pathOrExample.startsWith(QStringLiteral("example:"));
    resetDocument(doc, example ? pathOrExample : QFileInfo(pathOrExample).absoluteFilePath());
    m_warnings = doc.warnings;
    emit fileStateChanged();
}

void Project::reset(const Design& design, const QString& path, const QJsonObject& view) {
    m_undo->clear();
    m_design = design;
    m_multi.reset();
    m_preview.reset();
    const bool example = path.startsWith(QStringLiteral("example:"));
    m_filePath = example ? QString() : path;
    m_exampleName = example ? path.mid(8) : QString();
    m_view = view;
    m_warnings.clear();
    m_undo->setClean();
    emit axesChanged();
    emit designChanged();
    emit fileStateChanged();
}

QByteArray Project::toBytes() const { return ProjectFile::toJson(document()); }

void Project::save(const QString& path) {
    ProjectFile::write(path, document()); // throws: the document stays dirty and keeps its old name
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_exampleName.clear();
    m_undo->setClean();
    emit fileStateChanged();
}

} // namespace isolab
