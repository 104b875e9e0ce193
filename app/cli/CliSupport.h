#pragma once
// Shared helpers of the sub-commands: option parsing (with per-command --help), loading a
// project, JSON and table output that never prints NaN, CSV files.
#include "ProjectFile.h"
#include "analysis/Status.hpp"
#include "cli/Cli.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QMap>
#include <QString>
#include <QStringList>

#include <optional>
#include <stdexcept>
#include <vector>

namespace isolab::cli {

/// A failure that ends a sub-command with an exit code and a one-line message.
class CliError : public std::runtime_error {
public:
    CliError(int code, const QString& message)
        : std::runtime_error(message.toStdString()), m_code(code) {}
    int code() const { return m_code; }

private:
    int m_code;
};
/// Bad usage or bad input: exit 2.
inline CliError usageError(const QString& m) { return CliError(BadInput, m); }
/// The analysis could not produce the result: exit 1.
inline CliError analysisError(const QString& m) { return CliError(AnalysisFailed, m); }

/// `--help` was given: print the text and exit 0.
struct HelpRequested {
    QString text;
};


/// Parsed arguments of one sub-command: one positional FILE (when `wantsFile`) and options.
class Options {
public:
    /// Throws CliError (usage) for unknown options, missing values, a missing required option
    /// or a missing FILE, and HelpRequested for --help / -h.
    Options(const QString& command, const QStringList& args, const QList<OptionSpec>& specs,
            bool wantsFile = true);

    const QString& file() const { return m_file; }
    bool has(const QString& name) const { return m_values.contains(name); }
    QString value(const QString& name, const QString& fallback = {}) const {
        return m_values.value(name, fallback);
    }
    /// Every value of a repeatable option, in the order given (empty when absent).
    QStringList values(const QString& name) const { return m_all.value(name); }
    /// A required option's value.
    QString required(const QString& name) const;
    /// A finite number (throws usage error naming the option).
    double number(const QString& name, double fallback) const;
    double requiredNumber(const QString& name) const;
    int integer(const QString& name, int fallback) const;
    /// Comma-separated finite numbers.
    std::vector<double> numberList(const QString& name) const;
    /// Exactly one of the given output options (e.g. --json, --csv) may be present.
    void exclusive(const QStringList& names) const;

private:
    QString m_command;
    QString m_file;
    QMap<QString, QString> m_values;
    QMap<QString, QStringList> m_all;
};

/// The output options of a command that prints `what`: --json, and --csv OUT unless `csv` is
/// false. Checked with Options::exclusive({"--json", "--csv"}).
QList<OptionSpec> outputOptions(const QString& what, bool csv = true);
/// The value of option `name` among `values` (text → enum), `fallback` when it is absent;
/// anything else is a usage error listing the choices.
template <class E>
E choiceOption(const Options& opt, const QString& name, const QString& fallback,
               const QList<std::pair<QString, E>>& values) {
    const QString given = opt.value(name, fallback);
    QStringList names;
    for (const auto& [text, value] : values) {
        if (text == given)
            return value;
        names << text;
    }
    const QString last = names.takeLast();
    throw usageError(QStringLiteral("%1: expected %2 or %3, got \"%4\"")
                         .arg(name, names.join(", "), last, given));
}

/// The required --steps N of a study, between 1 and `most`.
int requiredSteps(const Options& opt, const QString& command, int most);

/// Help text of a sub-command (from the command table and its options).
QString commandHelp(const QString& command, const QList<OptionSpec>& specs);

/// Reads the project (a path or example:NAME); ProjectFileError becomes a usage error (2).
/// Warnings go to `io.err` as "warning: …" unless `quiet`.
/// In a multi-axis project: the axis `io.axis` names (see AxisCommand.h; without one, several
/// axes throw AxesRequested and the command runs once per axis).
ProjectDocument loadProject(const QString& file, Io& io, bool quiet = false);
/// The whole project, every axis (validate, report).
ProjectDocument loadWholeProject(const QString& file, Io& io, bool quiet = false);

/// A JSON number, or null when not finite.
QJsonValue num(double v);
QJsonValue num(const std::optional<double>& v);
QJsonArray numArray(const std::vector<double>& v);

/// A status as JSON and the CLI spell it (statusText: snake_case, SPEC §3).
QString statusString(Status s);
/// "status: reason" for stderr and text output ("status" alone without a reason).
QString statusLine(Status s, const std::string& reason);

/// Indented JSON text of an object, ending in a newline.
QString jsonText(const QJsonObject& o);

/// A number for a table: `digits` significant digits, "—" when not finite or absent.
QString cell(double v, int digits = 6);
QString cell(const std::optional<double>& v, int digits = 6);

/// A plain-text table: columns right-aligned to the widest cell.
class Table {
public:
    explicit Table(QStringList header) : m_header(std::move(header)) {}
    /// A second header line with each column's unit; not printed when every unit is empty.
    void setUnits(QStringList units) { m_units = std::move(units); }
    void add(QStringList row) { m_rows << row; }
    QString text() const;

private:
    QStringList m_header;
    QStringList m_units;
    QList<QStringList> m_rows;
};

/// Writes CSV (header + rows, each cell already written as text: see writeCsvRows in
/// CliTable.h) to `path` ("-" = standard output). Throws CliError (2) when the file cannot be
/// written.
void writeCsvText(const QString& path, const QStringList& header,
                  const std::vector<QStringList>& rows, Io& io);

/// Full-precision text of a number for CSV ("" when not finite).
QString csvNumber(double v);

} // namespace isolab::cli
