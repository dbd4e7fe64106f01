#pragma once

#include "session/SessionEvent.h"

#include <QPlainTextEdit>

namespace zmp::widgets {

/// The session's events as they happen (state changes with reasons, parameter edits, link
/// events, the robot's reports), newest last; the oldest go past 5000 lines.
class EventLog : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit EventLog(QWidget* parent = nullptr);

public slots:
    void addEvent(const zmp::session::SessionEvent& event);
    void addText(const QString& kind, const QString& text);
    /// A finished step's indexes (eqs. 12-13), as the live loop and the replay report them.
    void addStepIndexes(int step, double xnRms, double nmRms_deg, qulonglong samples);
};

} // namespace zmp::widgets
