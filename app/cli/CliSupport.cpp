#include "cli/CliSupport.h"

#include "cli/AxisCommand.h"

#include <QFile>
#include <QJsonDocument>
#include <QSaveFile>

#include <algorithm>
#include <cmath>

namespace isolab::cli {

Options::Options(const QString& command, const QStringList& args, const QList<OptionSpec>& specs,
                 bool wantsFile)
    : m_command(command) {
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a == "--help" || a == "-h")
            throw HelpRequested{commandHelp(command, specs)};
        if (a.startsWith("-") && a.size() > 1 && !(a[1].isDigit() || a[1] == '.')) {
            QString name = a, inlineValue;
            bool hasInline = false;
            if (const auto eq = a.indexOf('='); eq > 0) {
                name = a.left(eq);
                inlineValue = a.mid(eq + 1);
                hasInline = true;
            }
            const OptionSpec* spec = nullptr;
            for (const auto& s : specs)
                if (s.name == name)
                    spec = &s;
            if (!spec)
                throw usageError(QStringLiteral("unknown option %1 (see isolab %2 --help)")
                                     .arg(name, command));
            if (m_values.contains(name) && !spec->repeatable)
                throw usageError(QStringLiteral("%1 given twice").arg(name));
            if (spec->valueName.isEmpty()) {
                if (hasInline)
                    throw usageError(QStringLiteral("%1 takes no value").arg(name));
                m_values.insert(name, QString());
            } else if (hasInline) {
                m_values.insert(name, inlineValue);
            } else {
                if (i + 1 >= args.size())
                    throw usageError(
                        QStringLiteral("%1 needs a value (%2)").arg(name, spec->valueName));
                m_values.insert(name, args[++i]);
            }
            m_all[name] << m_values.value(name);
            continue;
        }
        if (wantsFile && m_file.isEmpty()) {
            m_file = a;
            continue;
        }
        throw usageError(QStringLiteral("unexpected argument \"%1\" (see isolab %2 --help)")
                             .arg(a, command));
    }
    if (wantsFile && m_file.isEmpty())
        throw usageError(QStringLiteral("missing FILE (a path or example:NAME; see isolab %1 "
                                        "--help)")
                             .arg(command));
    for (const auto& s : specs)
        if (s.required && !m_values.contains(s.name))
            throw usageError(QStringLiteral("missing %1 (see isolab %2 --help)").arg(s.name, command));
}

QString Options::required(const QString& name) const {
    if (!has(name))
        throw usageError(QStringLiteral("missing %1 (see isolab %2 --help)").arg(name, m_command));
    return value(name);
}

namespace {
double parseNumber(const QString& text, const QString& what) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw usageError(QStringLiteral("%1: expected a number, got \"%2\"").arg(what, text));
    return v;
}
} // namespace

double Options::number(const QString& name, double fallback) const {
    return has(name) ? parseNumber(value(name), name) : fallback;
}

double Options::requiredNumber(const QString& name) const {
    return parseNumber(required(name), name);
}

int Options::integer(const QString& name, int fallback) const {
    if (!has(name))
        return fallback;
    bool ok = false;
    const int v = value(name).trimmed().toInt(&ok);
    if (!ok)
        throw usageError(
            QStringLiteral("%1: expected a whole number, got \"%2\"").arg(name, value(name)));
    return v;
}

std::vector<double> Options::numberList(const QString& name) const {
    std::vector<double> out;
    if (!has(name))
        return out;
    for (const QString& part : value(name).split(',', Qt::SkipEmptyParts))
        out.push_back(parseNumber(part, name));
    if (out.empty())
        throw usageError(QStringLiteral("%1: expected a comma-separated list of numbers").arg(name));
    return out;
}

void Options::exclusive(const QStringList& names) const {
    QStringList given;
    for (const auto& n : names)
        if (has(n))
            given << n;
    if (given.size() > 1)
        throw usageError(given.join(" and ") + " cannot be combined");
}

QList<OptionSpec> outputOptions(const QString& what, bool csv) {
    QList<OptionSpec> o{{"--json", "", "print " + what + " as JSON"}};
    if (csv)
        o.append({"--csv", "OUT", "write " + what + " to OUT (- for standard output)"});
    return o;
}

int requiredSteps(const Options& opt, const QString& command, int most) {
    if (!opt.has("--steps"))
        throw usageError("missing --steps (see isolab " + command + " --help)");
    const int steps = opt.integer("--steps", 0);
    if (steps < 1 || steps > most)
        throw usageError(QStringLiteral("--steps: must be between 1 and %1").arg(most));
    return steps;
}

QString commandHelp(const QString& command, const QList<OptionSpec>& specs) {
    QString s;
    for (const auto& c : commands())
        if (c.name == command)
            s += "usage: isolab " + c.name + (synopsis(c).isEmpty() ? "" : " " + synopsis(c)) +
                 "\n\n" + c.summary + "\n";
    // Every command that reads FILE takes --axis (AxisCommand.h).
    QList<OptionSpec> all = specs;
    bool perAxis = false;
    for (const auto& c : commands())
        if (c.name == command && c.operands == "FILE" && command != "validate")
            perAxis = true;
    if (perAxis)
        all << axisOption();
    if (!all.isEmpty()) {
        s += "\noptions:\n";
        qsizetype width = 0;
        for (const auto& o : all)
            width = std::max(width, o.name.size() + (o.valueName.isEmpty() ? 0 : o.valueName.size() + 1));
        for (const auto& o : all) {
            const QString left = o.name + (o.valueName.isEmpty() ? "" : " " + o.valueName);
            s += "  " + left.leftJustified(width + 2) + o.help + "\n";
        }
    }
    if (perAxis)
        s += axisHelpNote();
    s += "\nFILE is a path or example:NAME (isolab examples lists them). Exit status: 0 ok, 1 the\n"
         "analysis could not produce the result, 2 bad usage or bad input.\n";
    return s;
}

ProjectDocument loadProject(const QString& file, Io& io, bool quiet) {
    return selectAxis(loadWholeProject(file, io, quiet), io);
}

ProjectDocument loadWholeProject(const QString& file, Io& io, bool quiet) {
    try {
        ProjectDocument doc = ProjectFile::read(file);
        if (!quiet && !io.axisRun)
            for (const auto& w : doc.warnings)
                io.err << "warning: " << w << "\n";
        return doc;
    } catch (const ProjectFileError& e) {
        throw usageError(e.message());
    }
}

QJsonValue num(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }
QJsonValue num(const std::optional<double>& v) { return v ? num(*v) : QJsonValue(QJsonValue::Null); }
QJsonArray numArray(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v)
        a.append(num(x));
    return a;
}

QString statusString(Status s) { return QString::fromUtf8(statusText(s)); }

QString statusLine(Status s, const std::string& reason) {
    return statusString(s) + (reason.empty() ? QString() : ": " + QString::fromStdString(reason));
}

QString jsonText(const QJsonObject& o) {
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented));
}

QString cell(double v, int digits) {
    if (!std::isfinite(v))
        return QStringLiteral("—");
    if (v == 0)
        return QStringLiteral("0");
    return QString::number(v, 'g', digits);
}
QString cell(const std::optional<double>& v, int digits) {
    return v ? cell(*v, digits) : QStringLiteral("—");
}

QString Table::text() const {
    QList<qsizetype> width;
    for (const auto& h : m_header)
        width << h.size();
    const bool units =
        std::any_of(m_units.begin(), m_units.end(), [](const QString& u) { return !u.isEmpty(); });
    for (const auto& r : units ? m_rows + QList<QStringList>{m_units} : m_rows)
        for (qsizetype i = 0; i < r.size() && i < width.size(); ++i)
            width[i] = std::max(width[i], r[i].size());
    QString s;
    auto line = [&](const QStringList& r) {
        QString l;
        for (qsizetype i = 0; i < r.size() && i < width.size(); ++i)
            l += (i ? "  " : "") + r[i].rightJustified(width[i]);
        s += l + "\n";
    };
    line(m_header);
    if (units)
        line(m_units);
    QStringList rule;
    for (auto w : width)
        rule << QString(w, '-');
    line(rule);
    for (const auto& r : m_rows)
        line(r);
    return s;
}

QString csvNumber(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 17) : QString();
}

void writeCsvText(const QString& path, const QStringList& header,
                  const std::vector<QStringList>& rows, Io& io) {
    QString text = header.join(',') + "\n";
    for (const auto& r : rows)
        text += r.join(',') + "\n";
    if (path == "-") {
        io.out << text;
        return;
    }
    QSaveFile f(path);
    const QByteArray bytes = text.toUtf8();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        throw usageError(QStringLiteral("%1: cannot write the CSV file (%2)")
                             .arg(path, f.errorString()));
}

} // namespace isolab::cli
