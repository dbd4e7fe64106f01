#include "loop/BalanceParameters.h"
#include "loop/ParameterPreset.h"

#include "tst_TestFiles.h"

#include <QTemporaryDir>
#include <QtTest>

#include <regex>

using namespace zmp::loop;

class TestParameterPreset : public QObject {
    Q_OBJECT
private:
    static ParameterSet defaults() { return ParameterSet::defaults(makeBalanceParameterModel()); }

    static void refused(const std::string& json, const char* expected) {
        try {
            (void)parametersFromJson(defaults().model(), json);
            QFAIL(("accepted: " + json).c_str());
        } catch (const ParameterError& e) {
            QVERIFY2(std::string(e.what()).find(expected) != std::string::npos, e.what());
        }
    }

    // `json` with the value of "key" replaced by `value` (JSON text), or the pair removed when
    // `value` is empty.
    static std::string replaced(const std::string& json, const std::string& key,
                                const std::string& value) {
        const std::regex pair("\"" + key + "\":(\"[^\"]*\"|[^,}]*)(,?)");
        return std::regex_replace(json, pair,
                                  value.empty() ? "" : "\"" + key + "\":" + value + "$2");
    }

private slots:
    void jsonRoundTripsToTheLastBit() {
        const auto set = defaults()
                             .with(param::kAlpha, 0.1 + 0.2) // 0.30000000000000004
                             .withChoice(param::kReference, "kurt")
                             .with(param::kStepLength, 0.0725);
        const auto values = parametersFromJson(set.model(), set.toJson());
        QCOMPARE(values.size(), set.values().size());
        for (std::size_t i = 0; i < values.size(); ++i) {
            QCOMPARE(values[i], set.values()[i]);
        }
    }

    void badJsonIsRefusedByWhatIsWrong() {
        const std::string good = defaults().toJson();
        refused("{\"alpha\": ", "not JSON");
        refused("[1, 2]", "not a JSON object");
        refused(good.substr(0, good.size() - 1) + ",\"beta\":1}", "unknown parameter 'beta'");
        QVERIFY(replaced(good, "dsp", "") != good);
        refused(replaced(good, "dsp", ""), "parameter 'dsp' is missing");
        refused(replaced(good, "step-length", "0.8"),
                "step-length: 0.8 is out of range [0, 0.15] m");
        refused(replaced(good, "reference", "\"best\""),
                "reference: takes one of fixed, kurt, shifted, proposed");
        refused(replaced(good, "alpha", "\"0.125\""), "alpha: not a number");
    }

    // K_c and K_v came after sessions and presets were written without them: such a file (it
    // cannot choose "com") reads with their defaults; every older parameter is still required.
    void aFileFromBeforeTheCoMGainsReadsWithTheirDefaults() {
        const auto set = defaults().with(param::kKc, 4.5).with(param::kKv, 0.25);
        const std::string older = replaced(replaced(set.toJson(), "kc", ""), "kv", "");
        QVERIFY(older.find("\"kc\"") == std::string::npos);
        QVERIFY(older.find("\"kv\"") == std::string::npos);
        const auto values = parametersFromJson(set.model(), older);
        QCOMPARE(values[set.model().indexOf(param::kKc)], 3.0); // the defaults, 3 and 1
        QCOMPARE(values[set.model().indexOf(param::kKv)], 1.0);
        QCOMPARE(values[set.model().indexOf(param::kKp)], set.value(param::kKp));
        refused(replaced(older, "kd", ""), "parameter 'kd' is missing");
        // A gain that is there is checked as any other.
        refused(replaced(set.toJson(), "kc", "16"), "kc: 16 is out of range [0, 15] rad/m");
    }

    void aPresetFileSavesAndLoads() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bench.json"));
        const auto set = defaults().with(param::kKp, 2.25).withChoice(param::kHMode, "constant");
        preset::save(path, set);
        const auto values = preset::load(path, set.model());
        QCOMPARE(values[set.model().indexOf(param::kKp)], 2.25);
        QCOMPARE(values[set.model().indexOf(param::kHMode)], 1.0);
        // The file is the set's JSON, as a session's parameter_sets keeps it.
        QCOMPARE(zmp::test::readTestFile(path).trimmed().toStdString(), set.toJson());
    }

    void aBadPresetFileNamesItselfAndWhy() {
        QTemporaryDir dir;
        const auto model = makeBalanceParameterModel();
        const auto expectRefusal = [&](const QString& path, const char* why) {
            try {
                (void)preset::load(path, *model);
                QFAIL(qPrintable(QStringLiteral("accepted ") + path));
            } catch (const preset::PresetError& e) {
                const std::string message = e.what();
                QVERIFY2(message.rfind(path.toStdString() + ": ", 0) == 0, e.what());
                QVERIFY2(message.find(why) != std::string::npos, e.what());
            }
        };
        expectRefusal(dir.filePath(QStringLiteral("absent.json")), "");
        expectRefusal(zmp::test::writeTestFile(dir, QStringLiteral("empty.json"), {}), "not JSON");
        const QByteArray huge(preset::kMaxBytes + 1, ' ');
        expectRefusal(zmp::test::writeTestFile(dir, QStringLiteral("huge.json"), huge),
                      "larger than 65536 bytes");
        expectRefusal(zmp::test::writeTestFile(dir, QStringLiteral("other.json"), "{\"x\":1}"),
                      "unknown parameter 'x'");
    }

    void aSaveThatCannotWriteSaysSo() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("missing-folder/bench.json"));
        QVERIFY_THROWS_EXCEPTION(preset::PresetError, preset::save(path, defaults()));
        QVERIFY(!QFile::exists(path));
    }
};

QTEST_APPLESS_MAIN(TestParameterPreset)
#include "tst_ParameterPreset.moc"
