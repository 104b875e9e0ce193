#include "ProjectFile.h"

#include "JsonWriter.h"
#include "MultiAxisFile.h"
#include "model/Catalogue.hpp"
#include "model/DesignFields.hpp"

#include <QSaveFile>

#include <algorithm>
#include <cerrno>
#include <set>

namespace isolab {
namespace {

using json::appendNumber;
using json::appendString;
using json::ObjectWriter;

/// Extras of a section (payload.color for section payload), in key order. A kept key may
/// itself hold a dot (payload.color.rgb is the key color.rgb): written here too, not lost.
void writeSectionExtras(ObjectWriter& w, const Design& d, const std::string& section) {
    const std::string prefix = section + ".";
    for (const auto& [k, v] : d.extra)
        if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0)
            w.raw(k.substr(prefix.size()), v);
}

void appendPairs(QByteArray& out, const std::vector<std::array<double, 2>>& pairs) {
    out += '[';
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        out += i ? ", [" : "[";
        appendNumber(out, pairs[i][0]);
        out += ", ";
        appendNumber(out, pairs[i][1]);
        out += ']';
    }
    out += ']';
}

void writeElementFull(QByteArray& out, const ElementData& e);

void writeElementList(QByteArray& out, const std::vector<ElementData>& list) {
    if (list.empty()) {
        out += "[]";
        return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < list.size(); ++i) {
        out += "    ";
        writeElementFull(out, list[i]);
        out += i + 1 < list.size() ? ",\n" : "\n";
    }
    out += "  ]";
}

void writeElementFull(QByteArray& out, const ElementData& e) {
    ObjectWriter w(out);
    w.string("type", e.type);
    if (!e.name.empty())
        w.string("name", e.name);
    if (!e.enabled) {
        w.key("enabled");
        out += "false";
    }
    if (e.center != 0)
        w.number("center", e.center);
    const ElementType* t = findElementType(e.type);
    std::set<std::string> written;
    auto writeParam = [&](const std::string& key) {
        if (written.count(key))
            return;
        if (e.balance.count(key)) {
            w.string(key, "balance");
            written.insert(key);
        } else if (auto it = e.numbers.find(key); it != e.numbers.end()) {
            w.number(key, it->second);
            written.insert(key);
        }
    };
    if (t)
        for (const auto& p : t->params)
            writeParam(p.key);
    for (const auto& kv : e.numbers)
        writeParam(kv.first);
    for (const auto& k : e.balance)
        writeParam(k);
    std::set<std::string> choicesWritten;
    if (t)
        for (const auto& c : t->choices)
            if (auto it = e.choices.find(c.key); it != e.choices.end()) {
                w.string(c.key, it->second);
                choicesWritten.insert(c.key);
            }
    for (const auto& [k, v] : e.choices)
        if (!choicesWritten.count(k))
            w.string(k, v);
    if ((t && t->extra == ElementExtra::Children) || !e.children.empty()) {
        w.key("elements");
        out += '[';
        for (std::size_t i = 0; i < e.children.size(); ++i) {
            if (i)
                out += ", ";
            writeElementFull(out, e.children[i]);
        }
        out += ']';
    }
    if ((t && t->extra == ElementExtra::Expression) || !e.expression.empty()) {
        w.string("energy", e.expression);
        w.key("constants");
        ObjectWriter cw(out);
        for (const auto& [k, v] : e.constants)
            cw.number(k, v);
        cw.close();
    }
    if ((t && t->extra == ElementExtra::Table) || !e.points.empty() || !e.pointsFile.empty()) {
        w.key("points");
        if (!e.pointsFile.empty()) {
            appendString(out, e.pointsFile);
        } else {
            appendPairs(out, e.points);
        }
    }
    for (const auto& [k, v] : e.extra)
        w.raw(k, v);
    w.close();
}

// ---------------------------------------------------------------------------------------------
// Design-level fields, from the table of model/DesignFields.hpp.

void appendField(QByteArray& out, const DesignField& f, const Design& d) {
    switch (f.kind) {
    case FieldKind::Number:
    case FieldKind::Integer: appendNumber(out, f.get(d)); break;
    case FieldKind::Choice: appendString(out, f.choiceText(d)); break;
    case FieldKind::Text: appendString(out, *f.text(const_cast<Design&>(d))); break;
    }
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0 &&
           s[prefix.size()] == '.';
}

/// Whether any field at or below `section` is written for `d`.
bool sectionWritten(const Design& d, const std::string& section) {
    return std::any_of(designFields().begin(), designFields().end(), [&](const DesignField& f) {
        return (f.section() == section || startsWith(f.section(), section)) && f.writtenFor(d);
    });
}

/// Whether `f` belongs to the project rather than to an axis (multi-axis file, SPEC §2).
bool sharedField(const DesignField& f) { return isSharedAxisKey(f.path); }

/// The members of object `section` in table order; a subsection where its first field is.
/// `axisObject`: an axis of a multi-axis file, which leaves out the shared fields.
void writeSection(ObjectWriter& w, const Design& d, const std::string& section,
                  bool axisObject = false) {
    std::set<std::string> done;
    for (const DesignField& f : designFields()) {
        const std::string s = f.section();
        if (s == section) {
            if (f.writtenFor(d) && !(axisObject && sharedField(f))) {
                w.key(f.key());
                appendField(w.out(), f, d);
            }
            continue;
        }
        if (!startsWith(s, section))
            continue;
        const std::string sub = s.substr(0, s.find('.', section.size() + 1));
        if (!done.insert(sub).second || !sectionWritten(d, sub))
            continue;
        w.key(sub.substr(section.size() + 1));
        ObjectWriter sw(w.out());
        const RandomExcitation* r = sub == kRandomSection ? &*d.excitation.random : nullptr;
        if (r) { // the spectrum first: points inline or the CSV file (SPEC §1.5)
            if (!r->csvFile.empty()) {
                sw.string("csv", r->csvFile);
            } else {
                sw.key("psd");
                appendPairs(sw.out(), r->psd);
            }
        }
        writeSection(sw, d, sub);
        if (r)
            for (const auto& [k, v] : r->extra)
                sw.raw(k, v);
        sw.close();
    }
    writeSectionExtras(w, d, section);
}

/// Top-level member `key` made of design-level fields; false when nothing is written.
bool writeTopLevel(QByteArray& out, const Design& d, const std::string& key,
                   bool axisObject = false) {
    std::vector<const DesignField*> fields;
    for (const DesignField& f : designFields())
        if (topKey(f.path) == key)
            fields.push_back(&f);
    if (fields.empty())
        return false;
    if (fields.size() == 1 && fields[0]->path == key) { // a plain value (gravity)
        if (!fields[0]->writtenFor(d))
            return false;
        appendField(out, *fields[0], d);
    } else if (fields[0]->index() >= 0) { // a list (range)
        out += '[';
        for (std::size_t i = 0; i < fields.size(); ++i) {
            out += i ? ", " : "";
            appendField(out, *fields[i], d);
        }
        out += ']';
    } else { // an object (payload)
        ObjectWriter w(out);
        writeSection(w, d, key, axisObject);
        w.close();
    }
    return true;
}

/// The oldest version that holds the design: version 1 unless a version-2 field is written, so
/// older programs keep reading such files.
int versionFor(const Design& d) {
    int v = 1;
    for (const DesignField& f : designFields())
        if (f.writtenFor(d))
            v = std::max(v, f.version);
    return v;
}

} // namespace

namespace ProjectFile {

QByteArray designJson(const ProjectDocument& doc, bool axisObject,
                      const std::vector<std::pair<std::string, QByteArray>>& leading) {
    const Design& d = doc.design;
    QByteArray out;
    out += "{\n";
    bool first = true;
    auto member = [&](const std::string& key) { // std::string: a kept key may hold a NUL
        out += first ? "  " : ",\n  ";
        first = false;
        appendString(out, key);
        out += ": ";
    };
    for (const auto& [k, v] : leading) {
        member(k);
        out += v;
    }
    for (const char* key : fileTopLevelKeys()) {
        const std::string k = key;
        if (axisObject && (k == "format" || k == "version" || k == "view" || isSharedAxisKey(k)))
            continue;
        if (k == "format") {
            member(k);
            out += "\"isolab\"";
        } else if (k == "version") {
            member(k);
            appendNumber(out, versionFor(d));
        } else if (k == "original" || k == "added") {
            member(k);
            writeElementList(out, k == "original" ? d.original : d.added);
        } else if (k == "view") {
            member(k);
            json::appendValue(out, doc.view);
        } else {
            // Written only when it holds something; the member is undone otherwise.
            const qsizetype mark = out.size();
            const bool wasFirst = first;
            member(k);
            if (!writeTopLevel(out, d, k, axisObject)) {
                out.truncate(mark);
                first = wasFirst;
            }
        }
    }
    for (const auto& [k, v] : d.extra) {
        const auto dot = k.find('.');
        if (dot != std::string::npos && sectionWritten(d, k.substr(0, dot)))
            continue; // written inside its section
        member(k);
        out += QByteArray::fromStdString(v);
    }
    out += "\n}\n";
    return out;
}

QByteArray toJson(const ProjectDocument& doc) {
    if (doc.multiAxis && !writesAsOneAxis(*doc.multiAxis))
        return multiAxisJson(doc);
    if (doc.multiAxis) { // one axis and no version-2 key of the multi-axis form: version 1
        ProjectDocument single = doc;
        single.design = axisDesign(*doc.multiAxis, doc.multiAxis->axes.begin()->first);
        single.multiAxis.reset();
        return designJson(single, false, {});
    }
    return designJson(doc, false, {});
}

void write(const QString& path, const ProjectDocument& doc) {
    const QByteArray data = toJson(doc);
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        throw ProjectFileError(path, {}, "cannot save: " + f.errorString());
    // flush() before commit(): Qt 6.4's commit() returns true after a short write (disk full,
    // RLIMIT_FSIZE) that only the flush reports, and would rename a truncated file over the old.
    errno = 0;
    if (f.write(data) != data.size() || !f.flush()) {
        // After a short write Qt says "Unknown error"; errno still holds the cause (ENOSPC, EFBIG).
        const QString why = errno != 0 ? qt_error_string(errno) : f.errorString();
        f.cancelWriting();
        throw ProjectFileError(path, {}, "cannot save: " + why);
    }
    if (!f.commit())
        throw ProjectFileError(path, {}, "cannot save: " + f.errorString());
}

} // namespace ProjectFile
} // namespace isolab
