// The desktop's trash for deleted sessions (session::SessionTrash, the freedesktop.org Trash
// specification), with real files and real folders: a session and its -wal go to the home trash
// under HOME ($HOME/.local/share/Trash, made 0700 when missing), each with its information
// file (the original path percent-encoded, the deletion date); a second file of the same name
// never replaces the first; where there is no home trash (HOME unset, HOME not a folder, an
// XDG_DATA_HOME that is missing) nothing moves and no folder is made anywhere, the current
// folder included (QFile::moveToTrash made files/ and info/ there and answered true); a
// relative XDG_DATA_HOME is ignored, as the XDG base directories say; a home "trash" that is a
// file is no trash; a file on another file system (tmpfs /dev/shm) goes to its $topdir/.Trash-
// $uid; and a session that cannot go whole stays whole where it was. The oracle is the file
// system itself, looked at here.
#include "session/SessionError.h"
#include "session/SessionTrash.h"

#include "tst_TestFiles.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace zmp;
using session::SessionTrash;

namespace {

std::string native(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

// Everything below `dir`, relative, sorted: what a move left where.
QStringList tree(const QString& dir) {
    QStringList out;
    QDirIterator it(dir, QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        out << QDir(dir).relativeFilePath(it.next());
    }
    out.sort();
    return out;
}

SessionTrash::Environment environment(const QString& home, const QString& dataHome = {}) {
    SessionTrash::Environment e;
    e.home = native(home);
    e.dataHome = native(dataHome);
    e.uid = static_cast<unsigned>(::getuid());
    return e;
}

} // namespace

class TestSessionTrash : public QObject {
    Q_OBJECT
    QString cwd_;

    // A session (the database and its -wal) in a folder of its own under `dir`.
    static QString session(const QTemporaryDir& dir, const QString& folder, const QString& name) {
        QDir(dir.path()).mkpath(folder);
        const QString path = dir.filePath(folder + "/" + name);
        test::writeTestFile(dir, folder + "/" + name, "the database");
        test::writeTestFile(dir, folder + "/" + name + "-wal", "its log");
        return path;
    }

private slots:
    void init() { cwd_ = QDir::currentPath(); }
    void cleanup() { QDir::setCurrent(cwd_); }

    void goesToTheHomeTrashUnderHome() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir("home")); // no .local/share yet
        const QString home = dir.filePath("home");
        const QString db = session(dir, "sessions", "walk #1.db");
        const SessionTrash trash(environment(home));
        const auto folder = trash.moveToTrash({native(db + "-wal"), native(db)});
        const QString t = home + "/.local/share/Trash";
        QCOMPARE(QString::fromStdString(folder.path), t);
        QVERIFY(folder.topdir.empty());
        QCOMPARE(QString::fromStdString(trash.shownAs(folder)),
                 QStringLiteral("~/.local/share/Trash"));
        QVERIFY(!QFileInfo::exists(db));
        QVERIFY(!QFileInfo::exists(db + "-wal"));
        QCOMPARE(test::readTestFile(t + "/files/walk #1.db"), QByteArray("the database"));
        QCOMPARE(test::readTestFile(t + "/files/walk #1.db-wal"), QByteArray("its log"));
        const QString info =
            QString::fromUtf8(test::readTestFile(t + "/info/walk #1.db.trashinfo"));
        const QString encoded =
            QString::fromUtf8(QUrl::toPercentEncoding(QFileInfo(db).absoluteFilePath(), "/"));
        QVERIFY2(info.startsWith("[Trash Info]\nPath=" + encoded + "\nDeletionDate="),
                 qPrintable(info));
        QVERIFY2(QRegularExpression("\nDeletionDate=\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\n$")
                     .match(info)
                     .hasMatch(),
                 qPrintable(info));
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(t).constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0700u);
    }

    void aSecondFileOfTheSameNameReplacesNothing() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home/.local/share"));
        const QString home = dir.filePath("home");
        const SessionTrash trash(environment(home));
        const QString first = session(dir, "a", "s.db");
        const QString second = session(dir, "b", "s.db");
        test::writeTestFile(dir, "b/s.db", "the second");
        trash.moveToTrash({native(first)});
        trash.moveToTrash({native(second)});
        const QString t = home + "/.local/share/Trash";
        QCOMPARE(test::readTestFile(t + "/files/s.db"), QByteArray("the database"));
        QCOMPARE(test::readTestFile(t + "/files/s.db.2"), QByteArray("the second"));
        QVERIFY(test::readTestFile(t + "/info/s.db.2.trashinfo")
                    .contains(QFile::encodeName(QFileInfo(second).absoluteFilePath())));
    }

    void noHomeTrashMakesNothingAnywhere_data() {
        QTest::addColumn<QString>("home");
        QTest::addColumn<QString>("dataHome");
        QTest::addColumn<QString>("why");
        QTest::newRow("HOME unset") << QString() << QString() << "HOME is not set";
        QTest::newRow("HOME a file")
            << "home-file" << QString() << "not an absolute path to a folder";
        QTest::newRow("HOME relative") << "relative-home" << QString() << "not an absolute path";
        QTest::newRow("XDG_DATA_HOME missing") << "home"
                                               << "missing-data"
                                               << "is not a folder";
    }
    void noHomeTrashMakesNothingAnywhere() {
        QFETCH(QString, home);
        QFETCH(QString, dataHome);
        QFETCH(QString, why);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home"));
        QVERIFY(QDir(dir.path()).mkpath("cwd"));
        test::writeTestFile(dir, "home-file", "not a folder");
        const QString db = session(dir, "sessions", "s.db");
        QVERIFY(QDir::setCurrent(dir.filePath("cwd"))); // where Qt made its files/ and info/
        const QStringList before = tree(dir.path());
        const QString h = home.isEmpty() || home == "relative-home" ? home : dir.filePath(home);
        const QString d = dataHome.isEmpty() ? QString() : dir.filePath(dataHome);
        const SessionTrash trash(environment(h, d));
        std::string whyNot;
        QVERIFY(!trash.folderFor(native(db), &whyNot));
        QVERIFY2(QString::fromStdString(whyNot).contains(why), whyNot.c_str());
        try {
            trash.moveToTrash({native(db + "-wal"), native(db)});
            QFAIL("moved without a trash");
        } catch (const session::SessionError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(why), e.what());
            QVERIFY2(QString::fromUtf8(e.what()).contains("s.db"), e.what());
        }
        QCOMPARE(tree(dir.path()), before); // nothing moved, nothing made
    }

    void aRelativeXdgDataHomeIsIgnored() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home"));
        QVERIFY(QDir(dir.path()).mkpath("cwd/rel"));
        const QString db = session(dir, "sessions", "s.db");
        QVERIFY(QDir::setCurrent(dir.filePath("cwd")));
        const SessionTrash trash(environment(dir.filePath("home"), "rel"));
        const auto folder = trash.moveToTrash({native(db)});
        QCOMPARE(QString::fromStdString(folder.path), dir.filePath("home/.local/share/Trash"));
        QVERIFY(QFileInfo::exists(dir.filePath("home/.local/share/Trash/files/s.db")));
        QCOMPARE(tree(dir.filePath("cwd")), QStringList{"rel"});
    }

    void anAbsoluteXdgDataHomeHoldsTheTrash() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home"));
        QVERIFY(QDir(dir.path()).mkpath("data"));
        const QString db = session(dir, "sessions", "s.db");
        const SessionTrash trash(environment(dir.filePath("home"), dir.filePath("data")));
        const auto folder = trash.moveToTrash({native(db)});
        QCOMPARE(QString::fromStdString(folder.path), dir.filePath("data/Trash"));
        QVERIFY(QFileInfo::exists(dir.filePath("data/Trash/files/s.db")));
        QVERIFY(QFileInfo::exists(dir.filePath("data/Trash/info/s.db.trashinfo")));
        QVERIFY(!QFileInfo::exists(dir.filePath("home/.local")));
    }

    void aTrashThatIsAFileIsNoTrash() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home/.local/share"));
        test::writeTestFile(dir, "home/.local/share/Trash", "a file");
        const QString db = session(dir, "sessions", "s.db");
        const SessionTrash trash(environment(dir.filePath("home")));
        std::string why;
        QVERIFY(!trash.folderFor(native(db), &why));
        QVERIFY2(QString::fromStdString(why).contains("is not a folder"), why.c_str());
        QVERIFY(QFileInfo::exists(db));
    }

    void anotherFileSystemHasItsOwnTrash() {
        // The home trash is under /tmp's file system (the test's folder); the session is on
        // tmpfs /dev/shm: its $topdir is /dev/shm, its trash /dev/shm/.Trash-$uid.
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home"));
        struct stat shm {};
        struct stat here {};
        if (::stat("/dev/shm", &shm) != 0 || ::access("/dev/shm", W_OK) != 0 ||
            ::stat(QFile::encodeName(dir.path()).constData(), &here) != 0 ||
            shm.st_dev == here.st_dev) {
            QSKIP("needs a writable /dev/shm on a file system of its own");
        }
        const QString own = QStringLiteral("/dev/shm/.Trash-%1").arg(::getuid());
        const bool existed = QFileInfo::exists(own);
        QTemporaryDir shmDir(QStringLiteral("/dev/shm/zmp-trash-test-XXXXXX"));
        QVERIFY(shmDir.isValid());
        const QString db = session(shmDir, "sessions", "s.db");
        const SessionTrash trash(environment(dir.filePath("home")));
        const auto folder = trash.moveToTrash({native(db)});
        QCOMPARE(QString::fromStdString(folder.topdir), QStringLiteral("/dev/shm"));
        QCOMPARE(QString::fromStdString(folder.path), own);
        QVERIFY(!QFileInfo::exists(db));
        // The trashed file is there under a name of its own; nothing was made in the home.
        bool found = false;
        for (const QString& name : QDir(own + "/info").entryList(QDir::Files)) {
            const QByteArray text = test::readTestFile(own + "/info/" + name);
            if (text.contains(QFile::encodeName(QFileInfo(db).absoluteFilePath()))) {
                found = true;
                const QString trashed = name.chopped(QStringLiteral(".trashinfo").size());
                QCOMPARE(test::readTestFile(own + "/files/" + trashed), QByteArray("the database"));
                QFile::remove(own + "/files/" + trashed);
                QFile::remove(own + "/info/" + name);
            }
        }
        QVERIFY(found);
        QVERIFY(!QFileInfo::exists(dir.filePath("home/.local")));
        if (!existed) {
            QDir(own).removeRecursively();
        }
    }

    void aSessionThatCannotGoWholeStaysWhole() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("home"));
        const QString db = session(dir, "sessions", "s.db");
        const QString gone = dir.filePath("sessions/s.db-shm"); // listed, but not there
        const SessionTrash trash(environment(dir.filePath("home")));
        try {
            trash.moveToTrash({native(db + "-wal"), native(gone), native(db)});
            QFAIL("moved a file that is not there");
        } catch (const session::SessionError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains("s.db-shm"), e.what());
        }
        QCOMPARE(test::readTestFile(db + "-wal"), QByteArray("its log"));
        QCOMPARE(test::readTestFile(db), QByteArray("the database"));
        const QString t = dir.filePath("home/.local/share/Trash");
        QCOMPARE(tree(t), (QStringList{"files", "info"})); // the real trash, empty
    }
};

QTEST_GUILESS_MAIN(TestSessionTrash)
#include "tst_SessionTrash.moc"
