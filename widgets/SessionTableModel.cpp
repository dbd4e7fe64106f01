#include "widgets/SessionTableModel.h"

#include <QBrush>
#include <QColor>
#include <QFileInfo>

#include <cmath>

namespace zmp::widgets {

namespace {

QString number(double v, int decimals) {
    // QString::number is locale-free: the figures read as zmpctl session list prints them.
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QVariant numberKey(double v) {
    return std::isfinite(v) ? QVariant(v) : QVariant();
}

QString textOr(const std::string& s) {
    return s.empty() ? QStringLiteral("–") : QString::fromStdString(s);
}

// What an H column says: the constant, or the law's line (eq. 11's form H = a·T_s + b).
QString hText(const session::RecordingSummary& s) {
    if (s.hMode == "law") {
        return QStringLiteral("law %1·Ts%2%3")
            .arg(number(s.hSlope, 3), s.hIntercept < 0 ? QStringLiteral("−") : QStringLiteral("+"),
                 number(std::abs(s.hIntercept), 3));
    }
    return number(s.h, 3);
}

QString oneLine(const std::string& s) {
    return QString::fromStdString(s).simplified(); // a note's new lines as spaces in a cell
}

} // namespace

SessionTableModel::SessionTableModel(QObject* parent)
    : QAbstractTableModel(parent) {}

void SessionTableModel::setEntries(std::vector<session::CatalogEntry> entries) {
    beginResetModel();
    entries_ = std::move(entries);
    endResetModel();
}

void SessionTableModel::setRecordingPath(const QString& path) {
    beginResetModel();
    recordingPath_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    endResetModel();
}

bool SessionTableModel::recording(const session::CatalogEntry& e) const {
    return !recordingPath_.isEmpty() &&
           QFileInfo(QString::fromStdString(e.file)).absoluteFilePath() == recordingPath_;
}

int SessionTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int SessionTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString SessionTableModel::text(const session::CatalogEntry& e, int column) const {
    if (column == File) {
        return QFileInfo(QString::fromStdString(e.file)).fileName();
    }
    if (column == Ended) {
        if (recording(e)) {
            return tr("recording");
        }
        return e.readable() ? QString::fromStdString(session::endingOf(e)) : tr("unreadable");
    }
    if (column == Note) {
        return oneLine(e.note);
    }
    if (column == Problem) {
        return oneLine(e.problem);
    }
    if (!e.summary) {
        return QStringLiteral("–");
    }
    const session::RecordingSummary& s = *e.summary;
    switch (column) {
    case Start:
        return textOr(s.startUtc);
    case Duration:
        return number(s.duration_s, 1);
    case Robot:
        return textOr(s.robot);
    case Gait:
        return textOr(s.gait);
    case Reference:
        return textOr(s.reference);
    case Alpha:
        return number(s.alpha, 3);
    case H:
        return hText(s);
    case Controller:
        return textOr(s.controller);
    case Steps:
        return QString::number(s.steps);
    case XnRms:
        return number(s.xnRms, 4);
    case NmRms:
        return number(s.nmRms_deg, 3);
    default:
        return {};
    }
}

QVariant SessionTableModel::sortKey(const session::CatalogEntry& e, int column) const {
    const auto* s = e.summary ? &*e.summary : nullptr;
    switch (column) {
    case Duration:
        return s ? numberKey(s->duration_s) : QVariant();
    case Alpha:
        return s ? numberKey(s->alpha) : QVariant();
    case H:
        return s ? numberKey(s->hMode == "law" ? s->hIntercept : s->h) : QVariant();
    case Steps:
        return s ? QVariant(static_cast<qulonglong>(s->steps)) : QVariant();
    case XnRms:
        return s ? numberKey(s->xnRms) : QVariant();
    case NmRms:
        return s ? numberKey(s->nmRms_deg) : QVariant();
    case Start:
        // ISO 8601 UTC sorts as text; a file without a summary by its name (which has the time)
        return s && !s->startUtc.empty() ? QVariant(QString::fromStdString(s->startUtc))
                                         : QVariant(text(e, File));
    default:
        return text(e, column);
    }
}

QVariant SessionTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const session::CatalogEntry& e = entries_[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        return text(e, index.column());
    case kSortRole:
        return sortKey(e, index.column());
    case kPathRole:
        return QString::fromStdString(e.file);
    case Qt::ToolTipRole: {
        QString tip = QString::fromStdString(e.file);
        if (!e.note.empty()) {
            tip += QStringLiteral("\n") + tr("Note: %1").arg(QString::fromStdString(e.note));
        }
        if (!e.problem.empty()) {
            tip += QStringLiteral("\n") + QString::fromStdString(e.problem);
        }
        return tip;
    }
    case Qt::ForegroundRole:
        if (!e.readable()) {
            return QBrush(QColor(0xc0, 0x20, 0x20)); // unreadable: never passes for a session
        }
        return {};
    case Qt::TextAlignmentRole: {
        const int c = index.column();
        const bool numeric =
            c == Duration || c == Alpha || c == H || c == Steps || c == XnRms || c == NmRms;
        return numeric ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    }
    default:
        return {};
    }
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case File:
        return tr("File");
    case Start:
        return tr("Start (UTC)");
    case Duration:
        return tr("Duration (s)");
    case Robot:
        return tr("Robot");
    case Gait:
        return tr("Gait");
    case Reference:
        return tr("Reference");
    case Alpha:
        return tr("α");
    case H:
        return tr("H");
    case Controller:
        return tr("Controller");
    case Steps:
        return tr("Steps");
    case Ended:
        return tr("Ended");
    case XnRms:
        return tr("XN_RMS");
    case NmRms:
        return tr("NM_RMS (°)");
    case Note:
        return tr("Note");
    case Problem:
        return tr("Problem");
    default:
        return {};
    }
}

} // namespace zmp::widgets
