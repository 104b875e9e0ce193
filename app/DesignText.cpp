#include "DesignText.h"

#include "Units.h"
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
    if (path == QStringLiteral("range")) {
        static const QRegularExpression pair(QStringLiteral(R"(got \[(%1), (%1)\])").arg(kNumber));
        message = convert(message, pair, units::forCoordinate(c), QStringLiteral("got [%1, %2]"));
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
