// The Design and Payload sections of the parameter panel: one row per design-level field of the
// table (model/DesignFields.hpp) in that section, so a new field needs no panel code.
#include "docks/ParameterDock.h"

#include "ParameterInfo.h"
#include "Project.h"

namespace isolab {

void ParameterDock::addDesignFieldRows(FieldPanel panel) {
    const Design& d = m_project->committedDesign();
    const Coordinate c = d.payload.coordinate;
    for (const DesignField& field : designFields()) {
        if (field.panel != panel || !field.appliesTo(d) || !field.existsIn(d))
            continue;
        const DesignField* f = &field; // the table is static: safe to keep in a handler
        const QString label = tr(*f->panelLabel ? f->panelLabel : f->label);
        switch (f->kind) {
        case FieldKind::Text:
            addText(label, QString::fromStdString(*f->text(const_cast<Design&>(d))),
                    [this, f, label](const QString& v) {
                        Design x = m_project->committedDesign();
                        *f->text(x) = v.toStdString();
                        return tryEditDesign(x, tr("Edit %1").arg(label.toLower()));
                    }, true);
            break;
        case FieldKind::Choice: {
            QStringList values;
            for (const char* v : f->choices)
                values << QString::fromLatin1(v);
            addChoice(label, values, QString::fromStdString(f->choiceText(d)),
                      [this, f, label](const QString& v) {
                          Design x = m_project->committedDesign();
                          f->set(x, choiceIndex(*f, v.toStdString()).value_or(0));
                          if (!tryEditDesign(x, tr("Set %1 %2").arg(label.toLower(), v)))
                              refreshValues();
                      });
            break;
        }
        case FieldKind::Number:
        case FieldKind::Integer:
            addNumber(QString::fromLatin1(f->path), label, displayUnit(*f, c), f->logScale,
                      f->bound, tr(f->tooltip), false, f->kind == FieldKind::Integer);
            break;
        }
    }
}

} // namespace isolab
