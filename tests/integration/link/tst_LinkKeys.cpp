// Link keys (issue 16; docs/protocol.md, "Keys"): zmpctl key new NAME writes a 0600 key file in
// the user's config folder and never over an existing one, key list lists it with the same
// fingerprint; every program refuses a key file others may read or a malformed one (exit 2)
// and one it cannot read (exit 5), naming it. The key's format is checked against the
// specification's line, read here independently of link::readKeyFile.
#include "tst_ProgramRun.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using zmp::test::ProgramOptions;
using zmp::test::runProgram;

namespace {

ProgramOptions withConfig(const QTemporaryDir& home) {
    ProgramOptions o;
    o.environment.insert(QStringLiteral("XDG_CONFIG_HOME"), home.path());
    return o;
}

unsigned modeOf(const QString& path) {
    struct stat info {};
    ::stat(QFile::encodeName(path).constData(), &info);
    return info.st_mode & 07777;
}

} // namespace

class TestLinkKeys : public QObject {
    Q_OBJECT
private slots:
    void keyNewWritesAnOwnerOnlyKeyAndListShowsIt() {
        QTemporaryDir home;
        const auto made =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "new", "bench-1"}, withConfig(home));
        QCOMPARE(made.exitCode, 0);
        const QString printed = made.outText().trimmed(); // FINGERPRINT PATH
        const QStringList words{printed.section(QLatin1Char(' '), 0, 0),
                                printed.section(QLatin1Char(' '), 1)};
        QVERIFY(QRegularExpression(QStringLiteral("^[0-9a-f]{8}$")).match(words[0]).hasMatch());
        const QString path = words[1];
        QVERIFY2(path.startsWith(home.path() + QLatin1Char('/')), qPrintable(path));
        QVERIFY(path.endsWith(QStringLiteral("/keys/bench-1.key")));
        QCOMPARE(modeOf(path), 0600u);
        QCOMPARE(modeOf(QFileInfo(path).path()), 0700u);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString line = QString::fromLatin1(f.readAll());
        QVERIFY2(QRegularExpression(QStringLiteral("^zmp-link-key-v1 [0-9a-f]{32}\n$"))
                     .match(line)
                     .hasMatch(),
                 qPrintable(line));
        // Two keys are not the same key.
        const auto second =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "new", "bench-2"}, withConfig(home));
        QCOMPARE(second.exitCode, 0);
        QFile g(second.outText().trimmed().section(QLatin1Char(' '), 1));
        QVERIFY(g.open(QIODevice::ReadOnly));
        QVERIFY(g.readAll() != line.toLatin1());

        // Never over an existing key (a robot may hold it): refused, the file as it was.
        const auto again =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "new", "bench-1"}, withConfig(home));
        QCOMPARE(again.exitCode, 2);
        QVERIFY2(again.err.contains(QStringLiteral("exists")), qPrintable(again.err));
        QFile same(path);
        QVERIFY(same.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromLatin1(same.readAll()), line);

        const auto list =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "list"}, withConfig(home));
        QCOMPARE(list.exitCode, 0);
        const QStringList lines = list.outText().trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 2);
        QCOMPARE(lines[0], QStringLiteral("bench-1 %1 %2").arg(words[0], path));
        QVERIFY(lines[1].startsWith(QStringLiteral("bench-2 ")));
    }

    void badNamesAreRefused() {
        QTemporaryDir home;
        for (const QString& name : {QStringLiteral("../escape"), QStringLiteral(".hidden"),
                                    QStringLiteral("a/b"), QString(65, QLatin1Char('k'))}) {
            const auto r =
                runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "new", name}, withConfig(home));
            QCOMPARE(r.exitCode, 2);
        }
        QVERIFY(!QFile::exists(home.filePath(QStringLiteral("escape.key"))));
        QCOMPARE(runProgram(QStringLiteral(ZMPCTL_PATH), {"key"}, withConfig(home)).exitCode, 2);
    }

    void keysOthersCanReadOrMalformedOrMissingAreRefused() {
        QTemporaryDir home;
        const auto made =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "new", "k"}, withConfig(home));
        QCOMPARE(made.exitCode, 0);
        const QString path = made.outText().trimmed().section(QLatin1Char(' '), 1);
        QVERIFY(::chmod(QFile::encodeName(path).constData(), 0644) == 0);
        const QString malformed = home.filePath(QStringLiteral("bad.key"));
        {
            QFile f(malformed);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("zmp-link-key-v1 0123\n");
        }
        QVERIFY(::chmod(QFile::encodeName(malformed).constData(), 0600) == 0);
        const QString missing = home.filePath(QStringLiteral("none.key"));
        struct Case {
            QString file;
            int code;
            QString says;
        };
        for (const Case& c : {Case{path, 2, QStringLiteral("readable by others")},
                              Case{malformed, 2, QStringLiteral("32 hex digits")},
                              Case{missing, 5, QStringLiteral("none.key")}}) {
            const auto walk = runProgram(QStringLiteral(ZMPCTL_PATH),
                                         {"walk", "--simulate", "--key", c.file, "--steps", "1"},
                                         withConfig(home));
            QCOMPARE(walk.exitCode, c.code);
            QVERIFY2(walk.err.contains(c.says) && walk.err.contains(QStringLiteral("--key")),
                     qPrintable(walk.err));
            const auto sim = runProgram(QStringLiteral(ZMP_ROBOT_SIM_PATH),
                                        {"--tcp", "0", "--key", c.file}, withConfig(home));
            QCOMPARE(sim.exitCode, c.code);
            QVERIFY2(sim.err.contains(c.says), qPrintable(sim.err));
        }
        // The listing says why a key is refused, and goes on.
        const auto list =
            runProgram(QStringLiteral(ZMPCTL_PATH), {"key", "list"}, withConfig(home));
        QCOMPARE(list.exitCode, 0);
        QVERIFY2(list.outText().startsWith(QStringLiteral("k refused (")),
                 qPrintable(list.outText()));
    }
};

QTEST_GUILESS_MAIN(TestLinkKeys)
#include "tst_LinkKeys.moc"
