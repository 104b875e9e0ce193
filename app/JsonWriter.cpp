#include "JsonWriter.h"

#include <QJsonArray>
#include <QJsonObject>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace isolab::json {

void appendNumber(QByteArray& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    if (v == 0) { // -0 too: a reader takes "-0" for the integer 0, so the sign cannot round trip
        out += "0";
        return;
    }
    char buf[64];
    const double a = std::abs(v);
    const auto fmt = (a >= 1e-4 && a < 1e15) ? std::chars_format::fixed
                                             : std::chars_format::scientific;
    auto r = std::to_chars(buf, buf + sizeof buf, v, fmt);
    out.append(buf, r.ptr - buf);
}

void appendString(QByteArray& out, const QString& text) {
    out += '"';
    for (const char c : text.toUtf8()) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    out += '"';
}

void appendString(QByteArray& out, const std::string& text) {
    appendString(out, QString::fromStdString(text));
}

void appendValue(QByteArray& out, const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: out += "null"; break;
    case QJsonValue::Bool: out += v.toBool() ? "true" : "false"; break;
    case QJsonValue::Double: appendNumber(out, v.toDouble()); break;
    case QJsonValue::String: appendString(out, v.toString()); break;
    case QJsonValue::Array: {
        out += '[';
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (i)
                out += ", ";
            appendValue(out, a[i]);
        }
        out += ']';
        break;
    }
    case QJsonValue::Object: {
        out += '{';
        const QJsonObject o = v.toObject();
        bool first = true;
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!first)
                out += ", ";
            first = false;
            appendString(out, it.key());
            out += ": ";
            appendValue(out, it.value());
        }
        out += '}';
        break;
    }
    }
}

std::string rawText(const QJsonValue& v) {
    QByteArray b;
    appendValue(b, v);
    return b.toStdString();
}

QString numberText(double v) {
    QByteArray b;
    appendNumber(b, v);
    return QString::fromUtf8(b);
}

void ObjectWriter::key(const std::string& k) {
    if (!m_first)
        m_out += ", ";
    m_first = false;
    appendString(m_out, k);
    m_out += ": ";
}

} // namespace isolab::json
