#pragma once

#include <QObject>
#include <QString>

#include <atomic>

namespace zmp::experiment {

/// Asks an experiment to stop (Ctrl-C in zmpctl, Cancel in the console): no further walk starts
/// and the walks under way are interrupted as zmpctl walk's are (the robot holds, the session is
/// closed, the outcome is Interrupted). Thread-safe: request() from any thread; the walks hear
/// requested() on their own threads.
class CancelToken : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    void request(const QString& why);
    bool isRequested() const { return requested_.load(); }

signals:
    void requested(const QString& why);

private:
    std::atomic<bool> requested_{false};
};

} // namespace zmp::experiment
