// The session browser (issue 14), offscreen: a folder of 20 real sessions and one file that is
// no session lists whole (the unreadable one with its problem); numbers sort as numbers (steps
// 1..20, not 1, 10, 11 ...) with the unknown last either way; the filter keeps the rows with its
// text; a new file in the folder is listed without asking; the note is written into the file
// (read back with SessionReader) and refused on a recording still open; delete asks first, then
// moves the file to the trash and says which; without a trash it asks to delete for good and
// makes no folder; the file being recorded is never deleted; the selection is what
// selectedPaths() and selectionChanged() give; a recording in the folder is not listed again
// for its own writes, only what changes the sessions is. Oracle: the sessions are written here
// (tests/support/tst_SessionFolder.h): session k walks k steps, with reference fixed, kurt or
// proposed by k mod 3.
#include "session/SessionReader.h"
#include "widgets/SessionBrowser.h"
#include "widgets/SessionSortProxy.h"
#include "widgets/SessionTableModel.h"

#include "tst_SessionFolder.h"
#include "tst_VisibleDialog.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <sys/stat.h>

using namespace zmp;
using widgets::SessionBrowser;
using widgets::SessionTableModel;

namespace {

constexpr int kSessions = 20;
const char* const kReferences[] = {"fixed", "kurt", "proposed"};

QString nameOf(int k) {
    return QStringLiteral("session-%1.db").arg(k, 2, 10, QLatin1Char('0'));
}

QStringList column(const SessionBrowser& b, int c) {
    QStringList texts;
    for (int row = 0; row < b.proxy()->rowCount(); ++row) {
        texts << b.proxy()->index(row, c).data().toString();
    }
    return texts;
}

int rowOf(const SessionBrowser& b, const QString& fileName) {
    return static_cast<int>(column(b, SessionTableModel::File).indexOf(fileName));
}

void select(SessionBrowser& b, const QStringList& fileNames) {
    b.view()->clearSelection();
    for (const QString& f : fileNames) {
        const int row = rowOf(b, f);
        QVERIFY2(row >= 0, qPrintable(f));
        b.view()->selectionModel()->select(b.proxy()->index(row, 0),
                                           QItemSelectionModel::Select | QItemSelectionModel::Rows);
        b.view()->selectionModel()->setCurrentIndex(b.proxy()->index(row, 0),
                                                    QItemSelectionModel::NoUpdate);
    }
}

QString noteIn(const QString& path) {
    const session::SessionReader r(path.toStdString(), session::SessionReader::Depth::Metadata);
    const auto it = r.metadata().values.find(session::metadata_key::kNote);
    return it == r.metadata().values.end() ? QString() : QString::fromStdString(it->second);
}

} // namespace

class TestSessionBrowser : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString trash_;
    std::unique_ptr<SessionBrowser> browser_;

    QString path(const QString& name) const { return dir_.filePath(name); }

    void listAgain() {
        QSignalSpy listed(browser_.get(), &SessionBrowser::listed);
        browser_->refresh();
        QVERIFY(listed.wait(20000));
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        for (int k = 1; k <= kSessions; ++k) {
            test::SessionSpec s;
            s.steps = k;
            s.reference = kReferences[k % 3];
            s.alpha = 0.05 * k;
            s.amplitude_m = 0.0002 * k;
            s.startUtc = QStringLiteral("2026-12-%1T10:00:00Z")
                             .arg(k, 2, 10, QLatin1Char('0'))
                             .toStdString();
            test::writeSession(path(nameOf(k)), s);
        }
        QFile broken(path("broken.db"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write(QByteArray(8192, 'z'));
        broken.close();
        browser_ = std::make_unique<SessionBrowser>();
        browser_->resize(1200, 600);
        browser_->show();
        QSignalSpy listed(browser_.get(), &SessionBrowser::listed);
        browser_->setFolders({dir_.path()});
        QVERIFY(listed.wait(20000));
    }

    void listsEverySessionAndTheUnreadable() {
        QCOMPARE(browser_->proxy()->rowCount(), kSessions + 1);
        const int row = rowOf(*browser_, "broken.db");
        QVERIFY(row >= 0);
        QCOMPARE(browser_->proxy()->index(row, SessionTableModel::Ended).data().toString(),
                 QStringLiteral("unreadable"));
        const QString problem =
            browser_->proxy()->index(row, SessionTableModel::Problem).data().toString();
        QVERIFY2(problem.contains("broken.db"), qPrintable(problem));
        // A session's row says what its summary says.
        const int seven = rowOf(*browser_, nameOf(7));
        const auto cell = [&](int c) {
            return browser_->proxy()->index(seven, c).data().toString();
        };
        QCOMPARE(cell(SessionTableModel::Steps), QStringLiteral("7"));
        QCOMPARE(cell(SessionTableModel::Reference), QString::fromLatin1(kReferences[7 % 3]));
        QCOMPARE(cell(SessionTableModel::Alpha), QStringLiteral("0.350"));
        QCOMPARE(cell(SessionTableModel::H), QStringLiteral("0.450"));
        QCOMPARE(cell(SessionTableModel::Controller), QStringLiteral("pd"));
        QCOMPARE(cell(SessionTableModel::Ended), QStringLiteral("walked"));
        QCOMPARE(cell(SessionTableModel::Robot), QStringLiteral("sim"));
        QCOMPARE(cell(SessionTableModel::Start), QStringLiteral("2026-12-07T10:00:00Z"));
        QVERIFY(cell(SessionTableModel::XnRms) != QStringLiteral("–"));
    }

    void sortsNumbersAsNumbers() {
        QStringList ascending;
        for (int k = 1; k <= kSessions; ++k) {
            ascending << QString::number(k);
        }
        browser_->view()->sortByColumn(SessionTableModel::Steps, Qt::AscendingOrder);
        QCOMPARE(column(*browser_, SessionTableModel::Steps), ascending + QStringList{"–"});
        browser_->view()->sortByColumn(SessionTableModel::Steps, Qt::DescendingOrder);
        QStringList descending(ascending.rbegin(), ascending.rend());
        QCOMPARE(column(*browser_, SessionTableModel::Steps), descending + QStringList{"–"});
        // The error grows with k: so does XN_RMS (eq. 12), sorted as numbers.
        browser_->view()->sortByColumn(SessionTableModel::XnRms, Qt::AscendingOrder);
        QStringList files;
        for (int k = 1; k <= kSessions; ++k) {
            files << nameOf(k);
        }
        QCOMPARE(column(*browser_, SessionTableModel::File), files + QStringList{"broken.db"});
    }

    void filtersByText() {
        browser_->filter()->setText(QStringLiteral("KURT"));
        int kurt = 0;
        for (int k = 1; k <= kSessions; ++k) {
            kurt += k % 3 == 1 ? 1 : 0;
        }
        QCOMPARE(browser_->proxy()->rowCount(), kurt);
        for (const QString& r : column(*browser_, SessionTableModel::Reference)) {
            QCOMPARE(r, QStringLiteral("kurt"));
        }
        browser_->filter()->setText(QStringLiteral("cannot be read"));
        QCOMPARE(browser_->proxy()->rowCount(), 0);
        browser_->filter()->setText(QStringLiteral("broken"));
        QCOMPARE(browser_->proxy()->rowCount(), 1);
        browser_->filter()->clear();
        QCOMPARE(browser_->proxy()->rowCount(), kSessions + 1);
    }

    void listsAgainWhenTheFolderChanges() {
        test::SessionSpec s;
        s.steps = 33;
        test::writeSession(path("session-new.db"), s);
        QTRY_COMPARE_WITH_TIMEOUT(browser_->proxy()->rowCount(), kSessions + 2, 20000);
        QVERIFY(rowOf(*browser_, "session-new.db") >= 0);
        QVERIFY(QFile::remove(path("session-new.db")));
        QTRY_COMPARE_WITH_TIMEOUT(browser_->proxy()->rowCount(), kSessions + 1, 20000);
    }

    void selectionIsTheSeam() {
        QSignalSpy changed(browser_.get(), &SessionBrowser::selectionChanged);
        browser_->view()->sortByColumn(SessionTableModel::File, Qt::AscendingOrder);
        select(*browser_, {nameOf(3), nameOf(5)});
        const QStringList expected{path(nameOf(3)), path(nameOf(5))};
        QCOMPARE(browser_->selectedPaths(), expected);
        QVERIFY(!changed.isEmpty());
        QCOMPARE(changed.last().at(0).toStringList(), expected);
    }

    void noteIsWrittenIntoTheFile() {
        select(*browser_, {nameOf(4)});
        browser_->findChild<QPushButton*>("noteSession")->click();
        QInputDialog* d = nullptr;
        QTRY_VERIFY((d = test::visibleDialog<QInputDialog>("noteDialog")) != nullptr);
        d->setTextValue(QStringLiteral("slipped on the mat\nsecond line"));
        d->accept();
        QCOMPARE(noteIn(path(nameOf(4))), QStringLiteral("slipped on the mat\nsecond line"));
        QTRY_COMPARE_WITH_TIMEOUT(browser_->proxy()
                                      ->index(rowOf(*browser_, nameOf(4)), SessionTableModel::Note)
                                      .data()
                                      .toString(),
                                  QStringLiteral("slipped on the mat second line"), 20000);
        browser_->filter()->setText(QStringLiteral("slipped"));
        QCOMPARE(column(*browser_, SessionTableModel::File), QStringList{nameOf(4)});
        browser_->filter()->clear();
    }

    void noteRefusedOnARecordingStillOpen() {
        session::SessionMetadata m;
        m.robotId = "sim";
        session::SessionWriter open(path("open.db").toStdString(), m); // not closed
        QString why;
        QVERIFY(!browser_->setNote(path("open.db"), QStringLiteral("x"), &why));
        QVERIFY2(why.contains("open.db"), qPrintable(why));
        open.close();
        QVERIFY(QFile::remove(path("open.db")));
    }

    void deleteAsksThenMovesToTheTrash() {
        listAgain();
        select(*browser_, {nameOf(9)});
        browser_->findChild<QPushButton*>("deleteSession")->click();
        QMessageBox* box = nullptr;
        QTRY_VERIFY((box = test::visibleDialog<QMessageBox>("deleteConfirm")) != nullptr);
        QVERIFY2(box->text().contains(nameOf(9)), qPrintable(box->text()));
        // Not modal: the main window's emergency stop button stays within reach meanwhile.
        QCOMPARE(box->windowModality(), Qt::NonModal);
        QCOMPARE(QApplication::activeModalWidget(), nullptr);
        box->button(QMessageBox::Cancel)->click();
        QVERIFY(QFile::exists(path(nameOf(9))));

        select(*browser_, {nameOf(9)});
        browser_->findChild<QPushButton*>("deleteSession")->click();
        QTRY_VERIFY((box = test::visibleDialog<QMessageBox>("deleteConfirm")) != nullptr);
        QSignalSpy said(browser_.get(), &SessionBrowser::message);
        box->button(QMessageBox::Yes)->click();
        QVERIFY(!QFile::exists(path(nameOf(9))));
        QVERIFY2(QFile::exists(trash_ + "/files/" + nameOf(9)), qPrintable(trash_));
        QVERIFY(QFile::exists(trash_ + "/info/" + nameOf(9) + ".trashinfo"));
        // Where it went, said: the trash the desktop shows.
        QVERIFY(!said.isEmpty());
        QCOMPARE(said.last().at(0).toString(),
                 QStringLiteral("Moved to the trash (%1): %2").arg(trash_, nameOf(9)));
        QTRY_COMPARE_WITH_TIMEOUT(rowOf(*browser_, nameOf(9)), -1, 20000);
    }

    void withoutATrashAsksToDeleteForGoodAndMakesNoFolder() {
        // No home trash: HOME unset, XDG_DATA_HOME relative (ignored). QFile::moveToTrash then
        // made its files/ and info/ (or rel/Trash) in the current folder and said it had
        // trashed the session.
        listAgain();
        const QByteArray home = qgetenv("HOME");
        const QByteArray data = qgetenv("XDG_DATA_HOME");
        const QString cwd = QDir::currentPath();
        QTemporaryDir here;
        QVERIFY(QDir(here.path()).mkdir("rel"));
        QVERIFY(QDir::setCurrent(here.path()));
        qunsetenv("HOME");
        qputenv("XDG_DATA_HOME", "rel");
        const auto restore = qScopeGuard([&] {
            qputenv("HOME", home);
            qputenv("XDG_DATA_HOME", data);
            QDir::setCurrent(cwd);
        });
        select(*browser_, {nameOf(11)});
        browser_->findChild<QPushButton*>("deleteSession")->click();
        QMessageBox* box = nullptr;
        QTRY_VERIFY((box = test::visibleDialog<QMessageBox>("deleteConfirm")) != nullptr);
        box->button(QMessageBox::Yes)->click();
        QMessageBox* forGood = nullptr;
        QTRY_VERIFY((forGood = test::visibleDialog<QMessageBox>("deleteForGoodConfirm")) !=
                    nullptr);
        QVERIFY2(forGood->text().contains(nameOf(11)), qPrintable(forGood->text()));
        QVERIFY2(forGood->text().contains("HOME is not set"), qPrintable(forGood->text()));
        QCOMPARE(forGood->windowModality(), Qt::NonModal);
        QVERIFY(QFile::exists(path(nameOf(11))));
        const auto everything = QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot;
        QCOMPARE(QDir(here.path()).entryList(everything), QStringList{"rel"});
        QCOMPARE(QDir(here.filePath("rel")).entryList(everything), QStringList());
        QSignalSpy said(browser_.get(), &SessionBrowser::message);
        forGood->button(QMessageBox::Cancel)->click();
        QVERIFY(QFile::exists(path(nameOf(11))));
        QVERIFY(!said.isEmpty());
        QCOMPARE(said.last().at(0).toString(), QStringLiteral("Not deleted: %1").arg(nameOf(11)));
    }

    void neverDeletesTheRecording() {
        browser_->setRecordingPath(path(nameOf(10)));
        const int row = rowOf(*browser_, nameOf(10));
        QCOMPARE(browser_->proxy()->index(row, SessionTableModel::Ended).data().toString(),
                 QStringLiteral("recording"));
        QSignalSpy said(browser_.get(), &SessionBrowser::message);
        select(*browser_, {nameOf(10)});
        browser_->findChild<QPushButton*>("deleteSession")->click();
        QVERIFY(!said.isEmpty());
        QVERIFY2(said.last().at(0).toString().contains("recorded"),
                 qPrintable(said.last().at(0).toString()));
        QVERIFY(test::visibleDialog<QMessageBox>("deleteConfirm") == nullptr);
        QString why;
        QVERIFY(!browser_->moveToTrash(path(nameOf(10)), &why));
        QVERIFY(QFile::exists(path(nameOf(10))));
        browser_->setRecordingPath({});
    }

    void aRecordingInTheFolderListsOnlyWhatChanges() {
        // A real recording in the watched folder, batch after batch, and what makes the
        // folder's watcher report its companions each time: a reader opening its log (as root,
        // SQLite hands the log's owner over, a change of the file's attributes) and the -wal's
        // and -shm's times set. The browser looks every time (foldersChecked) and lists only
        // for what changed the sessions: the recording's file when it appears, a session
        // moved in, the recording when it closes.
        constexpr int kBatches = 20;
        QTemporaryDir folder;
        QTemporaryDir elsewhere;
        for (int k = 1; k <= 3; ++k) {
            test::SessionSpec s;
            s.steps = k;
            test::writeSession(folder.filePath(nameOf(k)), s);
        }
        SessionBrowser browser;
        QSignalSpy listed(&browser, &SessionBrowser::listed);
        browser.setFolders({folder.path()});
        QVERIFY(listed.wait(20000));
        const QString recording = folder.filePath("recording.db");
        session::SessionMetadata m;
        m.robotId = "sim";
        session::SessionWriter writer(recording.toStdString(), m);
        browser.setRecordingPath(recording);
        QTRY_COMPARE_WITH_TIMEOUT(browser.proxy()->rowCount(), 4, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(!browser.listing(), 20000);
        const int listings = browser.listings();

        QSignalSpy checked(&browser, &SessionBrowser::foldersChecked);
        std::vector<session::LoopSample> batch(10);
        for (int b = 0; b < kBatches; ++b) {
            for (std::size_t i = 0; i < batch.size(); ++i) {
                batch[i].period = static_cast<std::uint64_t>(b) * batch.size() + i;
                batch[i].arrival_ns = static_cast<std::int64_t>(batch[i].period) * 10'000'000;
            }
            writer.write(batch, {});
            if (b % 5 == 4) {
                writer.checkpoint();
            }
            {
                const session::SessionReader reader(recording.toStdString(),
                                                    session::SessionReader::Depth::Metadata);
            }
            for (const char* companion : {"-wal", "-shm"}) {
                QCOMPARE(::utimensat(AT_FDCWD, QFile::encodeName(recording + companion).constData(),
                                     nullptr, 0),
                         0);
            }
            QVERIFY2(checked.wait(20000), qPrintable(QStringLiteral("batch %1").arg(b)));
        }
        QCOMPARE(browser.listings(), listings);
        for (const QList<QVariant>& c : checked) {
            QCOMPARE(c.at(0).toBool(), false);
        }

        // A session moved in whole: listed, once.
        test::SessionSpec s;
        s.steps = 7;
        test::writeSession(elsewhere.filePath("moved.db"), s);
        QVERIFY(QFile::rename(elsewhere.filePath("moved.db"), folder.filePath("moved.db")));
        QTRY_COMPARE_WITH_TIMEOUT(browser.proxy()->rowCount(), 5, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(!browser.listing(), 20000);
        QCOMPARE(browser.listings(), listings + 1);

        // The recording closes (its -wal goes): listed again, with its summary.
        writer.close("walked");
        browser.setRecordingPath({});
        QTRY_COMPARE_WITH_TIMEOUT(
            browser.proxy()
                ->index(rowOf(browser, "recording.db"), SessionTableModel::Ended)
                .data()
                .toString(),
            QStringLiteral("walked"), 20000);
        QCOMPARE(browser.listings(), listings + 2);
    }

public:
    explicit TestSessionBrowser(QString trash)
        : trash_(std::move(trash)) {}
};

int main(int argc, char** argv) {
    // The desktop's trash of this test alone (XDG: $XDG_DATA_HOME/Trash), beside its files.
    QTemporaryDir home;
    qputenv("XDG_DATA_HOME", QFile::encodeName(home.path()));
    QApplication app(argc, argv);
    TestSessionBrowser test(home.path() + QStringLiteral("/Trash"));
    return QTest::qExec(&test, argc, argv);
}

#include "tst_SessionBrowser.moc"
