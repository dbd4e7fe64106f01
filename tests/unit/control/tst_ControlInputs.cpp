// The text inputs of core/control: the controller CSV, the SHA-256 that names training data
// (against Qt's own SHA-256 and FIPS 180-4's examples), and the model sidecar.
#include "control/ControlSamples.h"
#include "control/Errors.h"
#include "control/Sha256.h"
#include "control/Sidecar.h"
#include "control/TextInput.h"

#include <QCryptographicHash>
#include <QRandomGenerator>
#include <QtTest>

#include <numbers>
#include <sstream>

using namespace zmp::control;

namespace {

ControlSamples samplesOf(const std::string& text, CsvTargets targets) {
    std::istringstream in(text);
    return readControlSamples(in, "d.csv", targets);
}

template <typename Parse> QString errorOf(Parse parse) {
    try {
        parse();
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return QStringLiteral("(no error)");
}

} // namespace

class TestControlInputs : public QObject {
    Q_OBJECT
private slots:
    void readsColumnsByNameInAnyOrder() {
        const std::string text = "# a comment\n"
                                 "t_s,de_m,extra,e_m,correction_deg\n"
                                 "0,0.001,x,0.01,1.5\n"
                                 "\n"
                                 "0.01, -0.002 ,y, -0.02 ,-90\n";
        const ControlSamples s = samplesOf(text, CsvTargets::Required);
        QCOMPARE(s.features.rows(), Eigen::Index(2));
        QCOMPARE(s.features(0, 0), 0.01);
        QCOMPARE(s.features(0, 1), 0.001);
        QCOMPARE(s.features(1, 0), -0.02);
        QCOMPARE(s.features(1, 1), -0.002);
        QCOMPARE(s.targets_rad(0), 1.5 * std::numbers::pi / 180.0);
        QCOMPARE(s.targets_rad(1), -std::numbers::pi / 2.0);
        QCOMPARE(s.source, std::string("d.csv"));
        const QByteArray expected =
            QCryptographicHash::hash(QByteArray::fromStdString(text), QCryptographicHash::Sha256)
                .toHex();
        QCOMPARE(QByteArray::fromStdString(s.sha256), expected);
    }

    void targetsCanBeIgnored() {
        const ControlSamples s = samplesOf("e_m,de_m\n0.5,0.25\n", CsvTargets::Ignored);
        QCOMPARE(s.features.rows(), Eigen::Index(1));
        QCOMPARE(s.targets_rad.size(), Eigen::Index(0));
        QCOMPARE(samplesOf("e_m,de_m,correction_rad\n1,2,3\n", CsvTargets::Required).targets_rad(0),
                 3.0);
    }

    void rejectsBadCsv_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        const auto row = [](const char* name, const char* text, const char* expected) {
            QTest::newRow(name) << QString::fromUtf8(text) << QString::fromUtf8(expected);
        };
        row("empty", "",
            "d.csv: no header line (expected columns e_m,de_m,correction_rad or "
            "com_e_m,com_de_m,correction_rad)");
        row("no e", "x,de_m,correction_rad\n", "d.csv:1: the header has no column 'e_m'");
        row("no target", "e_m,de_m\n1,2\n",
            "d.csv:1: the header has no target column 'correction_rad' or 'correction_deg'");
        row("two targets", "e_m,de_m,correction_rad,correction_deg\n",
            "d.csv:1: both correction_rad and correction_deg: give one target");
        row("short row", "e_m,de_m,correction_rad\n1,2,3\n1,2\n",
            "d.csv:3: 2 cells where the header has 3");
        row("bad number", "e_m,de_m,correction_rad\n1,abc,3\n",
            "d.csv:2: column de_m: 'abc' is not a finite number");
        row("nan", "e_m,de_m,correction_rad\nnan,0,3\n",
            "d.csv:2: column e_m: 'nan' is not a finite number");
        row("empty cell", "# x\ne_m,de_m,correction_rad\n1,,3\n",
            "d.csv:3: column de_m: '' is not a finite number");
    }

    void rejectsBadCsv() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        QCOMPARE(errorOf([&] { samplesOf(text.toStdString(), CsvTargets::Required); }), expected);
    }

    // FIPS 180-4's examples, and random data of every length around the block boundaries
    // against Qt's implementation.
    void sha256IsTheStandardOne() {
        QCOMPARE(sha256Hex(""),
                 std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QCOMPARE(sha256Hex("abc"),
                 std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QCOMPARE(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
                 std::string("248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"));
        for (int length = 0; length < 300; ++length) {
            QByteArray data(length, '\0');
            for (char& c : data) {
                c = static_cast<char>(QRandomGenerator::global()->bounded(256));
            }
            const QByteArray expected =
                QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex();
            QCOMPARE(QByteArray::fromStdString(sha256Hex(data.toStdString())), expected);
        }
    }

    void sidecarRoundTrips() {
        Sidecar s;
        s.set("format", std::string(Sidecar::kFormat));
        s.set("training.rows", "12");
        s.set("scale", "m.svr.scale");
        s.set("training.rows", "13");
        std::istringstream in(sidecarText(s));
        const Sidecar again = readSidecar(in, "m.meta");
        QCOMPARE(again.entries(), s.entries());
        QCOMPARE(again.get("training.rows"), std::optional<std::string>("13"));
        QVERIFY(!again.get("nothing"));
        QVERIFY_THROWS_EXCEPTION(InputError, s.set("Bad Key", "1"));
        QVERIFY_THROWS_EXCEPTION(InputError, s.set("key", "two\nlines"));
    }

    void rejectsBadSidecars_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no format") << "a=1\n"
                                   << "m.meta: no 'format' line: not a model sidecar";
        QTest::newRow("other format") << "format=zmp-svr-sidecar 9\n"
                                      << "m.meta: unknown format 'zmp-svr-sidecar 9' (this "
                                         "program reads 'zmp-svr-sidecar 1')";
        QTest::newRow("no equals") << "format=zmp-svr-sidecar 1\njunk\n"
                                   << "m.meta:2: expected key=value";
        QTest::newRow("bad key") << "Key=1\n"
                                 << "m.meta:1: bad key 'Key'";
        QTest::newRow("repeated") << "a=1\na=2\n"
                                  << "m.meta:2: 'a' given twice";
    }

    void rejectsBadSidecars() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        QCOMPARE(errorOf([&] {
                     std::istringstream in(text.toStdString());
                     readSidecar(in, "m.meta");
                 }),
                 expected);
    }

    void numbersAndQuotes() {
        QCOMPARE(parseFinite("+1.5"), std::optional<double>(1.5));
        QCOMPARE(parseFinite("1e-05"), std::optional<double>(1e-5));
        QVERIFY(!parseFinite("1.5x"));
        QVERIFY(!parseFinite("inf"));
        QVERIFY(!parseFinite(""));
        QCOMPARE(parseInteger("42"), std::optional<long long>(42));
        QVERIFY(!parseInteger("4.2"));
        QCOMPARE(formatExact(0.1), std::string("0.10000000000000001"));
        QCOMPARE(formatShortest(0.1), std::string("0.1"));
        QCOMPARE(parseFinite(formatShortest(2.0 / 3.0)), std::optional<double>(2.0 / 3.0));
        QCOMPARE(parseFinite(formatExact(1.0 / 3.0)), std::optional<double>(1.0 / 3.0));
        QCOMPARE(printable(std::string("a\x01\xff", 3)), std::string("a\\x01\\xff"));
        QCOMPARE(printable(std::string(50, 'z'), 10), std::string(10, 'z') + "...");
    }

    // The one escaping rule of every program (zmpctl's messages, the robot and gait readers):
    // the expected texts are written by hand from the UTF-8 and Unicode tables.
    void printableKeepsTextAndEscapesControls() {
        // U+00E9 (C3 A9) and U+4E2D (E4 B8 AD) are printable: kept, each one character.
        QCOMPARE(printable("caf\xc3\xa9 \xe4\xb8\xad"), std::string("caf\xc3\xa9 \xe4\xb8\xad"));
        QCOMPARE(printable("\xc3\xa9\xc3\xa9\xc3\xa9", 2), std::string("\xc3\xa9\xc3\xa9..."));
        // ESC [ 2 J (clears a terminal) and DEL: C0/DEL as \xNN.
        QCOMPARE(printable("a\x1b[2J\x7f"), std::string("a\\x1b[2J\\x7f"));
        // U+009B (C2 9B) is the one-byte CSI of C1: as \u{009b}; U+FFFD as \u{fffd}.
        QCOMPARE(printable("\xc2\x9b"
                           "2J"),
                 std::string("\\u{009b}2J"));
        QCOMPARE(printable("\xef\xbf\xbd"), std::string("\\u{fffd}"));
        // Not UTF-8: an overlong NUL (C0 80), a surrogate (ED A0 80), a cut sequence, a stray
        // continuation byte: each byte as \xNN.
        QCOMPARE(printable("\xc0\x80"), std::string("\\xc0\\x80"));
        QCOMPARE(printable("\xed\xa0\x80"), std::string("\\xed\\xa0\\x80"));
        QCOMPARE(printable("\xe4\xb8"), std::string("\\xe4\\xb8"));
        QCOMPARE(printable("\x80z"), std::string("\\x80z"));
    }
};

QTEST_APPLESS_MAIN(TestControlInputs)
#include "tst_ControlInputs.moc"
