#pragma once
// A command's output table declared once: each column names its key (the JSON key, and the CSV
// and text-table header), its unit (shown under the header of the text table) and how to read it
// from a row; printRows and its parts render the same declaration as JSON (rows or columns), CSV
// or a text table, so the outputs cannot drift apart.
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

    /// A number that, when absent, says why in the text table ("— (escapes)"); null in JSON.
    static Cell number(std::optional<double> v, QString whenAbsent);
    /// A flag with its own words in the text table ("stable" / "UNSTABLE").
    static Cell flag(bool on, QString yes, QString no);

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
    QString m_text;             ///< Text: the value; Number: shown when absent; Flag: "yes"
    QString m_no;               ///< Flag: the word for false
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
    QString unit; ///< SI unit of the value ("" for a ratio or a flag): the text table's 2nd line
    std::function<Cell(const Row&)> get;
    int outputs; ///< Outputs
    QString header;
};

/// The SI units of the quantities along q, which change with the design's coordinate.
struct CoordinateUnits {
    explicit CoordinateUnits(Coordinate c);
    QString q;         ///< m or rad
    QString force;     ///< N or N·m
    QString stiffness; ///< N/m or N·m/rad
    QString inertia;   ///< kg or kg·m²
};

/// The SI unit of the parameter at `path` in design `d` ("N/m", "m" for a position along q of a
/// translation); empty for a ratio, a count or a path that names nothing.
QString parameterUnit(const Design& d, const QString& path);

/// The rows as JSON objects, one per row (a text cell left out when empty).
template <class Row>
QJsonArray jsonRows(const std::vector<Column<Row>>& columns, const std::vector<Row>& rows) {
    QJsonArray a;
    for (const Row& r : rows) {
        QJsonObject o;
        for (const auto& c : columns)
            if (c.outputs & InJson)
                if (const Cell v = c.get(r); !v.omitInJson())
                    o.insert(c.key, v.json());
        a.append(o);
    }
    return a;
}

/// The rows as one JSON array per column ({"frequency_hz": […], "transmissibility": […]}): the
/// form of long series, where a key per value would multiply the output.
template <class Row>
QJsonObject jsonColumns(const std::vector<Column<Row>>& columns, const std::vector<Row>& rows) {
    QJsonObject o;
    for (const auto& c : columns) {
        if (!(c.outputs & InJson))
            continue;
        QJsonArray a;
        for (const Row& r : rows)
            a.append(c.get(r).json());
        o.insert(c.key, a);
    }
    return o;
}

/// Writes the rows as CSV to `path` ("-": standard output), one header line of column headers.
template <class Row>
void writeCsvRows(const QString& path, const std::vector<Column<Row>>& columns,
                  const std::vector<Row>& rows, Io& io) {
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
    writeCsvText(path, header, lines, io);
}

/// The rows as a text table: the headers, then (when a column has one) a line of units.
template <class Row>
QString tableText(const std::vector<Column<Row>>& columns, const std::vector<Row>& rows) {
    QStringList header, units;
    for (const auto& c : columns)
        if (c.outputs & InTable) {
            header << c.header;
            units << c.unit;
        }
    Table t(header);
    t.setUnits(units);
    for (const Row& r : rows) {
        QStringList line;
        for (const auto& c : columns)
            if (c.outputs & InTable)
                line << c.get(r).table();
        t.add(line);
    }
    return t.text();
}

/// The output the options ask for: --json (the `top` object with the rows under `rowsKey`),
/// --csv OUT, or a text table after `preface`.
template <class Row>
void printRows(const Options& opt, Io& io, const std::vector<Column<Row>>& columns,
               const std::vector<Row>& rows, QJsonObject top, const QString& rowsKey = "points",
               const QString& preface = {}) {
    if (opt.has("--json")) {
        top.insert(rowsKey, jsonRows(columns, rows));
        io.out << jsonText(top);
    } else if (opt.has("--csv")) {
        writeCsvRows(opt.value("--csv"), columns, rows, io);
    } else {
        io.out << preface << tableText(columns, rows);
    }
}

/// 0, stride, 2·stride, … below n: the rows of a table whose columns are parallel vectors.
std::vector<std::size_t> indices(std::size_t n, std::size_t stride = 1);
/// The getter of such a column: v[i], absent past the end of `v` (which must outlive it).
inline auto valueAt(const std::vector<double>& v) {
    return [&v](std::size_t i) { return Cell(i < v.size() ? std::optional(v[i]) : std::nullopt); };
}

} // namespace isolab::cli
