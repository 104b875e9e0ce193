#include "Migrations.h"

#include <QJsonArray>
#include <QJsonValue>

#include <array>

namespace isolab::Migrations {
namespace {

/// Renames the key `from` to `to` in every element object of a list (recursing into series).
void renameElementKey(QJsonArray& list, const QString& from, const QString& to) {
    for (qsizetype i = 0; i < list.size(); ++i) {
        if (!list[i].isObject())
            continue;
        QJsonObject e = list[i].toObject();
        if (e.contains(from) && !e.contains(to)) {
            e.insert(to, e.value(from));
            e.remove(from);
        }
        if (e.value("elements").isArray()) {
            QJsonArray children = e.value("elements").toArray();
            renameElementKey(children, from, to);
            e.insert("elements", children);
        }
        list[i] = e;
    }
}

/// Version 0 (the pre-release drafts) → 1:
/// * `"damping": c` (a bare number) became `"damping": {"viscous": c}`;
/// * `"recenter"` became `"added_recenter"`;
/// * an element's `"kind"` became `"type"`.
void v0to1(QJsonObject& root) {
    if (root.value("damping").isDouble())
        root.insert("damping", QJsonObject{{"viscous", root.value("damping")}});
    if (root.contains("recenter") && !root.contains("added_recenter")) {
        root.insert("added_recenter", root.value("recenter"));
        root.remove("recenter");
    }
    for (const char* list : {"original", "added"}) {
        if (!root.value(list).isArray())
            continue;
        QJsonArray a = root.value(list).toArray();
        renameElementKey(a, "kind", "type");
        root.insert(list, a);
    }
}

/// Version 1 → 2 only adds keys (SPEC §2: excitation.random, …): nothing to change.
void v1to2(QJsonObject&) {}

using Step = void (*)(QJsonObject&);
/// steps[v] migrates version v to v + 1.
constexpr std::array<Step, kCurrentVersion - kOldestVersion> steps = {&v0to1, &v1to2};

} // namespace

void migrate(QJsonObject& root, int fromVersion, QStringList& notes) {
    for (int v = fromVersion; v < kCurrentVersion; ++v) {
        const QJsonObject before = root;
        steps[static_cast<std::size_t>(v - kOldestVersion)](root);
        const bool changed = root != before;
        root.insert("version", v + 1);
        if (changed) // a step that only adds keys (1 → 2) is no news to the user
            notes << QStringLiteral("migrated from format version %1 to %2 (saving writes the "
                                    "new format)")
                         .arg(v)
                         .arg(v + 1);
    }
}

} // namespace isolab::Migrations
