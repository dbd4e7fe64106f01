#pragma once

#include "link/ConnectionState.h"
#include "link/LinkStatistics.h"
#include "loop/LoopFigures.h"

#include <QWidget>

#include <map>

class QLabel;

namespace zmp::widgets {

/// The link's health at a glance: frames and bytes each way, CRC failures, resyncs, sequence
/// gaps, the last frame's age, round trip, arrival jitter, losses, and the samples the GUI had
/// to drop; beside them the loop's latency (frame arrival to command written, p50/p99/max over
/// the last 10 s) and the robot's own state as its frames report it (hold, fallen, command
/// timeout, faults). The age turns red when frames stop coming. Nothing stale stays: on
/// disconnect every value is cleared; while the link is not up the latency and the robot's
/// state are.
class LinkStatusPanel : public QWidget {
    Q_OBJECT
public:
    explicit LinkStatusPanel(QWidget* parent = nullptr);

    /// The text shown for a row ("crc", "age", ...), for tests.
    QString value(const QString& key) const;

public slots:
    void setDescription(const QString& text);
    void setStatistics(const zmp::link::LinkStatistics& statistics, quint64 guiDrops);
    void setFigures(const zmp::loop::LoopFigures& figures);
    void showConnection(const zmp::link::ConnectionState& state);
    /// Every value back to "–".
    void clear();

private:
    void addRow(const QString& key, const QString& label);
    void clearFigures();

    QLabel* description_ = nullptr;
    std::map<QString, QLabel*> values_;
    bool connected_ = false; ///< figures arriving while not connected are stale: not shown
};

} // namespace zmp::widgets
