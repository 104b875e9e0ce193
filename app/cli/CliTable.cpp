#include "cli/CliTable.h"

namespace isolab::cli {

QJsonValue Cell::json() const {
    switch (m_kind) {
    case Kind::Flag:
        return m_flag;
    case Kind::Text:
        return m_text;
    case Kind::Number:
        break;
    }
    return num(m_number);
}

std::optional<QString> Cell::csv() const {
    switch (m_kind) {
    case Kind::Flag:
        return m_flag ? QStringLiteral("1") : QStringLiteral("0");
    case Kind::Text:
        return std::nullopt;
    case Kind::Number:
        break;
    }
    return m_number ? csvNumber(*m_number) : QString();
}

QString Cell::table() const {
    switch (m_kind) {
    case Kind::Flag:
        return m_flag ? QStringLiteral("yes") : QStringLiteral("no");
    case Kind::Text:
        return m_text;
    case Kind::Number:
        break;
    }
    return cell(m_number);
}

} // namespace isolab::cli
