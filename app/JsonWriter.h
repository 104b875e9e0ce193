#pragma once
// The project file's JSON layout: shortest round-trip numbers, escaped strings, compact
// one-line values and objects written member by member in a fixed order (the same document
// gives the same bytes). Qt's own writer sorts keys and reformats numbers: not byte-stable.
#include <QByteArray>
#include <QJsonValue>
#include <QString>

#include <string>

namespace isolab::json {

/// Shortest text that reads back as the same double; "null" for a non-finite value.
void appendNumber(QByteArray& out, double v);
void appendString(QByteArray& out, const QString& text);
void appendString(QByteArray& out, const std::string& text);
/// Any JSON value, compact on one line (", " and ": " separators, object keys sorted).
void appendValue(QByteArray& out, const QJsonValue& v);
/// A raw JSON value kept from a file (stored as compact text, e.g. in Design::extra).
std::string rawText(const QJsonValue& v);
/// The number as appendNumber writes it.
QString numberText(double v);

/// Accumulates `"key": value` members of one object on one line.
class ObjectWriter {
public:
    explicit ObjectWriter(QByteArray& out) : m_out(out) { m_out += '{'; }
    void key(const std::string& k);
    void number(const std::string& k, double v) {
        key(k);
        appendNumber(m_out, v);
    }
    void string(const std::string& k, const std::string& v) {
        key(k);
        appendString(m_out, v);
    }
    void raw(const std::string& k, const std::string& json) {
        key(k);
        m_out += QByteArray::fromStdString(json);
    }
    void close() { m_out += '}'; }
    QByteArray& out() { return m_out; }

private:
    QByteArray& m_out;
    bool m_first = true;
};

} // namespace isolab::json
