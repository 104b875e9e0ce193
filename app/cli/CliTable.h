#pragma once
// A command's output table declared once: each column names its key (the JSON key, and the CSV
// and text-table header), its unit and how to read it from a row; printRows renders the same
// declaration as JSON, CSV or a text table, so the three outputs cannot drift apart.
#include "cli/CliSupport.h"

#include <functional>
#include <optional>
#include <vector>

namespace isolab::cli {

/// One value of a column: a number (null / empty / "—" when absent), a yes-no flag or a text.
class Cell {
public:
    Cell(std::optional<double> v) : m_number(v) {}
    Cell(double v) : m_number(v) {}
    Cell(bool flag) : m_kind(Kind::Flag), m_flag(flag) {}
    Cell(QString text) : m_kind(Kind::Text), m_text(std::move(text)) {}
    Cell(const char*) = delete; // would silently become a flag

    QJsonValue json() const;
    /// CSV carries numbers only: a flag is 1 or 0, a text is not written (nullopt).
    std::optional<QString> csv() const;
    QString table() const;
    /// A text column leaves out an empty value from the JSON row ("reason" only when there is one).
    bool omitInJson() const { return m_kind == Kind::Text && m_text.isEmpty(); }

private:
    enum class Kind { Number, Flag, Text };
    Kind m_kind = Kind::Number;
    std::optional<double> m_number;
    bool m_flag = false;
    QString m_text;
};

/// Where a column appears (a bit set).
enum Outputs { InJson = 1, InCsv = 2, InTable = 4, Everywhere = InJson | InCsv | InTable };

template <class Row>
struct Column {
    Column(QString key_, QString unit_, std::function<Cell(const Row&)> get_,
           int outputs_ = Everywhere, QString header_ = {})
        : key(std::move(key_)), unit(std::move(unit_)), get(std::move(get_)), outputs(outputs_),
          header(header_.isEmpty() ? key : std::move(header_)) {}
    QString key;  ///< JSON key; also the CSV and table header unless `header` is given
    QString unit; ///< SI unit of the value ("" for a ratio or a flag)
    std::function<Cell(const Row&)> get;
    int outputs; ///< Outputs
    QString header;
};

/// The output the options ask for: --json (the `top` object with the rows under `rowsKey`),
/// --csv OUT, or a text table after `preface`.
template <class Row>
void printRows(const Options& opt, Io& io, const std::vector<Column<Row>>& columns,
               const std::vector<Row>& rows, QJsonObject top, const QString& rowsKey = "points",
               const QString& preface = {}) {
    if (opt.has("--json")) {
        QJsonArray a;
        for (const Row& r : rows) {
            QJsonObject o;
            for (const auto& c : columns)
                if (c.outputs & InJson)
                    if (const Cell v = c.get(r); !v.omitInJson())
                        o.insert(c.key, v.json());
            a.append(o);
        }
        top.insert(rowsKey, a);
        io.out << jsonText(top);
    } else if (opt.has("--csv")) {
        QStringList header;
        std::vector<QStringList> lines;
        for (const auto& c : columns)
            if (c.outputs & InCsv)
                header << c.header;
        for (const Row& r : rows) {
            QStringList line;
            for (const auto& c : columns)
                if (c.outputs & InCsv)
                    line << c.get(r).csv().value_or(QString());
            lines.push_back(line);
        }
        writeCsvText(opt.value("--csv"), header, lines, io);
    } else {
        QStringList header;
        for (const auto& c : columns)
            if (c.outputs & InTable)
                header << c.header;
        Table t(header);
        for (const Row& r : rows) {
            QStringList line;
            for (const auto& c : columns)
                if (c.outputs & InTable)
                    line << c.get(r).table();
            t.add(line);
        }
        io.out << preface << t.text();
    }
}

} // namespace isolab::cli
