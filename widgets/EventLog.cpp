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

void EventLog::showRecordedTimes(std::function<double(std::int64_t)> recorded_s) {
    recorded_s_ = std::move(recorded_s);
}

void EventLog::addEvent(const session::SessionEvent& event) {
    const QString stamp = recorded_s_
                              ? QStringLiteral("%1 s").arg(recorded_s_(event.time_ns), 10, 'f', 3)
                              : QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz"));
    addLine(stamp, QString::fromLatin1(session::eventKindName(event.kind)),
            QString::fromStdString(event.text));
}

void EventLog::addText(const QString& kind, const QString& text) {
    addLine(recorded_s_ ? blankStamp()
                        : QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")),
            kind, text);
}

QString EventLog::blankStamp() const {
    return QString(12, QLatin1Char(' ')); // as wide as "HH:mm:ss.zzz" and "%10.3f s"
}

void EventLog::addLine(const QString& stamp, const QString& kind, const QString& text) {
    appendPlainText(QStringLiteral("%1  %2  %3").arg(stamp).arg(kind, -9).arg(text));
}

void EventLog::addStepIndexes(int step, double xnRms, double nmRms_deg, qulonglong samples) {
    addText(QStringLiteral("metrics"), tr("step %1: XN_RMS %2, NM_RMS %3° (%4 samples)")
                                           .arg(step)
                                           .arg(xnRms, 0, 'f', 3)
                                           .arg(nmRms_deg, 0, 'f', 2)
                                           .arg(samples));
}

} // namespace zmp::widgets
