#pragma once

#include "session/SessionCatalog.h"

#include <QStringList>
#include <QWidget>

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
/// never waits for a folder; listed again when a folder changes (QFileSystemWatcher) or on
/// Refresh. Its actions: replay and export (asked of the window: replayRequested,
/// exportRequested), the note (session::SessionAnnotator, which refuses a file still being
/// recorded) and delete (asked first; to the desktop's trash, or, where there is none, for good
/// only when asked again; never the file being recorded now).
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

    /// Sets the note of `path` (SessionAnnotator); false with *why when it is refused.
    bool setNote(const QString& path, const QString& text, QString* why = nullptr);
    /// Moves `path` and its SQLite companions to the desktop's trash; false with *why when it
    /// is refused (the recording) or there is no trash.
    bool moveToTrash(const QString& path, QString* why = nullptr);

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
    /// A listing was shown: `sessions` rows.
    void listed(int sessions);
    /// What was done or refused, for the status bar.
    void message(const QString& text);

private:
    struct Listing {
        std::vector<session::CatalogEntry> entries;
        QStringList problems; ///< folders that could not be read, each saying why
        double elapsed_s = 0;
    };
    static Listing list(const QStringList& folders);
    void showListing(Listing listing);
    void watch();
    void updateActions();
    bool isRecording(const QString& path) const;
    void deleteForGood(const QStringList& paths);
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
    bool listing_ = false; ///< read and written in the window's thread only
    bool again_ = false;
};

} // namespace zmp::widgets
