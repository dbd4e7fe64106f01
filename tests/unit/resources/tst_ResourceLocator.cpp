// resources::ResourceLocator: which folders a program looks in for its resource files, in which
// order, and that an installed program finds them beside itself and never in a source tree.
#include "resources/ResourceLocator.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <fstream>

using zmp::resources::ResourceLocator;
namespace fs = std::filesystem;

namespace {

void writeFile(const fs::path& path, const char* text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// ZMP_RESOURCES unset for one test, put back as it was afterwards.
class NoResourcesOverride {
public:
    NoResourcesOverride()
        : saved_(qgetenv("ZMP_RESOURCES"))
        , had_(qEnvironmentVariableIsSet("ZMP_RESOURCES")) {
        qunsetenv("ZMP_RESOURCES");
    }
    ~NoResourcesOverride() {
        if (had_) {
            qputenv("ZMP_RESOURCES", saved_);
        } else {
            qunsetenv("ZMP_RESOURCES");
        }
    }
    NoResourcesOverride(const NoResourcesOverride&) = delete;
    NoResourcesOverride& operator=(const NoResourcesOverride&) = delete;

private:
    QByteArray saved_;
    bool had_;
};

} // namespace

class TestResourceLocator : public QObject {
    Q_OBJECT

private slots:
    void theFirstFolderHoldingTheFileWins() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const fs::path root = dir.path().toStdString();
        writeFile(root / "b/control/m.model", "second");
        writeFile(root / "c/control/m.model", "third");
        // A folder of that name is not a file: skipped.
        fs::create_directories(root / "a/control/m.model");
        const ResourceLocator locator({root / "a", root / "b", root / "c"});
        const auto found = locator.find("control/m.model");
        QVERIFY(found.has_value());
        QCOMPARE(readFile(*found), std::string("second"));
        QVERIFY(!locator.find("control/absent.model").has_value());
        QVERIFY(!ResourceLocator({}).find("control/m.model").has_value());
    }

    void anInstalledProgramFindsItsResourcesBesideItself() {
        const NoResourcesOverride noOverride;
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const fs::path prefix = fs::path(dir.path().toStdString()) / "usr";
        writeFile(prefix / "share/zmp-console/control/default-svr.model", "installed");
        const auto locator = ResourceLocator::forExecutable(prefix / "bin/zmpctl");
        QCOMPARE(locator.folders().size(), std::size_t{1});
        QCOMPARE(locator.folders().front(), prefix / "share/zmp-console");
        const auto found = locator.find("control/default-svr.model");
        QVERIFY(found.has_value());
        QCOMPARE(readFile(*found), std::string("installed"));
    }

    void anInstalledProgramNeverLooksIntoTheSourceTree() {
        const NoResourcesOverride noOverride;
        // The source tree exists on this machine and holds the model; a program outside the
        // build tree still must not find it there.
        QVERIFY(
            fs::is_regular_file(fs::path(ZMP_SOURCE_DIR) / "resources/control/default-svr.model"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const auto locator =
            ResourceLocator::forExecutable(fs::path(dir.path().toStdString()) / "bin/zmp-console");
        QVERIFY(!locator.find("control/default-svr.model").has_value());
    }

    void aProgramInTheBuildTreeFallsBackToTheSourceTree() {
        const NoResourcesOverride noOverride;
        const fs::path exe = fs::path(ZMP_BINARY_DIR) / "app/zmpctl/zmpctl";
        const auto locator = ResourceLocator::forExecutable(exe);
        QCOMPARE(locator.folders().size(), std::size_t{2});
        QCOMPARE(locator.folders().back(), fs::path(ZMP_SOURCE_DIR) / "resources");
        const auto found = locator.find("control/default-svr.model");
        QVERIFY(found.has_value());
        QVERIFY(fs::equivalent(*found,
                               fs::path(ZMP_SOURCE_DIR) / "resources/control/default-svr.model"));
    }

    void theEnvironmentComesFirst() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const fs::path root = dir.path().toStdString();
        writeFile(root / "override/control/default-svr.model", "override");
        writeFile(root / "usr/share/zmp-console/control/default-svr.model", "installed");
        const NoResourcesOverride restore;
        qputenv("ZMP_RESOURCES", QByteArray::fromStdString((root / "override").string()));
        const auto locator = ResourceLocator::forExecutable(root / "usr/bin/zmpctl");
        QCOMPARE(locator.folders().front(), root / "override");
        QCOMPARE(readFile(*locator.find("control/default-svr.model")), std::string("override"));
        // Empty means unset: the override is not the current folder.
        qputenv("ZMP_RESOURCES", "");
        QCOMPARE(ResourceLocator::forExecutable(root / "usr/bin/zmpctl").folders().size(),
                 std::size_t{1});
    }

    void thisProgramIsFoundFromTheKernel() {
        const NoResourcesOverride noOverride;
        // This test runs inside the build tree: its own locator ends with the source tree.
        const auto locator = ResourceLocator::forThisProgram();
        QVERIFY(!locator.folders().empty());
        QCOMPARE(locator.folders().back(), fs::path(ZMP_SOURCE_DIR) / "resources");
        QVERIFY(locator.find("control/default-svr.model").has_value());
    }
};

QTEST_GUILESS_MAIN(TestResourceLocator)
#include "tst_ResourceLocator.moc"
