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
    static const char* const kinds[] = {"state", "parameter", "link", "operator", "robot"};
    const auto k = static_cast<std::size_t>(event.kind);
    addText(QString::fromLatin1(k < 5 ? kinds[k] : "?"), QString::fromStdString(event.text));
}

void EventLog::addText(const QString& kind, const QString& text) {
    appendPlainText(QStringLiteral("%1  %2  %3")
                        .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz")))
                        .arg(kind, -9)
                        .arg(text));
}

} // namespace zmp::widgets
