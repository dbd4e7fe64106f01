#pragma once

#include <QObject>
#include <QSocketNotifier>

#include <memory>

namespace zmp::app {

/// SIGINT and SIGTERM as a Qt signal on the thread that made this (the self-pipe: the handler
/// only writes the signal's number into a pipe, a QSocketNotifier reads it in the event loop),
/// so that a program asked to end can hold the robot, close its recording and say so. One at a
/// time per process; the previous handlers come back when it is destroyed.
class TerminationSignals : public QObject {
    Q_OBJECT
public:
    explicit TerminationSignals(QObject* parent = nullptr);
    ~TerminationSignals() override;
    TerminationSignals(const TerminationSignals&) = delete;
    TerminationSignals& operator=(const TerminationSignals&) = delete;

    /// Whether the handlers are in place (false: the pipe could not be made, or another
    /// instance has them).
    bool installed() const { return installed_; }

signals:
    /// SIGINT or SIGTERM arrived; `name` is "SIGINT" or "SIGTERM".
    void received(int signalNumber, const QString& name);

private:
    void onReadable();

    bool installed_ = false;
    std::unique_ptr<QSocketNotifier> notifier_;
};

} // namespace zmp::app
