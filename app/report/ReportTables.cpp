#include "report/ReportTables.h"

#include "ParameterInfo.h"
#include "Units.h"
#include "model/DesignFields.hpp"
#include "model/Catalogue.hpp"

#include <QLocale>

#include <functional>

#include <cmath>

namespace isolab::report {
namespace {

const QString kDash = QStringLiteral("—");

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

units::DisplayUnit unit(const QString& symbol, double factor = 1.0) { return {symbol, factor}; }

QString fmt(double si, const units::DisplayUnit& u, int digits = 4) {
    return units::format(si, u, digits);
}
QString fmt(const std::optional<double>& si, const units::DisplayUnit& u, int digits = 4) {
    return si ? units::format(*si, u, digits) : kDash;
}

QString row(const QStringList& cells, const QString& cls = {}) {
    QString r = cls.isEmpty() ? QStringLiteral("<tr>") : QStringLiteral("<tr class=\"%1\">").arg(cls);
    for (int i = 0; i < cells.size(); ++i)
        r += (i == 0 ? QStringLiteral("<td>") : QStringLiteral("<td class=\"num\">")) + cells[i] +
             QStringLiteral("</td>");
    return r + QStringLiteral("</tr>");
}

/// One parameter's value as shown: engineering units, integers as integers.
QString paramValue(const ParamSpec& p, double si, Coordinate c) {
    if (!std::isfinite(si))
        return kDash;
    if (p.integer || p.quantity == Quantity::Count)
        return QString::number(std::llround(si));
    if (p.quantity == Quantity::Coefficient)
        return fmt(si, unit(QString::fromStdString(p.unit)));
    return fmt(si, units::forQuantity(p.quantity, c));
}

void elementRows(const ElementData& e, const ElementData& solved, const QString& system,
                 const QString& indent, Coordinate c, QStringList& rows) {
    const ElementType* t = findElementType(e.type);
    QString title = t ? esc(t->label) : esc(e.type);
    if (!e.name.empty())
        title += QStringLiteral(" “%1”").arg(esc(e.name));
    if (!e.enabled)
        title += QStringLiteral(" (disabled)");
    rows << QStringLiteral("<tr class=\"group\"><td>%1%2</td><td colspan=\"2\">%3</td></tr>")
                .arg(indent, system, title);
    const QString pad = indent + QStringLiteral("&nbsp;&nbsp;&nbsp;&nbsp;");
    if (!t)
        return;
    for (const ParamSpec& p : t->params) {
        const bool isBalance = e.balance.count(p.key) > 0;
        const auto it = solved.numbers.find(p.key);
        const double v = it != solved.numbers.end() ? it->second : p.defaultValue;
        QString value = paramValue(p, v, c);
        if (isBalance)
            value = QStringLiteral("balance → %1").arg(value);
        else if (it == solved.numbers.end() && p.optional)
            value += QStringLiteral(" (default)");
        rows << QStringLiteral("<tr><td>%1</td><td>%2</td><td class=\"num\">%3</td></tr>")
                    .arg(pad, esc(p.label), value);
    }
    for (const ChoiceSpec& ch : t->choices)
        rows << QStringLiteral("<tr><td>%1</td><td>%2</td><td class=\"num\">%3</td></tr>")
                    .arg(pad, esc(ch.label), esc(e.choice(ch.key, ch.defaultValue)));
    if (e.center != 0.0)
        rows << QStringLiteral("<tr><td>%1</td><td>Centre</td><td class=\"num\">%2</td></tr>")
                    .arg(pad, fmt(e.center, units::forCoordinate(c)));
    if (t->extra == ElementExtra::Expression) {
        rows << QStringLiteral("<tr><td>%1</td><td>Energy U(q)</td><td class=\"num\">%2</td></tr>")
                    .arg(pad, esc(e.expression));
        for (const auto& [k, v] : e.constants)
            rows << QStringLiteral("<tr><td>%1</td><td>Constant %2</td><td class=\"num\">%3</td></tr>")
                        .arg(pad, esc(k), QString::number(v, 'g', 6));
    }
    if (t->extra == ElementExtra::Table) {
        QString src = e.pointsFile.empty() ? QStringLiteral("in the file")
                                           : QStringLiteral("from %1").arg(esc(e.pointsFile));
        QString span;
        if (!e.points.empty())
            span = QStringLiteral(", q %1 … %2")
                       .arg(fmt(e.points.front()[0], units::forCoordinate(c)),
                            fmt(e.points.back()[0], units::forCoordinate(c)));
        rows << QStringLiteral("<tr><td>%1</td><td>Force table</td><td class=\"num\">%2 points %3%4</td></tr>")
                    .arg(pad).arg(e.points.size()).arg(src, span);
    }
    if (t->extra == ElementExtra::Children)
        for (std::size_t i = 0; i < e.children.size(); ++i)
            elementRows(e.children[i], i < solved.children.size() ? solved.children[i] : e.children[i],
                        i == 0 ? QStringLiteral("a: ") : QStringLiteral("b: "), pad, c, rows);
}

QString peakText(const std::optional<FrfResult>& r) {
    if (!r || !r->summary.peakTransmissibility)
        return kDash;
    return QStringLiteral("%1 at %2")
        .arg(fmt(*r->summary.peakTransmissibility, unit({}), 4), hzText(r->summary.peakFrequencyHz));
}

QString jumpText(const std::optional<FrfResult>& r, std::optional<double> jump) {
    if (!r)
        return kDash;
    if (jump)
        return hzText(jump);
    return r->status == Status::Ok ? QStringLiteral("none in range") : kDash;
}

QString stabilityText(const SystemResults& s) {
    if (!s.ok())
        return kDash;
    const QString badge = QString::fromLatin1(toString(s.cheap.statics.stability)).toUpper();
    QString color = QStringLiteral("#007a59");
    switch (s.cheap.statics.stability) {
    case StabilityClass::Stable:
        break;
    case StabilityClass::Neutral:
        color = QStringLiteral("#9a7400");
        break;
    case StabilityClass::Unstable:
        color = QStringLiteral("#cc0000");
        break;
    case StabilityClass::Bistable:
        color = QStringLiteral("#7b3294");
        break;
    }
    return QStringLiteral("<span style=\"color:%1; font-weight:bold\">%2</span>").arg(color, badge);
}

} // namespace

QString fnHz(std::optional<double> f) {
    return f && std::isfinite(*f) ? QString::number(*f, 'f', 3) + QStringLiteral(" Hz") : kDash;
}

QString hzText(std::optional<double> f) { return fmt(f, unit(QStringLiteral("Hz")), 4); }

QString styleSheet() {
    return QStringLiteral(
        "body { color: #1a1a1a; }"
        "h1 { font-size: 17pt; font-weight: bold; color: #0b3d66; margin-top: 0px; margin-bottom: 4px; }"
        "h2 { font-size: 12pt; font-weight: bold; color: #0b3d66; margin-top: 0px; margin-bottom: 5px; }"
        "p { margin-top: 0px; margin-bottom: 4px; }"
        "p.lead { font-size: 9.5pt; color: #333333; }"
        "p.small { font-size: 8pt; color: #555555; }"
        "p.caption { font-size: 8.5pt; color: #222222; }"
        "table { border-collapse: collapse; }"
        "th { background-color: #0b3d66; color: #ffffff; font-weight: bold; text-align: left; "
        "     padding: 2px 6px 2px 6px; font-size: 8.5pt; }"
        "td { padding: 1px 6px 1px 6px; font-size: 8.5pt; border-bottom-width: 1px; border-bottom-style: solid; "
        "     border-bottom-color: #d4d9de; }"
        "td.num { text-align: right; }"
        "th.num { text-align: right; }"
        "td.key { color: #555555; }"
        "tr.group td { background-color: #eef2f6; font-weight: bold; }"
        "td.headline { background-color: #eef2f6; padding: 7px 10px 7px 10px; font-size: 10.5pt; "
        "              border-bottom-width: 0px; }");
}

QString titleBlock(const ReportData& d) {
    const Design& des = d.design;
    QString h;
    h += QStringLiteral("<h1>%1</h1>")
             .arg(des.title.empty() ? QStringLiteral("Untitled design") : esc(des.title));
    if (!des.description.empty())
        h += QStringLiteral("<p class=\"lead\">%1</p>").arg(esc(des.description));

    // Headline: the number the design is about.
    const auto& cop = d.combined.cheap.statics.operatingPoint;
    const auto& oop = d.original.cheap.statics.operatingPoint;
    QString headline, badge = stabilityText(d.combined);
    if (!d.combined.ok()) {
        headline = esc(d.combined.cheap.error);
        badge = QStringLiteral("<span style=\"color:#cc0000; font-weight:bold\">INVALID</span>");
    } else if (d.hasAdded) {
        headline = QStringLiteral("Natural frequency: original system alone <span style=\"font-size:10.5pt; font-weight:bold\">%1</span> &rarr; "
                                  "combined <span style=\"font-size:10.5pt; font-weight:bold\">%2</span>")
                       .arg(oop ? fnHz(oop->fnHz) : QStringLiteral("unstable"),
                            cop ? fnHz(cop->fnHz) : QStringLiteral("unstable"));
    } else {
        headline = QStringLiteral("Natural frequency: <span style=\"font-size:10.5pt; font-weight:bold\">%1</span>")
                       .arg(cop ? fnHz(cop->fnHz) : QStringLiteral("unstable"));
    }
    h += QStringLiteral("<table width=\"100%\" style=\"margin-top:6px; margin-bottom:8px\"><tr>"
                        "<td class=\"headline\" width=\"86%\"><span style=\"font-size:10.5pt\">%1</span></td>"
                        "<td class=\"headline\" width=\"14%\" align=\"right\"><span style=\"font-size:10.5pt\">%2</span></td></tr></table>")
             .arg(headline, badge);

    const QString file = d.options.fileName.isEmpty() ? QStringLiteral("unsaved design")
                                                      : esc(d.options.fileName);
    QList<QPair<QString, QString>> facts = {
        {QStringLiteral("Date"), QLocale::c().toString(d.date, QStringLiteral("yyyy-MM-dd HH:mm"))},
        {QStringLiteral("File"), file},
        {QStringLiteral("Program"), QStringLiteral("Isolab %1").arg(QStringLiteral(ISOLAB_VERSION))},
    };
    // Every design-level field that means something here, as the file holds it (the frequency
    // count as analysed: the report may override it).
    Design shown = des;
    if (d.options.frfPoints > 0)
        shown.excitation.points = d.options.frfPoints;
    for (const DesignField& f : designFields())
        if (f.kind != FieldKind::Text && f.appliesTo(shown) && f.writtenFor(shown))
            facts.append({esc(QString::fromUtf8(f.label)), esc(fieldText(f, shown))});
    h += QStringLiteral("<table width=\"100%\">");
    for (int i = 0; i < facts.size(); i += 2) {
        h += QStringLiteral("<tr><td class=\"key\" width=\"19%\">%1</td><td width=\"31%\">%2</td>")
                 .arg(facts[i].first, facts[i].second);
        if (i + 1 < facts.size())
            h += QStringLiteral("<td class=\"key\" width=\"19%\">%1</td><td width=\"31%\">%2</td>")
                     .arg(facts[i + 1].first, facts[i + 1].second);
        h += QStringLiteral("</tr>");
    }
    h += QStringLiteral("</table>");
    return h;
}

HtmlTable designTable(const ReportData& d, int section) {
    HtmlTable t;
    t.before = QStringLiteral("<h2>%1&nbsp;&nbsp;Design</h2>"
                              "<p>Every element of the original and the added system with its "
                              "parameters; a parameter given as “balance” is solved so that the "
                              "operating point is an equilibrium.</p>")
                   .arg(section);
    t.columns = QStringLiteral("<tr><th width=\"38%\">Element</th><th width=\"37%\">Parameter</th>"
                               "<th class=\"num\" width=\"25%\">Value</th></tr>");
    const Coordinate c = d.design.payload.coordinate;
    const Design* solved = d.combined.cheap.model ? &d.combined.cheap.model->design() : nullptr;
    auto add = [&](const std::vector<ElementData>& es, const std::vector<ElementData>* ss,
                   const QString& system) {
        for (std::size_t i = 0; i < es.size(); ++i)
            elementRows(es[i], ss && i < ss->size() ? (*ss)[i] : es[i],
                        QStringLiteral("%1 %2").arg(system).arg(i + 1), QString(), c, t.rows);
    };
    add(d.design.original, solved ? &solved->original : nullptr, QStringLiteral("Original"));
    add(d.design.added, solved ? &solved->added : nullptr, QStringLiteral("Added"));
    if (d.design.added.empty())
        t.rows << row({QStringLiteral("Added system"), QStringLiteral("none"), QString()});
    return t;
}

HtmlTable resultsTable(const ReportData& d, int section) {
    HtmlTable t;
    const bool two = d.hasAdded;
    t.before = QStringLiteral("<h2>%1&nbsp;&nbsp;Results</h2><p>%2</p>")
                   .arg(section)
                   .arg(two ? QStringLiteral("The original system alone (added system removed, "
                                             "“balance” re-solved) beside the combined isolator.")
                            : QStringLiteral("The design has no added system."));
    t.columns = two ? QStringLiteral("<tr><th width=\"42%\">Quantity</th><th class=\"num\" width=\"29%\">Original "
                                     "alone</th><th class=\"num\" width=\"29%\">Combined</th></tr>")
                    : QStringLiteral("<tr><th width=\"50%\">Quantity</th><th class=\"num\" width=\"50%\">Value</th></tr>");
    const Coordinate c = d.design.payload.coordinate;
    const auto qu = units::forCoordinate(c);
    const auto ku = units::forStiffness(c);
    const auto J = unit(QStringLiteral("J"));
    const bool rot = c == Coordinate::Rotation;
    const QString Y = fmt(d.design.excitation.amplitude, qu);

    using Getter = std::function<QString(const SystemResults&)>;
    auto add = [&](const QString& label, const Getter& g) {
        QStringList cells{label};
        if (two)
            cells << (d.original.ok() ? g(d.original) : kDash);
        cells << (d.combined.ok() ? g(d.combined) : kDash);
        t.rows << row(cells);
    };
    auto op = [](const SystemResults& s) -> const std::optional<OperatingPoint>& {
        return s.cheap.statics.operatingPoint;
    };
    add(QStringLiteral("Operating point q"), [&](const SystemResults& s) {
        return op(s) ? fmt(op(s)->q, qu) : QStringLiteral("none stable");
    });
    add(QStringLiteral("Stiffness K"),
        [&](const SystemResults& s) { return op(s) ? fmt(op(s)->stiffness, ku) : kDash; });
    add(QStringLiteral("Inertia A"), [&](const SystemResults& s) {
        return op(s) ? fmt(op(s)->inertia, unit(rot ? QStringLiteral("kg·m²") : QStringLiteral("kg")))
                     : kDash;
    });
    add(QStringLiteral("Natural frequency (linear)"),
        [&](const SystemResults& s) { return op(s) ? fnHz(op(s)->fnHz) : kDash; });
    add(QStringLiteral("Natural frequency at Y = %1").arg(Y),
        [&](const SystemResults& s) { return fnHz(s.cheap.fnAtExcitationHz); });
    add(QStringLiteral("Stability"), [&](const SystemResults& s) { return stabilityText(s); });
    add(QStringLiteral("QZS band (K &lt; 10 % of original)"), [&](const SystemResults& s) {
        const auto& b = s.cheap.statics.qzsBand;
        return b ? QStringLiteral("%1 … %2").arg(fmt(b->lo, qu), fmt(b->hi, qu)) : QStringLiteral("none");
    });
    add(QStringLiteral("Well depth"), [&](const SystemResults& s) {
        const auto& w = s.cheap.statics.well;
        return w ? fmt(w->depthJ, J) + (w->barrierIsRangeEnd ? QStringLiteral(" (range end)") : QString())
                 : kDash;
    });
    add(QStringLiteral("Escape amplitude"), [&](const SystemResults& s) {
        const auto& w = s.cheap.statics.well;
        return w ? fmt(w->escapeAmplitude, qu) : kDash;
    });
    const QString f1 = rot ? QStringLiteral("N·m/rad") : QStringLiteral("N/m");
    const QString f2 = rot ? QStringLiteral("N·m/rad²") : QStringLiteral("N/m²");
    const QString f3 = rot ? QStringLiteral("N·m/rad³") : QStringLiteral("N/m³");
    add(QStringLiteral("Duffing k1, k2, k3"), [&](const SystemResults& s) {
        const auto& k = s.cheap.statics.taylor;
        if (!k)
            return kDash;
        return QStringLiteral("%1<br>%2<br>%3")
            .arg(fmt(k->k1, unit(f1)), fmt(k->k2, unit(f2)), fmt(k->k3, unit(f3)));
    });
    // A force excitation: T is the force transmissibility |F_T|/F0 (SPEC §1.3).
    const bool force = d.design.excitation.kind == ExcitationKind::Force;
    const QString peakT = force ? QStringLiteral("Peak force transmissibility")
                                : QStringLiteral("Peak transmissibility");
    add(peakT + QStringLiteral(" (linear)"), [&](const SystemResults& s) { return peakText(s.linear); });
    add(peakT + QStringLiteral(" (harmonic balance)"),
        [&](const SystemResults& s) { return peakText(s.hb); });
    add(QStringLiteral("Jump down, up (harmonic balance)"), [&](const SystemResults& s) {
        if (!s.hb)
            return kDash;
        if (s.hb->status == Status::Unbounded)
            return QStringLiteral("unbounded: the resonant branch does not turn back in range");
        return QStringLiteral("%1, %2").arg(jumpText(s.hb, s.hb->summary.jumpDownHz),
                                            jumpText(s.hb, s.hb->summary.jumpUpHz));
    });
    add(QStringLiteral("Stroke at the peak (harmonic balance)"), [&](const SystemResults& s) {
        if (!s.hb)
            return kDash;
        // The stable point of the largest T.
        const FrfBranch& b = s.hb->up;
        std::optional<std::size_t> at;
        for (std::size_t i = 0; i < b.transmissibility.size() && i < b.responseAmplitude.size(); ++i)
            if ((i >= b.stable.size() || b.stable[i]) &&
                (!at || b.transmissibility[i] > b.transmissibility[*at]))
                at = i;
        return at ? fmt(b.responseAmplitude[*at], qu) : kDash;
    });
    add(QStringLiteral("Isolation onset T &lt; 1 (linear)"), [&](const SystemResults& s) {
        return s.linear ? hzText(s.linear->summary.isolationOnsetHz) : kDash;
    });
    if (d.options.timeDomain) {
        add(peakT + QStringLiteral(" (time domain)"),
            [&](const SystemResults& s) { return peakText(s.time); });
        add(QStringLiteral("Isolation onset (time domain)"), [&](const SystemResults& s) {
            return s.time ? hzText(s.time->summary.isolationOnsetHz) : kDash;
        });
        add(QStringLiteral("Jump down, up (time domain)"), [&](const SystemResults& s) {
            if (!s.time)
                return kDash;
            return QStringLiteral("%1, %2").arg(jumpText(s.time, s.time->summary.jumpDownHz),
                                                jumpText(s.time, s.time->summary.jumpUpHz));
        });
    }
    add(QStringLiteral("Free response: period, log decrement"), [&](const SystemResults& s) {
        if (!s.free)
            return kDash;
        const QString p = s.free->periodS ? fmt(*s.free->periodS, unit(QStringLiteral("s"))) : kDash;
        const QString l = s.free->logDecrement ? fmt(*s.free->logDecrement, unit({}), 3) : kDash;
        return QStringLiteral("%1, %2").arg(p, l);
    });
    const QString drive =
        force ? QStringLiteral("a harmonic force F0 = %1 on the payload")
                    .arg(fmt(d.design.excitation.force,
                             units::forQuantity(Quantity::Force, c)))
              : QStringLiteral("base amplitude Y = %1").arg(Y);
    t.after = QStringLiteral("<p class=\"small\">Natural frequencies from the linearised system "
                             "(√(K/A)/2π) and from the period integral at the amplitude given. "
                             "Harmonic balance: %2 harmonics and the mean, traced by arc-length "
                             "continuation through the folds; peak over its stable points; stroke "
                             "= fundamental amplitude of %3. Time domain: stepped sine at %1, "
                             "sweeping up and down; jumps refined by bisection.</p>")
                  .arg(drive)
                  .arg(d.design.excitation.harmonics)
                  .arg(force ? QStringLiteral("q − q<sub>op</sub>")
                             : QStringLiteral("the relative displacement z"));
    return t;
}

HtmlTable equilibriaTable(const ReportData& d) {
    HtmlTable t;
    t.before = QStringLiteral("<p><b>Equilibria of the %1 in the design range</b></p>")
                   .arg(d.hasAdded ? QStringLiteral("combined system") : QStringLiteral("design"));
    t.columns = QStringLiteral("<tr><th width=\"25%\">q</th><th width=\"25%\">Stiffness K</th>"
                               "<th width=\"15%\">Stable</th><th width=\"35%\">Note</th></tr>");
    const Coordinate c = d.design.payload.coordinate;
    for (const auto& e : d.combined.cheap.statics.equilibria) {
        QString note = esc(e.reason);
        if (e.neutral)
            note = note.isEmpty() ? QStringLiteral("neutral") : QStringLiteral("neutral; ") + note;
        t.rows << QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>")
                      .arg(fmt(e.q, units::forCoordinate(c)), fmt(e.stiffness, units::forStiffness(c)),
                           e.stable ? QStringLiteral("yes") : QStringLiteral("no"), note);
    }
    if (t.rows.isEmpty())
        t.rows << QStringLiteral("<tr><td colspan=\"4\">none</td></tr>");
    return t;
}

QString notes(const ReportData& d) {
    if (d.notes.isEmpty())
        return {};
    QString h = QStringLiteral("<p><b>Notes</b></p>");
    for (const QString& n : d.notes)
        h += QStringLiteral("<p class=\"small\">• %1</p>").arg(esc(n));
    return h;
}

} // namespace isolab::report
