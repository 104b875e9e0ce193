#include "Examples.h"

#include "ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMutex>

// Registers the compiled-in examples. (Global namespace on purpose: Q_INIT_RESOURCE declares
// the resource's init function where it is used, and the function is global.)
static void initExampleResources() { Q_INIT_RESOURCE(isolab_resources); }

namespace isolab {
namespace {

/// SPEC §4 order; any other bundled example follows alphabetically.
const QStringList kSpecOrder = {"driver-seat",        "negative-stiffness-vertical",
                                "anti-vibration-table", "series-negative-stiffness",
                                "horizontal-pendulum", "horizontal-zero-length",
                                "lacoste",            "air-spring",
                                "euler-spring",       "carrella-qzs",
                                "machine-mount",      "3d-table"};

} // namespace

QByteArray Examples::data(const QString& name) {
    static QMutex mutex;
    {
        QMutexLocker lock(&mutex);
        static bool initialized = false;
        if (!initialized) {
            initExampleResources();
            initialized = true;
        }
    }
    QFile f(":/examples/" + name + ".isolab");
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

namespace ProjectFile {

QStringList exampleNames() {
    Examples::data(defaultExample()); // registers the resources
    QStringList found = QDir(":/examples").entryList({"*.isolab"}, QDir::Files, QDir::Name);
    for (auto& n : found)
        n.chop(int(QStringLiteral(".isolab").size()));
    QStringList out;
    for (const auto& n : kSpecOrder)
        if (found.contains(n))
            out << n;
    for (const auto& n : found)
        if (!out.contains(n))
            out << n;
    return out;
}

QString exampleTitle(const QString& name) {
    const QByteArray data = Examples::data(name);
    if (data.isEmpty())
        return {};
    const QJsonDocument d = QJsonDocument::fromJson(data);
    return d.object().value("title").toString();
}

QString defaultExample() { return QStringLiteral("driver-seat"); }

} // namespace ProjectFile
} // namespace isolab
