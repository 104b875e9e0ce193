// libFuzzer target: ProjectFile::fromJson (parse, migrate, validate, Model::build) on any bytes.
// Properties checked besides "no crash, no sanitizer report, no leak, no hang":
//  * a refused file gives a ProjectFileError with a non-empty message naming the source;
//  * an accepted file survives toJson -> fromJson, and toJson of that is byte-identical.
#include "ProjectFile.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

using isolab::ProjectFile::fromJson;
using isolab::ProjectFile::toJson;

namespace {
[[noreturn]] void die(const char* what, const QByteArray& detail) {
    std::fprintf(stderr, "fuzz property violated: %s\n%s\n", what, detail.constData());
    std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    // A base folder that does not exist: relative CSV names resolve to nothing.
    const QString base = QStringLiteral("/nonexistent-isolab-fuzz");
    isolab::ProjectDocument doc;
    try {
        doc = fromJson(bytes, QStringLiteral("fuzz.isolab"), base);
    } catch (const isolab::ProjectFileError& e) {
        if (e.message().isEmpty() || !e.message().startsWith(QStringLiteral("fuzz.isolab")))
            die("refusal without a message naming the file", e.what());
        return 0;
    }
    const QByteArray once = toJson(doc);
    try {
        const isolab::ProjectDocument again = fromJson(once, QStringLiteral("roundtrip"), base);
        if (toJson(again) != once)
            die("toJson(fromJson(toJson(doc))) differs from toJson(doc)", once);
    } catch (const isolab::ProjectFileError& e) {
        die("an accepted design was refused after writing it", QByteArray(e.what()) + "\n" + once);
    }
    return 0;
}
