#pragma once

#include "session/SessionCatalog.h"

#include <QAbstractTableModel>
#include <QString>

#include <vector>

namespace zmp::widgets {

/// The sessions of the browser's folders, one row a file (session::CatalogEntry, read from each
/// file's metadata): its name, start, duration, robot, gait, reference, α, H, controller, steps
/// walked, how it ended, XN_RMS, NM_RMS (eqs. 12-13), note, and what is wrong with it. A file
/// that cannot be read is a row too, with its problem. Qt::DisplayRole is the text shown;
/// kSortRole the value to sort by (numbers as numbers, an unknown number as an invalid
/// QVariant); kPathRole the file's path.
class SessionTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        File,
        Start,
        Duration,
        Robot,
        Gait,
        Reference,
        Alpha,
        H,
        Controller,
        Steps,
        Ended,
        XnRms,
        NmRms,
        Note,
        Problem,
        ColumnCount
    };
    static constexpr int kSortRole = Qt::UserRole + 1;
    static constexpr int kPathRole = Qt::UserRole + 2;

    explicit SessionTableModel(QObject* parent = nullptr);

    /// Shows `entries` in place of the rows shown.
    void setEntries(std::vector<session::CatalogEntry> entries);
    const std::vector<session::CatalogEntry>& entries() const { return entries_; }
    /// The file being recorded now: its row says "recording" (compared by absolute path).
    void setRecordingPath(const QString& path);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QString text(const session::CatalogEntry& e, int column) const;
    QVariant sortKey(const session::CatalogEntry& e, int column) const;
    bool recording(const session::CatalogEntry& e) const;

    std::vector<session::CatalogEntry> entries_;
    QString recordingPath_;
};

} // namespace zmp::widgets
