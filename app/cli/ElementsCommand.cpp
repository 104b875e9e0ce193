// isolab elements [TYPE] [--json]: the element catalogue as users read it. Everything printed
// comes from core/model/Catalogue (labels, formulas, parameter tables), so a new element type
// appears here without touching this file.
#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "model/Catalogue.hpp"

#include <QJsonDocument>

#include <algorithm>

namespace isolab::cli {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonObject paramJson(const ParamSpec& p) {
    QJsonObject o;
    o["key"] = q(p.key);
    o["label"] = q(p.label);
    o["unit"] = q(p.unit);
    o["default"] = num(p.defaultValue);
    o["bound"] = QString::fromUtf8(boundText(p.bound));
    o["optional"] = p.optional;
    o["balance_allowed"] = p.balanceAllowed;
    o["log_scale"] = p.logScale;
    o["integer"] = p.integer;
    o["description"] = q(p.tooltip);
    return o;
}

QJsonObject typeJson(const ElementType& t) {
    QJsonObject o;
    o["type"] = q(t.type);
    o["label"] = q(t.label);
    o["description"] = q(t.description);
    o["formula"] = q(t.formula);
    o["details"] = q(t.details);
    o["role"] = QString::fromUtf8(roleText(t.role));
    QJsonArray params;
    for (const auto& p : t.params)
        params.append(paramJson(p));
    o["parameters"] = params;
    QJsonArray choices;
    for (const auto& c : t.choices) {
        QJsonArray values;
        for (const auto& v : c.values)
            values.append(q(v));
        choices.append(QJsonObject{{"key", q(c.key)},
                                   {"label", q(c.label)},
                                   {"values", values},
                                   {"default", q(c.defaultValue)}});
    }
    o["choices"] = choices;
    o["has_children"] = t.extra == ElementExtra::Children;
    o["has_expression"] = t.extra == ElementExtra::Expression;
    o["has_table"] = t.extra == ElementExtra::Table;
    return o;
}

/// Wraps plain text at `width` columns with an indent (the details paragraphs are long).
QString wrap(const QString& text, int width, const QString& indent) {
    QString out, line;
    for (const QString& w : text.split(' ', Qt::SkipEmptyParts)) {
        if (!line.isEmpty() && indent.size() + line.size() + 1 + w.size() > width) {
            out += indent + line + "\n";
            line.clear();
        }
        line += (line.isEmpty() ? "" : " ") + w;
    }
    if (!line.isEmpty())
        out += indent + line + "\n";
    return out;
}

/// Left-aligned columns (the shared Table right-aligns, which suits numbers, not words).
QString columns(const QList<QStringList>& rows, const QString& indent) {
    QList<qsizetype> width;
    for (const auto& r : rows)
        for (qsizetype i = 0; i < r.size(); ++i) {
            if (i >= width.size())
                width << 0;
            width[i] = std::max(width[i], r[i].size());
        }
    QString s;
    for (const auto& r : rows) {
        QString l = indent;
        for (qsizetype i = 0; i < r.size(); ++i)
            l += i + 1 < r.size() ? r[i].leftJustified(width[i] + 2) : r[i];
        while (l.endsWith(' ')) // an empty last column leaves no trailing blanks
            l.chop(1);
        s += l + "\n";
    }
    return s;
}

QString flags(const ParamSpec& p) {
    QStringList f;
    if (p.optional)
        f << "optional";
    if (p.balanceAllowed)
        f << "balance";
    if (p.logScale)
        f << "log";
    if (p.integer)
        f << "integer";
    return f.join(", ");
}

QString typeText(const ElementType& t) {
    QString s;
    QTextStream o(&s);
    o << q(t.type) << " - " << q(t.label) << " (" << roleText(t.role) << " system)\n\n";
    o << wrap(q(t.description), 96, "  ") << "\n";
    o << "potential:\n" << wrap(q(t.formula), 96, "  ") << "\n";
    o << wrap(q(t.details), 96, "  ") << "\n";
    if (!t.params.empty()) {
        o << "parameters:\n";
        QList<QStringList> rows{{"key", "label", "unit", "default", "bound", "flags"}};
        for (const auto& p : t.params)
            rows.append({q(p.key), q(p.label), p.unit.empty() ? "-" : q(p.unit),
                         cell(p.defaultValue, 6), QString::fromUtf8(boundText(p.bound)),
                         flags(p)});
        o << columns(rows, "  ") << "\n";
        for (const auto& p : t.params)
            o << "  " << q(p.key) << ": " << q(p.tooltip) << "\n";
        o << "\n";
    }
    for (const auto& c : t.choices) {
        QStringList values;
        for (const auto& v : c.values)
            values << q(v);
        o << "choice " << q(c.key) << " (" << q(c.label) << "): " << values.join(" | ")
          << ", default " << q(c.defaultValue) << "\n\n";
    }
    o << wrap("Every element also takes an optional \"name\", an optional \"center\" (m or rad: "
              "the element's own zero is at q = center) and \"enabled\" (false leaves it out of "
              "the analysis).",
              96, "");
    return s;
}

} // namespace

QList<OptionSpec> elementsOptions() {
    return {{"--json", "", "print a JSON array of element types"}};
}

int runElements(const QStringList& args, Io& io) {
    // The TYPE is the one positional argument; Options parses the flags (and --help).
    QStringList rest;
    QString type;
    for (const QString& a : args) {
        if (type.isEmpty() && !a.startsWith('-'))
            type = a;
        else
            rest << a;
    }
    const Options opt("elements", rest, elementsOptions(),
                      /*wantsFile=*/false);

    std::vector<const ElementType*> shown;
    if (type.isEmpty()) {
        for (const auto& t : elementCatalogue())
            shown.push_back(&t);
    } else if (const ElementType* t = findElementType(type.toStdString())) {
        shown.push_back(t);
    } else {
        QStringList known;
        for (const auto& k : elementCatalogue())
            known << q(k.type);
        throw usageError(QStringLiteral("unknown element type \"%1\"; known types: %2")
                             .arg(type, known.join(", ")));
    }

    if (opt.has("--json")) {
        QJsonArray a;
        for (const ElementType* t : shown)
            a.append(typeJson(*t));
        io.out << QJsonDocument(a).toJson(QJsonDocument::Indented);
        return Ok;
    }
    if (!type.isEmpty()) {
        io.out << typeText(*shown.front());
        return Ok;
    }
    QList<QStringList> rows{{"type", "label", "system", "description"}};
    for (const ElementType* t : shown)
        rows.append({q(t->type), q(t->label), QString::fromUtf8(roleText(t->role)),
                     q(t->description)});
    io.out << columns(rows, "") << "\nisolab elements TYPE explains one type: its potential, its "
                              "parameters and their units.\n";
    return Ok;
}

} // namespace isolab::cli
