#pragma once

#include "session/SessionCatalog.h"
#include "session/SessionFolderState.h"

#include <QStringList>
#include <QWidget>

#include <string>
#include <thread>
#include <vector>

class QFileSystemWatcher;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;
class QTimer;

namespace zmp::widgets {

class SessionSortProxy;
class SessionTableModel;

/// The session browser (issue 14): the sessions of the data folder and of any folder opened,
/// one row a file, from each file's metadata (session::listSessions, no sample read), sortable
/// by any column and filtered by a text. Listed on a thread of its own, so that the window
/// never waits for a folder; listed again on Refresh, and when a folder's sessions change
/// (QFileSystemWatcher, then session::SessionFolderState: not for a recording's own writes),
/// one listing at a time. Its actions: replay and export (asked of the window: replayRequested,
/// exportRequested), the note (session::SessionAnnotator, which refuses a file still being
/// recorded) and delete (asked first; to the desktop's trash, session::SessionTrash, or, where
/// there is none, for good only when asked again; never the file being recorded now).
class SessionBrowser : public QWidget {
    Q_OBJECT
public:
    explicit SessionBrowser(QWidget* parent = nullptr);
    /// Waits for a listing under way (a folder of 1,000 sessions lists in well under a second).
    ~SessionBrowser() override;

    /// The folders listed, the data folder first.
    QStringList folders() const { return folders_; }
    void setFolders(const QStringList& folders);
    /// Adds `folder` (File ▸ Open session folder…) and lists again.
    void addFolder(const QString& folder);
    /// The file being recorded now: shown as recording, never deleted.
    void setRecordingPath(const QString& path);

    /// The sessions selected, as file paths in the order shown (the seam for the estimate, the
    /// H law and SVR training).
    QStringList selectedPaths() const;
    /// The session of the current row; empty when there is none.
    QString currentPath() const;
    bool listing() const { return listing_; }
    /// How many listings were started (each reads every file's metadata).
    int listings() const { return listings_; }

    /// Sets the note of `path` (SessionAnnotator); false with *why when it is refused.
    bool setNote(const QString& path, const QString& text, QString* why = nullptr);
    /// Moves `path` and its SQLite companions to the desktop's trash (session::SessionTrash:
    /// the home trash or the file system's own, never a folder of its own making), with *where
    /// the trash as the operator is told it ("~/.local/share/Trash"); false with *why when it
    /// is refused (the recording), there is no trash for it, or the move failed (every file is
    /// then where it was).
    bool moveToTrash(const QString& path, QString* why = nullptr, QString* where = nullptr);

    SessionTableModel* model() const { return model_; }
    SessionSortProxy* proxy() const { return proxy_; }
    QTableView* view() const { return view_; }
    QLineEdit* filter() const { return filter_; }

public slots:
    /// Lists the folders again, in the background (once more after it when asked meanwhile).
    void refresh();
    /// Asks for a folder to add (a dialog that does not block the window).
    void chooseFolder();
    /// Asks for the current session's note (a dialog that does not block the window).
    void editNote();
    /// Asks, then deletes the selected sessions (to the trash).
    void deleteSelected();

signals:
    void selectionChanged(const QStringList& paths);
    void replayRequested(const QString& path);
    void exportRequested(const QString& path);
    /// A listing began (listings() counts them).
    void listingStarted();
    /// A listing was shown: `sessions` rows.
    void listed(int sessions);
    /// The folders' watcher reported changes and they were looked at: `listsAgain` when the
    /// sessions they hold changed (session::SessionFolderState), else nothing is listed.
    void foldersChecked(bool listsAgain);
    /// What was done or refused, for the status bar.
    void message(const QString& text);

private:
    struct Listing {
        session::SessionFolderState state; ///< the folders' state when the listing began
        std::vector<session::CatalogEntry> entries;
        QStringList problems; ///< folders that could not be read, each saying why
        double elapsed_s = 0;
    };
    static Listing list(const QStringList& folders, const std::vector<std::string>& native);
    std::vector<std::string> nativeFolders() const;
    /// After the watcher's changes: lists again only when the folders' state is not the one
    /// shown (a recording's own -wal and -shm change it not), never while a listing runs.
    void checkFolders();
    void showListing(Listing listing);
    void watch();
    void updateActions();
    bool isRecording(const QString& path) const;
    /// Asks, then deletes `paths` for good; `why`: why each has no trash.
    void deleteForGood(const QStringList& paths, const QStringList& why);
    void say(const QString& text);

    QStringList folders_;
    QString recordingPath_;
    SessionTableModel* model_;
    SessionSortProxy* proxy_;
    QTableView* view_;
    QLineEdit* filter_;
    QLabel* status_;
    QPushButton* replay_;
    QPushButton* export_;
    QPushButton* note_;
    QPushButton* delete_;
    QFileSystemWatcher* watcher_;
    QTimer* changed_; ///< gathers a burst of folder changes into one listing
    std::thread lister_;
    bool listing_ = false;              ///< read and written in the window's thread only
    bool again_ = false;                ///< refresh() asked while listing: list again after it
    bool checkAgain_ = false;           ///< the folders changed while listing: check after it
    bool listed_ = false;               ///< shown_ holds a listing's state
    session::SessionFolderState shown_; ///< the state of the folders the rows show
    int listings_ = 0;
};

} // namespace zmp::widgets
