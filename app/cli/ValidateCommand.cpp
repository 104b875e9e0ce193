// isolab validate FILE: "ok" (and the warnings), or the problem with its JSON path (exit 2).
#include "cli/CliSupport.h"
#include "cli/Commands.h"

namespace isolab::cli {

QList<OptionSpec> validateOptions() {
    return {};
}

int runValidate(const QStringList& args, Io& io) {
    const Options opt("validate", args, validateOptions());
    const ProjectDocument doc = loadWholeProject(opt.file(), io, /*quiet=*/true);
    for (const auto& w : doc.warnings)
        io.out << "warning: " << w << "\n";
    io.out << "ok\n";
    return Ok;
}

} // namespace isolab::cli
