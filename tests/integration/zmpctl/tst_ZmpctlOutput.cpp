// What zmpctl writes is machine-readable whatever the user's locale, and a write that fails is
// reported (issue 12): under a decimal-comma locale (de_DE.UTF-8, generated here with
// localedef when the machine lacks it) reference, estimate and hlaw still write 0.001; with
// standard output full (/dev/full) or closed (>&-) every command exits 5 with a message.
// Oracles: the C library's own printf under the same locale (that it does write a comma), and
// numbers parsed here in the C locale.
#include "tst_ProgramRun.h"
#include "tst_TestFiles.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

const QString kZmpctl = QStringLiteral(ZMPCTL_PATH);

// The commands that print numbers, with arguments that make them print some below 1.
QList<QStringList> numericCommands(const QString& walkCsv) {
    return {
        {"reference", "--kind", "proposed", "--duration", "0.05"},
        {"reference", "--kind", "kurt", "--duration", "0.05", "--frame", "foot"},
        {"estimate", "--input", walkCsv},
        {"hlaw", "--point", "1.8,0.48", "--point", "2.4,0.4"},
    };
}

} // namespace

class TestZmpctlOutput : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString walkCsv_;
    QProcessEnvironment commaLocale_;
    QString skipWhy_;

    /// A locale whose decimal separator is a comma: the system's de_DE.UTF-8 when it has one,
    /// else one made with localedef into this test's folder (LOCPATH). Empty `skipWhy_` then.
    void findCommaLocale() {
        const QString printf = QStandardPaths::findExecutable(QStringLiteral("printf"));
        if (printf.isEmpty()) {
            skipWhy_ = QStringLiteral("no printf program to check a locale with");
            return;
        }
        const auto writesComma = [&](const QProcessEnvironment& env) {
            QProcess p;
            p.setProcessEnvironment(env);
            p.start(printf, {QStringLiteral("%.3f"), QStringLiteral("0.001")});
            return p.waitForFinished(20000) && p.readAllStandardOutput() == "0,001";
        };
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("de_DE.UTF-8"));
        if (writesComma(env)) {
            commaLocale_ = env;
            return;
        }
        const QString localedef = QStandardPaths::findExecutable(QStringLiteral("localedef"));
        if (!localedef.isEmpty()) {
            QProcess p;
            p.start(localedef,
                    {QStringLiteral("-i"), QStringLiteral("de_DE"), QStringLiteral("-f"),
                     QStringLiteral("UTF-8"), dir_.filePath(QStringLiteral("de_DE.UTF-8"))});
            p.waitForFinished(120000);
            env.insert(QStringLiteral("LOCPATH"), dir_.path());
            if (writesComma(env)) {
                commaLocale_ = env;
                return;
            }
        }
        skipWhy_ = QStringLiteral(
            "no decimal-comma locale: de_DE.UTF-8 is not installed and localedef cannot make it "
            "(Debian: the 'locales' package and 'locale-gen de_DE.UTF-8')");
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        walkCsv_ = zmp::test::writeTestFile(dir_, QStringLiteral("walk.csv"),
                                            "t_s,step,phase,x_zmp_m\n"
                                            "0.1,1,single,-0.0141\n"
                                            "0.2,1,single,0.0235\n"
                                            "0.4,2,single,-0.0094\n"
                                            "0.5,2,single,0.0282\n");
        findCommaLocale();
    }

    void numbersUseAPointWhateverTheLocale_data() {
        QTest::addColumn<QStringList>("arguments");
        for (const QStringList& a : numericCommands(walkCsv_)) {
            QTest::newRow(qPrintable(a.join(QLatin1Char(' ')))) << a;
        }
    }
    void numbersUseAPointWhateverTheLocale() {
        if (!skipWhy_.isEmpty()) {
            QSKIP(qPrintable(skipWhy_));
        }
        QFETCH(QStringList, arguments);
        zmp::test::ProgramOptions options;
        options.environment = commaLocale_;
        const auto r = zmp::test::runProgram(kZmpctl, arguments, options);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QVERIFY(lines.size() >= 2);
        const qsizetype columns = lines.first().split(',').size();
        int numbers = 0;
        for (qsizetype i = 1; i < lines.size(); ++i) {
            const QList<QByteArray> cells = lines.at(i).split(',');
            // A decimal comma would add cells to the row.
            QCOMPARE(cells.size(), columns);
            for (const QByteArray& cell : cells) {
                bool ok = false;
                cell.toDouble(&ok); // the C locale
                numbers += ok && cell.contains('.') ? 1 : 0;
            }
        }
        QVERIFY2(numbers > 0, r.out.constData()); // some numbers had a fraction, with a point
    }

    void aFullOrClosedStandardOutputExitsWithFive_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<bool>("closed");
        QList<QStringList> commands = numericCommands(walkCsv_);
        commands << QStringList{"info"} << QStringList{"info", "--json"}
                 << QStringList{"svr", "info", "--model",
                                QStringLiteral(ZMP_SOURCE_DIR
                                               "/resources/control/default-svr.model")}
                 << QStringList{"--version"} << QStringList{"reference", "--help"};
        for (const QStringList& a : commands) {
            QTest::newRow(qPrintable("full: " + a.join(QLatin1Char(' ')))) << a << false;
            QTest::newRow(qPrintable("closed: " + a.join(QLatin1Char(' ')))) << a << true;
        }
    }
    void aFullOrClosedStandardOutputExitsWithFive() {
        QFETCH(QStringList, arguments);
        QFETCH(bool, closed);
        if (!closed && !QFile::exists(QStringLiteral("/dev/full"))) {
            QSKIP("no /dev/full on this machine");
        }
        QProcess p;
        if (closed) {
            // The shell closes descriptor 1 before it runs zmpctl: writes fail with EBADF.
            p.start(QStringLiteral("/bin/sh"),
                    QStringList{QStringLiteral("-c"), QStringLiteral("exec \"$0\" \"$@\" >&-"),
                                kZmpctl} +
                        arguments);
        } else {
            p.setStandardOutputFile(QStringLiteral("/dev/full"));
            p.start(kZmpctl, arguments);
        }
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 5);
        QVERIFY2(err.contains(QStringLiteral("cannot write the standard output")), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestZmpctlOutput)
#include "tst_ZmpctlOutput.moc"
