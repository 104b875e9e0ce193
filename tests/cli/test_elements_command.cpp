// isolab elements: the catalogue as a user reads it, run as the built executable. The test walks
// the catalogue itself, so a new element or parameter cannot be left out of the output.
#include "support/IsolabRun.h"
#include "model/Catalogue.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <memory>

using namespace isolab;

class TestElementsCommand : public QObject {
    Q_OBJECT
    using Run = test::IsolabRun;
    static Run run(const QStringList& args) { return test::runIsolab(args, 60000); }
    static QString s(const std::string& v) { return QString::fromStdString(v); }
private slots:
    void jsonListsEveryTypeAndParameter() {
        const Run r = run({"elements", "--json"});
        QCOMPARE(r.code, 0);
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &pe);
        QVERIFY2(pe.error == QJsonParseError::NoError, qPrintable(pe.errorString()));
        QVERIFY(doc.isArray());
        const QJsonArray a = doc.array();
        QCOMPARE(a.size(), qsizetype(elementCatalogue().size()));
        // The element types of the file format, written out here as an independent check.
        QStringList types;
        for (const auto& v : a)
            types << v.toObject().value("type").toString();
        for (const char* t : {"linear_spring", "oblique_springs", "pendulum", "inverted_pendulum",
                              "air_spring", "euler_spring", "magnets", "zero_length_spring",
                              "polynomial", "series", "expression", "force_table"})
            QVERIFY2(types.contains(t), t);
        QCOMPARE(types.size(), 12);

        for (qsizetype i = 0; i < a.size(); ++i) {
            const ElementType& t = elementCatalogue()[std::size_t(i)];
            const QJsonObject o = a[i].toObject();
            QCOMPARE(o.value("type").toString(), s(t.type));
            QCOMPARE(o.value("label").toString(), s(t.label));
            QCOMPARE(o.value("description").toString(), s(t.description));
            QCOMPARE(o.value("formula").toString(), s(t.formula));
            QCOMPARE(o.value("details").toString(), s(t.details));
            QVERIFY2(!t.formula.empty() && !t.details.empty(), t.type.c_str());
            QCOMPARE(o.value("role").toString(), QString::fromUtf8(roleText(t.role)));
            QCOMPARE(o.value("has_children").toBool(), t.extra == ElementExtra::Children);
            QCOMPARE(o.value("has_expression").toBool(), t.extra == ElementExtra::Expression);
            QCOMPARE(o.value("has_table").toBool(), t.extra == ElementExtra::Table);
            const QJsonArray ps = o.value("parameters").toArray();
            QCOMPARE(ps.size(), qsizetype(t.params.size()));
            for (qsizetype k = 0; k < ps.size(); ++k) {
                const ParamSpec& p = t.params[std::size_t(k)];
                const QJsonObject j = ps[k].toObject();
                const QByteArray where = (t.type + "." + p.key).c_str();
                QVERIFY2(j.value("key").toString() == s(p.key), where);
                QVERIFY2(j.value("label").toString() == s(p.label), where);
                QVERIFY2(j.value("unit").toString() == s(p.unit), where);
                QVERIFY2(j.value("default").toDouble() == p.defaultValue, where);
                QVERIFY2(j.value("bound").toString() == QString::fromUtf8(boundText(p.bound)),
                         where);
                QVERIFY2(j.value("optional").toBool() == p.optional, where);
                QVERIFY2(j.value("balance_allowed").toBool() == p.balanceAllowed, where);
                QVERIFY2(j.value("log_scale").toBool() == p.logScale, where);
                QVERIFY2(j.value("integer").toBool() == p.integer, where);
                QVERIFY2(j.value("description").toString() == s(p.tooltip), where);
            }
            const QJsonArray cs = o.value("choices").toArray();
            QCOMPARE(cs.size(), qsizetype(t.choices.size()));
            for (qsizetype k = 0; k < cs.size(); ++k) {
                const QJsonObject c = cs[k].toObject();
                QCOMPARE(c.value("key").toString(), s(t.choices[std::size_t(k)].key));
                QCOMPARE(c.value("values").toArray().size(),
                         qsizetype(t.choices[std::size_t(k)].values.size()));
            }
        }
    }

    void oneTypeExplainsTheLaCosteElement() {
        const Run r = run({"elements", "zero_length_spring"});
        QCOMPARE(r.code, 0);
        const ElementType* t = findElementType("zero_length_spring");
        QVERIFY(t);
        QVERIFY(r.out.startsWith("zero_length_spring - Zero-length spring"));
        QVERIFY(r.out.contains("LaCoste"));
        for (const ParamSpec& p : t->params) {
            QVERIFY2(r.out.contains(s(p.key)), p.key.c_str());
            QVERIFY2(r.out.contains(s(p.tooltip)), p.key.c_str());
        }
        // The formula and the details paragraph are wrapped for the terminal, not cut.
        const auto flat = [](QString x) { return x.replace(QRegularExpression("\\s+"), " "); };
        QVERIFY(flat(r.out).contains(flat(s(t->formula))));
        QVERIFY(flat(r.out).contains(flat(s(t->details))));
        for (const QString& line : r.out.split('\n'))
            QVERIFY2(line.size() <= 100, qPrintable(line));

        const Run j = run({"elements", "magnets", "--json"});
        QCOMPARE(j.code, 0);
        const QJsonArray a = QJsonDocument::fromJson(j.out.toUtf8()).array();
        QCOMPARE(a.size(), 1);
        QCOMPARE(a[0].toObject().value("choices").toArray()[0].toObject().value("default"),
                 QJsonValue("attract"));
    }

    void listHasEveryType() {
        const Run r = run({"elements"});
        QCOMPARE(r.code, 0);
        for (const ElementType& t : elementCatalogue()) {
            QVERIFY2(r.out.contains(s(t.type)), t.type.c_str());
            QVERIFY2(r.out.contains(s(t.description)), t.type.c_str());
        }
    }

    void badUsage() {
        Run r = run({"elements", "spring"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("unknown element type \"spring\""));
        QVERIFY(r.err.contains("linear_spring"));
        r = run({"elements", "--xml"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("unknown option --xml"));
        r = run({"elements", "--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("--json"));
        r = run({"--help"});
        QVERIFY(r.out.contains("isolab elements [TYPE] [--json]"));
    }
};

QTEST_GUILESS_MAIN(TestElementsCommand)
#include "test_elements_command.moc"
