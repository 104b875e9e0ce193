// isolab examples: name and title of each bundled example.
#include "cli/CliSupport.h"
#include "cli/Commands.h"

namespace isolab::cli {

QList<OptionSpec> examplesOptions() {
    return {};
}

int runExamples(const QStringList& args, Io& io) {
    const Options opt("examples", args, examplesOptions(), /*wantsFile=*/false);
    const QStringList names = ProjectFile::exampleNames();
    qsizetype width = 0;
    for (const auto& n : names)
        width = std::max(width, n.size());
    for (const auto& n : names)
        io.out << n.leftJustified(width + 2) << ProjectFile::exampleTitle(n) << "\n";
    return Ok;
}

} // namespace isolab::cli
