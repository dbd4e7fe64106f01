#include "widgets/EventLog.h"

#include <QTime>

namespace zmp::widgets {

EventLog::EventLog(QWidget* parent)
    : QPlainTextEdit(parent) {
    setObjectName("eventLog");
    setReadOnly(true);
    setMaximumBlockCount(5000);
    setFont(QFont(QStringLiteral("monospace")));
}

void EventLog::addEvent(const session::SessionEvent& event) {
    addText(QString::fromLatin1(session::eventKindName(event.kind)),
            QString::fromStdString(event.text));
}

void EventLog::addText(const QString& kind, const QString& text) {
    appendPlainText(QStringLiteral("%1  %2  %3")
                        .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")))
                        .arg(kind, -9)
                        .arg(text));
}

void EventLog::addStepIndexes(int step, double xnRms, double nmRms_deg, qulonglong samples) {
    addText(QStringLiteral("metrics"), tr("step %1: XN_RMS %2, NM_RMS %3° (%4 samples)")
                                           .arg(step)
                                           .arg(xnRms, 0, 'f', 3)
                                           .arg(nmRms_deg, 0, 'f', 2)
                                           .arg(samples));
}

} // namespace zmp::widgets
