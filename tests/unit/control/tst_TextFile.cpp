// control/TextFile: the one way files are read (within a bound) and written (whole or not at
// all, never onto an input). Oracles: the file system itself (stat, the bytes read back).
#include "control/Errors.h"
#include "control/TextFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

using namespace zmp::control;

namespace {

std::string read(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string("<missing>");
}

void write(const QString& path, const char* text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

std::filesystem::path fs(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

} // namespace

class TestTextFile : public QObject {
    Q_OBJECT
private slots:
    void readsWithinItsBound() {
        std::istringstream small(std::string(1000, 'x'));
        QCOMPARE(readBounded(small, "small", 1000).size(), std::size_t{1000});
        std::istringstream large(std::string(1001, 'x'));
        try {
            readBounded(large, "large", 1000);
            QFAIL("read beyond its bound");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).rfind("large: more than", 0) == 0, e.what());
        }
    }

    void anEndlessDeviceIsRefused() {
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 withInputFile("/dev/zero", [](std::istream&) { return 0; }));
    }

    void seesThroughLinks() {
        QTemporaryDir dir;
        const QString a = dir.filePath("a");
        write(a, "a");
        write(dir.filePath("b"), "b");
        QVERIFY(QFile::link(a, dir.filePath("sym")));
        QCOMPARE(::link(QFile::encodeName(a).constData(),
                        QFile::encodeName(dir.filePath("hard")).constData()),
                 0);
        QVERIFY(sameFile(fs(a), fs(dir.filePath("sym"))));
        QVERIFY(sameFile(fs(a), fs(dir.filePath("hard"))));
        QVERIFY(sameFile(fs(a), fs(dir.path() + "/../" + QDir(dir.path()).dirName() + "/a")));
        QVERIFY(!sameFile(fs(a), fs(dir.filePath("b"))));
        QVERIFY(!sameFile(fs(a), fs(dir.filePath("missing"))));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 refuseOutputOnInput(fs(dir.filePath("hard")), {fs(a)}));
        refuseOutputOnInput(fs(dir.filePath("b")), {fs(a), {}}); // another file: fine
    }

    void replacesAFileWholeOnCommitOnly() {
        QTemporaryDir dir;
        const QString path = dir.filePath("out.txt");
        write(path, "old");
        QVERIFY(::chmod(QFile::encodeName(path).constData(), 0640) == 0);
        {
            ReplacingFile file(fs(path));
            file.stream() << "new, half written";
            QCOMPARE(read(path), std::string("old")); // not before the commit
        }                                             // dropped uncommitted
        QCOMPARE(read(path), std::string("old"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"out.txt"});
        {
            ReplacingFile file(fs(path));
            file.stream() << "new";
            file.commit();
        }
        QCOMPARE(read(path), std::string("new"));
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(path).constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, mode_t{0640}); // the file keeps its mode
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"out.txt"});
    }

    void writesThroughASymlink() {
        QTemporaryDir dir;
        const QString target = dir.filePath("target.txt");
        write(target, "old");
        QVERIFY(QFile::link(target, dir.filePath("link.txt")));
        writeTextFile(fs(dir.filePath("link.txt")), "new");
        QCOMPARE(read(target), std::string("new"));
        QVERIFY(QFileInfo(dir.filePath("link.txt")).isSymLink()); // the link stays a link
    }

    void aFolderThatIsNotThereIsAFileError() {
        QVERIFY_THROWS_EXCEPTION(FileError, writeTextFile("/nonexistent-folder/x.txt", "x"));
    }
};

QTEST_GUILESS_MAIN(TestTextFile)
#include "tst_TextFile.moc"
