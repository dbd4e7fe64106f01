#pragma once

#include "link/LinkStatistics.h"

#include <QWidget>

#include <map>

class QLabel;

namespace zmp::widgets {

/// The link's health at a glance: frames and bytes each way, CRC failures, resyncs, sequence
/// gaps, the last frame's age, round trip, arrival jitter, losses, and the samples the GUI had
/// to drop. The age turns red when frames stop coming.
class LinkStatusPanel : public QWidget {
    Q_OBJECT
public:
    explicit LinkStatusPanel(QWidget* parent = nullptr);

    /// The text shown for a row ("crc", "age", ...), for tests.
    QString value(const QString& key) const;

public slots:
    void setDescription(const QString& text);
    void setStatistics(const zmp::link::LinkStatistics& statistics, quint64 guiDrops);

private:
    void addRow(const QString& key, const QString& label);

    QLabel* description_ = nullptr;
    std::map<QString, QLabel*> values_;
};

} // namespace zmp::widgets
