#include "DesignText.h"

#include "Units.h"
#include "model/DesignFields.hpp"
#include "model/ParamPath.hpp"

#include <QRegularExpression>

#include <optional>

namespace isolab::DesignText {

namespace {

std::optional<ParameterDescription> describe(const Design& d, const QString& path) {
    try {
        return describeParameter(d, path.toStdString());
    } catch (const DesignError&) {
        return std::nullopt;
    }
}

QString title(const ParameterDescription& p) {
    const QString label = QString::fromStdString(p.label);
    return p.element.empty() ? label : QString::fromStdString(p.element) + QStringLiteral(": ") + label;
}

/// The design field whose relation names `path` for a pair of its values ("range" for the
/// ordering of range[0] and range[1]), or nullptr.
const DesignField* pairField(const QString& path) {
    for (const DesignField& f : designFields())
        if (*f.relationPath && path == QLatin1String(f.relationPath))
            return &f;
    return nullptr;
}

/// The display unit of a design field's value.
units::DisplayUnit unitOf(const DesignField& f, Coordinate c) {
    if (f.inQUnits)
        return units::forCoordinate(c);
    if (*f.unit)
        return {QString::fromUtf8(f.unitFor(c).c_str()), 1.0};
    return units::forQuantity(f.quantity, c);
}

const QString kNumber = QStringLiteral(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)");

/// Replaces every match of `re` (its captures 1… numbers in SI) by the numbers in `unit`.
QString convert(QString text, const QRegularExpression& re, const units::DisplayUnit& unit,
                const QString& pattern) {
    QString out;
    qsizetype last = 0;
    auto it = re.globalMatch(text);
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        out += text.mid(last, m.capturedStart() - last);
        QString piece = pattern;
        for (int i = 1; i <= re.captureCount(); ++i)
            piece = piece.arg(units::format(m.captured(i).toDouble(), unit));
        out += piece;
        last = m.capturedEnd();
    }
    out += text.mid(last);
    return out;
}

} // namespace

QString parameterTitle(const Design& d, const QString& path) {
    const auto p = describe(d, path);
    return p ? title(*p) : path;
}

QString displayError(const QString& what, const Design& d) {
    const Coordinate c = d.payload.coordinate;
    QString path, message = what;
    // DesignError::what() is "PATH: message" when it names a path.
    static const QRegularExpression prefix(QStringLiteral(R"(^([A-Za-z_][A-Za-z0-9_.\[\]]*): )"));
    if (const auto m = prefix.match(what); m.hasMatch()) {
        path = m.captured(1);
        message = what.mid(m.capturedEnd());
    }
    const auto p = path.isEmpty() ? std::nullopt : describe(d, path);

    // Positions along q: the range and the operating point are always in q units.
    static const QRegularExpression range(QStringLiteral(R"(range \[(%1), (%1)\])").arg(kNumber));
    message = convert(message, range, units::forCoordinate(c), QStringLiteral("range [%1, %2]"));
    // A relation between two values of one field names the pair ("range: … got [a, b]"): both
    // in the field's unit.
    if (const DesignField* f = path.isEmpty() ? nullptr : pairField(path)) {
        static const QRegularExpression pair(QStringLiteral(R"(got \[(%1), (%1)\])").arg(kNumber));
        if (const units::DisplayUnit unit = unitOf(*f, c); !unit.symbol.isEmpty())
            message = convert(message, pair, unit, QStringLiteral("got [%1, %2]"));
    }
    if (p) {
        const units::DisplayUnit unit =
            p->inQUnits ? units::forCoordinate(c) : units::forQuantity(p->quantity, c);
        static const QRegularExpression got(QStringLiteral(R"(got (%1)(?![\w\]]))").arg(kNumber));
        if (!unit.symbol.isEmpty())
            message = convert(message, got, unit, QStringLiteral("got %1"));
        return QStringLiteral("%1 (%2): %3").arg(title(*p), path, message);
    }
    return path.isEmpty() ? message : path + QStringLiteral(": ") + message;
}

} // namespace isolab::DesignText
