#include "widgets/SessionBrowser.h"

#include "session/SessionAnnotator.h"
#include "session/SessionError.h"
#include "session/SessionTrash.h"
#include "widgets/FileChooser.h"
#include "widgets/SessionSortProxy.h"
#include "widgets/SessionTableModel.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace zmp::widgets {

namespace {

// A burst of changes (a recorder's -wal and -shm coming and going) lists once.
constexpr int kChangeGather_ms = 300;

// A session's files: the database and the SQLite companions that may lie beside it.
QStringList filesOf(const QString& path) {
    QStringList files{path};
    for (const char* suffix : {"-wal", "-shm", "-journal"}) {
        if (QFileInfo::exists(path + QLatin1String(suffix))) {
            files << path + QLatin1String(suffix);
        }
    }
    return files;
}

QString names(const QStringList& paths) {
    QStringList list;
    for (const QString& p : paths) {
        list << QFileInfo(p).fileName();
    }
    return list.join(QStringLiteral(", "));
}

QPushButton* button(const QString& text, const char* name, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(QLatin1String(name));
    return b;
}

// A question or a warning that does not block the window (the emergency stop stays within
// reach): `yes` runs when it is answered Yes (a question's default is Cancel).
template <typename F>
void ask(QWidget* parent, QMessageBox::Icon icon, const QString& title, const QString& text,
         const char* name, F yes) {
    const bool question = icon == QMessageBox::Question || icon == QMessageBox::Warning;
    auto* box = new QMessageBox(icon, title, text,
                                question ? QMessageBox::Yes | QMessageBox::Cancel : QMessageBox::Ok,
                                parent);
    box->setObjectName(QLatin1String(name));
    box->setAttribute(Qt::WA_DeleteOnClose);
    if (question) {
        box->setDefaultButton(QMessageBox::Cancel);
    }
    QObject::connect(box, &QMessageBox::finished, parent, [yes](int answer) { yes(answer); });
    box->setWindowModality(Qt::NonModal); // the emergency stop's button stays within reach
    box->show();
}

} // namespace

SessionBrowser::SessionBrowser(QWidget* parent)
    : QWidget(parent)
    , model_(new SessionTableModel(this))
    , proxy_(new SessionSortProxy(this))
    , view_(new QTableView(this))
    , filter_(new QLineEdit(this))
    , status_(new QLabel(this))
    , replay_(button(tr("&Replay"), "replaySession", this))
    , export_(button(tr("E&xport CSV…"), "exportSession", this))
    , note_(button(tr("&Note…"), "noteSession", this))
    , delete_(button(tr("&Delete…"), "deleteSession", this))
    , watcher_(new QFileSystemWatcher(this))
    , changed_(new QTimer(this)) {
    setObjectName("sessionBrowser");
    proxy_->setSourceModel(model_);
    view_->setObjectName("sessionTable");
    view_->setModel(proxy_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(SessionTableModel::Start, Qt::DescendingOrder); // the newest first
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->verticalHeader()->hide();
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    view_->horizontalHeader()->setStretchLastSection(true);
    view_->setWordWrap(false);

    filter_->setObjectName("sessionFilter");
    filter_->setPlaceholderText(tr("Filter: any text of a row (reference, note, ending…)"));
    filter_->setClearButtonEnabled(true);
    connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);

    auto* refresh = button(tr("Re&fresh"), "refreshSessions", this);
    auto* open = button(tr("&Open folder…"), "openSessionFolder", this);
    status_->setObjectName("sessionListStatus");
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* top = new QHBoxLayout;
    top->addWidget(filter_, 1);
    top->addWidget(refresh);
    top->addWidget(open);
    auto* actions = new QHBoxLayout;
    for (QPushButton* b : {replay_, export_, note_, delete_}) {
        actions->addWidget(b);
    }
    actions->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addLayout(actions);
    layout->addWidget(status_);

    connect(refresh, &QPushButton::clicked, this, &SessionBrowser::refresh);
    connect(open, &QPushButton::clicked, this, &SessionBrowser::chooseFolder);
    connect(replay_, &QPushButton::clicked, this, [this] {
        if (const QString p = currentPath(); !p.isEmpty()) {
            emit replayRequested(p);
        }
    });
    connect(view_, &QTableView::activated, this,
            [this] { replay_->click(); }); // Enter, double-click
    connect(export_, &QPushButton::clicked, this, [this] {
        if (const QString p = currentPath(); !p.isEmpty()) {
            emit exportRequested(p);
        }
    });
    connect(note_, &QPushButton::clicked, this, &SessionBrowser::editNote);
    connect(delete_, &QPushButton::clicked, this, &SessionBrowser::deleteSelected);
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        updateActions();
        emit selectionChanged(selectedPaths());
    });
    changed_->setSingleShot(true);
    changed_->setInterval(kChangeGather_ms);
    connect(changed_, &QTimer::timeout, this, &SessionBrowser::checkFolders);
    connect(watcher_, &QFileSystemWatcher::directoryChanged, changed_,
            static_cast<void (QTimer::*)()>(&QTimer::start));
    updateActions();
}

SessionBrowser::~SessionBrowser() {
    if (lister_.joinable()) {
        lister_.join();
    }
}

void SessionBrowser::setFolders(const QStringList& folders) {
    folders_.clear();
    for (const QString& f : folders) {
        const QString absolute = QDir(f).absolutePath();
        if (!f.isEmpty() && !folders_.contains(absolute)) {
            folders_ << absolute;
        }
    }
    watch();
    refresh();
}

void SessionBrowser::addFolder(const QString& folder) {
    setFolders(folders_ + QStringList{folder});
}

void SessionBrowser::setRecordingPath(const QString& path) {
    recordingPath_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    model_->setRecordingPath(path);
}

void SessionBrowser::watch() {
    if (!watcher_->directories().isEmpty()) {
        watcher_->removePaths(watcher_->directories());
    }
    for (const QString& f : folders_) {
        if (QFileInfo(f).isDir()) {
            watcher_->addPath(f);
        }
    }
}

std::vector<std::string> SessionBrowser::nativeFolders() const {
    std::vector<std::string> folders;
    for (const QString& f : folders_) {
        folders.push_back(QFile::encodeName(f).toStdString());
    }
    return folders;
}

SessionBrowser::Listing SessionBrowser::list(const QStringList& folders,
                                             const std::vector<std::string>& native) {
    QElapsedTimer clock;
    clock.start();
    Listing listing;
    // Before the files are read: a change while they are, is a change from this state.
    listing.state = session::SessionFolderState::of(native);
    for (const QString& folder : folders) {
        try {
            auto entries = session::listSessions(QFile::encodeName(folder).toStdString());
            for (auto& e : entries) {
                listing.entries.push_back(std::move(e));
            }
        } catch (const session::SessionError& e) {
            listing.problems << QString::fromUtf8(e.what());
        }
    }
    listing.elapsed_s = static_cast<double>(clock.nsecsElapsed()) / 1e9;
    return listing;
}

void SessionBrowser::checkFolders() {
    if (listing_) {
        checkAgain_ = true; // looked at once the listing under way is shown
        return;
    }
    const bool changed = !listed_ || session::SessionFolderState::of(nativeFolders()) != shown_;
    emit foldersChecked(changed);
    if (changed) {
        refresh();
    }
}

void SessionBrowser::refresh() {
    if (listing_) {
        again_ = true; // what changed meanwhile is listed next
        return;
    }
    if (lister_.joinable()) {
        lister_.join(); // the last listing's thread, already past its result
    }
    listing_ = true;
    ++listings_;
    emit listingStarted();
    status_->setText(tr("Listing…"));
    lister_ = std::thread([this, folders = folders_, native = nativeFolders()] {
        Listing result = list(folders, native);
        // Delivered in the window's thread; dropped with the browser if it is gone by then.
        QMetaObject::invokeMethod(
            this, [this, r = std::move(result)]() mutable { showListing(std::move(r)); },
            Qt::QueuedConnection);
    });
}

void SessionBrowser::showListing(Listing listing) {
    listing_ = false; // here, in the window's thread: a refresh asked meanwhile starts below
    shown_ = std::move(listing.state);
    listed_ = true;
    const QStringList selected = selectedPaths();
    const QString current = currentPath();
    const int count = static_cast<int>(listing.entries.size());
    int unreadable = 0;
    for (const auto& e : listing.entries) {
        unreadable += e.readable() ? 0 : 1;
    }
    model_->setEntries(std::move(listing.entries));
    // The selection kept across a listing, by file.
    QItemSelection keep;
    for (int row = 0; row < proxy_->rowCount(); ++row) {
        const QModelIndex i = proxy_->index(row, 0);
        const QString path = i.data(SessionTableModel::kPathRole).toString();
        if (selected.contains(path)) {
            keep.select(i, proxy_->index(row, SessionTableModel::ColumnCount - 1));
        }
        if (path == current) {
            view_->selectionModel()->setCurrentIndex(i, QItemSelectionModel::NoUpdate);
        }
    }
    view_->selectionModel()->select(keep, QItemSelectionModel::ClearAndSelect);
    QString text = tr("%n session(s) in %1 (listed in %2 s)", nullptr, count)
                       .arg(folders_.join(QStringLiteral(", ")))
                       .arg(listing.elapsed_s, 0, 'f', 2);
    if (unreadable > 0) {
        text += QStringLiteral("; ") + tr("%n cannot be read (see Problem)", nullptr, unreadable);
    }
    for (const QString& p : listing.problems) {
        text += QStringLiteral("\n") + p;
    }
    status_->setText(text);
    updateActions();
    emit listed(count);
    if (again_) {
        again_ = false;
        checkAgain_ = false;
        refresh();
    } else if (checkAgain_) {
        checkAgain_ = false;
        checkFolders();
    }
}

QStringList SessionBrowser::selectedPaths() const {
    QStringList paths;
    const QModelIndexList rows = view_->selectionModel()->selectedRows();
    std::set<int> order;
    for (const QModelIndex& i : rows) {
        order.insert(i.row());
    }
    for (const int row : order) {
        paths << proxy_->index(row, 0).data(SessionTableModel::kPathRole).toString();
    }
    return paths;
}

QString SessionBrowser::currentPath() const {
    const QModelIndex i = view_->currentIndex();
    return i.isValid() ? i.siblingAtColumn(0).data(SessionTableModel::kPathRole).toString()
                       : QString();
}

void SessionBrowser::updateActions() {
    const bool one = view_->currentIndex().isValid();
    replay_->setEnabled(one);
    export_->setEnabled(one);
    note_->setEnabled(one);
    delete_->setEnabled(!selectedPaths().isEmpty());
}

bool SessionBrowser::isRecording(const QString& path) const {
    return !recordingPath_.isEmpty() && QFileInfo(path).absoluteFilePath() == recordingPath_;
}

void SessionBrowser::say(const QString& text) {
    status_->setText(text);
    emit message(text);
}

bool SessionBrowser::setNote(const QString& path, const QString& text, QString* why) {
    try {
        session::SessionAnnotator(QFile::encodeName(path).toStdString())
            .setNote(text.toStdString());
    } catch (const session::SessionError& e) {
        if (why) {
            *why = QString::fromUtf8(e.what());
        }
        return false;
    }
    refresh();
    return true;
}

void SessionBrowser::editNote() {
    const QString path = currentPath();
    if (path.isEmpty()) {
        return;
    }
    auto* dialog = new QInputDialog(this);
    dialog->setObjectName("noteDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Note of %1").arg(QFileInfo(path).fileName()));
    dialog->setLabelText(tr("The session's note (replaces the one it has; empty clears it):"));
    dialog->setOption(QInputDialog::UsePlainTextEditForTextInput);
    const auto row = view_->currentIndex().siblingAtColumn(0);
    for (const auto& e : model_->entries()) {
        if (QString::fromStdString(e.file) == row.data(SessionTableModel::kPathRole).toString()) {
            dialog->setTextValue(QString::fromStdString(e.note)); // whole, not one line
        }
    }
    connect(dialog, &QInputDialog::textValueSelected, this, [this, path](const QString& text) {
        if (QString why; !setNote(path, text, &why)) {
            say(tr("Note refused: %1").arg(why));
            ask(this, QMessageBox::Critical, tr("Note"),
                tr("The note was not written:\n%1").arg(why), "noteRefused", [](int) {});
        } else {
            say(tr("Note written: %1").arg(QFileInfo(path).fileName()));
        }
    });
    dialog->open();
}

bool SessionBrowser::moveToTrash(const QString& path, QString* why, QString* where) {
    auto refuse = [why](const QString& text) {
        if (why) {
            *why = text;
        }
        return false;
    };
    if (isRecording(path)) {
        return refuse(tr("%1 is being recorded now: it is not deleted").arg(path));
    }
    // The companions first: a database trashed without its -wal would lose what it holds (and
    // SessionTrash puts every file back when one cannot go).
    const QStringList files = filesOf(path);
    std::vector<std::string> order;
    for (auto it = files.crbegin(); it != files.crend(); ++it) {
        order.push_back(QFile::encodeName(*it).toStdString());
    }
    try {
        const session::SessionTrash trash;
        const session::TrashFolder folder = trash.moveToTrash(order);
        if (where) {
            *where = QFile::decodeName(trash.shownAs(folder).c_str());
        }
    } catch (const session::SessionError& e) {
        return refuse(QString::fromUtf8(e.what()));
    }
    return true;
}

void SessionBrowser::deleteSelected() {
    QStringList paths = selectedPaths();
    QStringList refused;
    for (const QString& p : paths) {
        if (isRecording(p)) {
            refused << p;
        }
    }
    for (const QString& p : refused) {
        paths.removeAll(p);
    }
    if (!refused.isEmpty()) {
        say(tr("Not deleted: %1 is being recorded now").arg(names(refused)));
    }
    if (paths.isEmpty()) {
        return;
    }
    QString text =
        tr("Move %n session(s) to the trash?\n%1", nullptr, static_cast<int>(paths.size()))
            .arg(names(paths));
    for (const auto& e : model_->entries()) {
        if (paths.contains(QString::fromStdString(e.file)) && e.readable() && !e.closed) {
            text += QStringLiteral("\n") +
                    tr("%1 did not close: a console may still be recording it.")
                        .arg(QFileInfo(QString::fromStdString(e.file)).fileName());
        }
    }
    ask(this, QMessageBox::Question, tr("Delete sessions"), text, "deleteConfirm",
        [this, paths](int answer) {
            if (answer != QMessageBox::Yes) {
                return;
            }
            // Each trash it went to, with the files that went there (one, mostly).
            std::map<QString, QStringList> trashed;
            QStringList noTrash;
            QStringList whyNot;
            for (const QString& p : paths) {
                if (QString why, where; moveToTrash(p, &why, &where)) {
                    trashed[where] << p;
                } else {
                    noTrash << p;
                    whyNot << why;
                }
            }
            QStringList said;
            for (const auto& [where, files] : trashed) {
                said << tr("Moved to the trash (%1): %2").arg(where, names(files));
            }
            if (!said.isEmpty()) {
                say(said.join(QStringLiteral("; ")));
            }
            if (!noTrash.isEmpty()) {
                deleteForGood(noTrash, whyNot);
            }
            refresh();
        });
}

void SessionBrowser::deleteForGood(const QStringList& paths, const QStringList& why) {
    ask(this, QMessageBox::Warning, tr("Delete sessions for good"),
        tr("There is no trash for %1 here:\n%2\nDelete for good? This cannot be undone.")
            .arg(names(paths), why.join(QStringLiteral("\n"))),
        "deleteForGoodConfirm", [this, paths](int answer) {
            if (answer != QMessageBox::Yes) {
                say(tr("Not deleted: %1").arg(names(paths)));
                return;
            }
            QStringList failed;
            for (const QString& p : paths) {
                for (const QString& f : filesOf(p)) {
                    if (!isRecording(p) && !QFile::remove(f)) {
                        failed << f;
                    }
                }
            }
            say(failed.isEmpty()
                    ? tr("Deleted for good: %1").arg(names(paths))
                    : tr("Could not delete: %1").arg(failed.join(QStringLiteral(", "))));
            refresh();
        });
}

void SessionBrowser::chooseFolder() {
    FileChoice choice{tr("Open session folder")};
    choice.mode = QFileDialog::Directory;
    choice.objectName = QStringLiteral("sessionFolderDialog");
    chooseFile(this, choice, [this](const QString& folder) { addFolder(folder); });
}

} // namespace zmp::widgets
