// The status enum: one snake_case spelling per value, each spelling read back to its value,
// and no two values sharing a spelling or a sentence.
#include "support/StatusCompare.h"

#include <QtTest>

#include <cctype>
#include <set>
#include <string>

using namespace isolab;

class TestStatus : public QObject {
    Q_OBJECT
private slots:
    void everyValueRoundTrips() {
        for (const Status s : kAllStatuses) {
            const std::string text = statusText(s);
            QVERIFY2(!text.empty(), "a status without a spelling");
            const std::optional<Status> back = statusFromText(text);
            QVERIFY(back.has_value());
            QCOMPARE(*back, s);
        }
    }

    void spellingsAreSnakeCaseAndDistinct() {
        std::set<std::string> texts, sentences;
        for (const Status s : kAllStatuses) {
            const std::string text = statusText(s);
            for (const char c : text)
                QVERIFY2(std::islower(static_cast<unsigned char>(c)) || c == '_',
                         qPrintable(QString::fromStdString("not snake_case: " + text)));
            QVERIFY2(texts.insert(text).second, qPrintable(QString::fromStdString(text)));
            QVERIFY2(sentences.insert(statusSentence(s)).second,
                     qPrintable(QString::fromStdString("shared sentence: " + text)));
        }
        QCOMPARE(texts.size(), kAllStatuses.size());
    }

    void spelledAsSpecSays() {
        // SPEC §1.4 and §1.7 name these; the CLI tests check the rest where a command emits them.
        QCOMPARE(QString(statusText(Status::Ok)), QString("ok"));
        QCOMPARE(QString(statusText(Status::Unbounded)), QString("unbounded"));
        QCOMPARE(QString(statusText(Status::NotConverged)), QString("not_converged"));
        QCOMPARE(QString(statusText(Status::NoRandomExcitation)), QString("no_random_excitation"));
    }

    void unknownTextIsNoStatus() {
        QVERIFY(!statusFromText("no random excitation")); // the old spelling is gone
        QVERIFY(!statusFromText(""));
        QVERIFY(!statusFromText("OK"));
    }
};

QTEST_APPLESS_MAIN(TestStatus)
#include "test_status.moc"
