#include "ConsoleSession.h"

#include "DefaultSvr.h"

#include "control/SvrFiles.h"
#include "core/Version.h"
#include "gait/RecordedGait.h"
#include "loop/BalanceParameters.h"

#include <QDateTime>
#include <QDir>
#include <QStandardPaths>

namespace zmp::app {

ConsoleSession::ConsoleSession(const robot::RobotDescription& robot, const ConsoleOptions& options,
                               QObject* parent)
    : QObject(parent)
    , robot_(robot)
    , options_(options)
    , exchange_(std::make_shared<loop::ParameterExchange>(
          loop::ParameterSet::defaults(loop::makeBalanceParameterModel()))) {
    if (options_.record) {
        startRecording();
    }
    thread_ = std::make_unique<loop::LoopThread>(robot_, exchange_, options_.loopPriority);
    scheduling_ = thread_->scheduling().description;
    installTransport();
    loop::LoopSink* sink = sink_.get();
    thread_->invokeAndWait([sink](loop::BalanceLoop& l) { l.setSink(sink); });
    if (const auto model = defaultSvrModelPath()) {
        try {
            useSvr(std::make_shared<const control::LoadedSvr>(control::loadSvr(*model)));
        } catch (const std::exception& e) {
            qWarning("zmp-console: the default SVR model was refused: %s", e.what());
        }
    }
    connect(thread_->loop(), &loop::BalanceLoop::connectionChanged, this,
            [this](const link::ConnectionState& s) {
                const bool up = s.phase == link::ConnectionState::Phase::Connected;
                if (up != connected_) {
                    connected_ = up;
                    emit disturbanceAvailabilityChanged(disturbanceUnavailable());
                }
            });
    connect(this, &ConsoleSession::targetChanged, this,
            [this] { emit disturbanceAvailabilityChanged(disturbanceUnavailable()); });
    connect(&drainTimer_, &QTimer::timeout, this, &ConsoleSession::drain);
    drainTimer_.start(20);
}

void ConsoleSession::installTransport() {
    const ConnectionTarget target = options_.target;
    const robot::RobotDescription description = robot_;
    link::LinkSettings linkSettings;
    linkSettings.watchdogTimeout = std::chrono::milliseconds(options_.watchdogMs); // 0: periods
    linkSettings.key = target.key; // the same key for every target chosen in the window
    thread_->setTransport(
        [target, description, inbox = disturbances_] {
            return makeTransport(target, description, inbox);
        },
        linkSettings);
}

void ConsoleSession::connectTo(const ConnectionTarget& target) {
    if (!thread_) {
        return; // finished
    }
    bool closing = false;
    thread_->invokeAndWait([&closing](loop::BalanceLoop& l) {
        if (l.state() != session::LoopState::Disconnected) {
            l.disconnectLink(); // the robot holds before the link closes, as by the button
            closing = l.state() != session::LoopState::Disconnected;
        }
    });
    QObject::disconnect(switchAfterClose_);
    if (closing) {
        // A commanded robot: the link closes only once it reports its hold (or the loop's own
        // bound passes); the new target's transport goes in after that, never under it.
        switchAfterClose_ =
            connect(loop(), &loop::BalanceLoop::stateChanged, this,
                    [this, target](session::LoopState, session::LoopState to, const QString&) {
                        if (to == session::LoopState::Disconnected) {
                            QObject::disconnect(switchAfterClose_);
                            switchTo(target);
                        }
                    });
        return;
    }
    switchTo(target);
}

void ConsoleSession::switchTo(const ConnectionTarget& target) {
    ConnectionTarget next = target;
    next.realTime = options_.target.realTime; // the simulator's pacing, seed and script stay
    next.seed = options_.target.seed;         // the command line's
    next.disturbances = options_.target.disturbances;
    options_.target = next;
    installTransport();
    emit targetChanged(options_.target);
    connectLink();
}

QString ConsoleSession::disturbanceUnavailable() const {
    if (options_.target.kind != ConnectionTarget::Kind::Simulator) {
        return tr("disturbances are for the built-in simulated robot; %1 is a real robot or one "
                  "outside this program")
            .arg(options_.target.describe());
    }
    return connected_ ? QString() : tr("the simulated robot is not connected: connect first");
}

void ConsoleSession::disturb(const sim::Disturbance& disturbance) {
    if (const QString why = disturbanceUnavailable(); !why.isEmpty()) {
        emit disturbanceRefused(why);
        return;
    }
    if (!disturbances_->post(disturbance)) {
        emit disturbanceRefused(tr("%1 disturbances are waiting already: the simulated robot "
                                   "is not running its periods")
                                    .arg(sim::DisturbanceInbox::kCapacity));
    }
}

ConsoleSession::~ConsoleSession() {
    finish();
}

bool ConsoleSession::finish(QString* error) {
    drainTimer_.stop();
    if (thread_) {
        drain(); // what the loop left in the ring still reaches the history and the walk
    }
    thread_
        .reset(); // the loop stops (its last events recorded) and joins before the recorder closes
    // How it ended and the gait walked last, as zmpctl walk's recordings say (the browser's
    // Ended and Gait columns); gaitWalked_ is safe to read now that the loop's thread is joined.
    const bool ok = recorder_.close(loop::WalkRecording::ending(run_.get()), gaitWalked_);
    if (!ok && error) {
        *error = QString::fromStdString(recorder_.errorString());
    }
    return ok;
}

std::pair<link::LinkStatistics, quint64> ConsoleSession::linkStatistics() const {
    std::pair<link::LinkStatistics, quint64> result;
    if (thread_) {
        thread_->invokeAndWait([&result](loop::BalanceLoop& l) {
            if (l.link())
                result.first = l.link()->statistics();
            result.second = l.ring().dropped();
        });
    }
    return result;
}

QString ConsoleSession::gaitDescription() const {
    std::string description;
    thread_->invokeAndWait(
        [&description](loop::BalanceLoop& l) { description = l.gaitDescription(); });
    return QString::fromStdString(description);
}

loop::GaitFile ConsoleSession::readGaitFile(const QString& path,
                                            const robot::RobotDescription& robot,
                                            double stepLength) {
    loop::GaitFile file = loop::loadGaitFile(path);
    // As zmpctl walk does: a file that cannot make the step is refused before the loop sees it,
    // so that the refusal names the file.
    gait::RecordedGait(robot, file.cycle).scaleFor(stepLength);
    return file;
}

void ConsoleSession::chooseGait(const QString& path) {
    loop::GaitFile file; // no cycle: the designed gait
    if (!path.isEmpty()) {
        try {
            file = readGaitFile(path, robot_, exchange_->latest()->value(loop::param::kStepLength));
        } catch (const std::exception& e) {
            emit gaitFileRefused(path, QString::fromUtf8(e.what()));
            return;
        }
    }
    useGait(file);
}

void ConsoleSession::useGait(const loop::GaitFile& file) {
    thread_->invoke([this, file](loop::BalanceLoop& l) {
        if (l.setGait(file)) {
            gaitWalked_ = loop::WalkRecording::gaitName(file); // the loop's thread's, see finish()
        }
    });
}

QString ConsoleSession::dataFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/sessions");
}

void ConsoleSession::startRecording() {
    // Every session is recorded (the brief): one file per console run, in the data folder.
    const QString folder = dataFolder();
    if (options_.recordPath.isEmpty() && !QDir().mkpath(folder)) {
        recordingError_ = tr("the data folder %1 cannot be made").arg(folder);
        qWarning("zmp-console: not recording: %s", qPrintable(recordingError_));
        return;
    }
    recordingPath_ = !options_.recordPath.isEmpty()
                         ? options_.recordPath
                         : folder + QStringLiteral("/session-%1.db")
                                        .arg(QDateTime::currentDateTimeUtc().toString(
                                            QStringLiteral("yyyyMMdd-HHmmss-zzz")));
    const session::SessionMetadata metadata = loop::WalkRecording::metadata(
        robot_, *exchange_->latest(), options_.target.describe().toStdString(), {});
    try {
        recorder_.open(recordingPath_.toStdString(), metadata);
        sink_ = std::make_unique<loop::RecorderSink>(recorder_);
    } catch (const std::exception& e) {
        // The recorder's message names the file already (one path, not two).
        recordingError_ = QString::fromUtf8(e.what());
        qWarning("zmp-console: not recording: %s", qPrintable(recordingError_));
        recordingPath_.clear();
    }
}

void ConsoleSession::drain() {
    if (!thread_) {
        return; // finished: the loop is gone
    }
    // The last run too: its final drain (WalkRun::finish) comes after it is marked finished;
    // it counts only the samples taken while walking, and the next run replaces it.
    loop::WalkRun* run = run_.get();
    thread_->loop()->ring().drain([this, run](const session::LoopSample& s) {
        history_.append(s);
        if (run)
            run->addSample(s); // the walk's latency
    });
}

std::shared_ptr<loop::WalkRun> ConsoleSession::startWalk(const loop::WalkRunSettings& settings) {
    if (!thread_ || walkInProgress()) {
        emit walkRefused(thread_ ? tr("a walk is in progress already")
                                 : tr("the session has finished"));
        return nullptr;
    }
    // The ring has one consumer, the history: the run takes its samples from drain().
    run_ = std::make_shared<loop::WalkRun>(*thread_, settings, [this] { drain(); });
    loop::WalkRun* run = run_.get();
    connect(run, &loop::WalkRun::finished, this, [this, run] { emit walkFinished(run->result()); });
    emit walkStarted(settings.steps);
    run->start();
    return run_;
}

void ConsoleSession::letGo(loop::WalkOutcome outcome, const QString& why) {
    thread_->invokeAndWait([outcome, why](loop::BalanceLoop& l) { l.abandonWalk(outcome, why); });
}

void ConsoleSession::connectLink() {
    thread_->invoke([](loop::BalanceLoop& l) { l.connectLink(); });
}
void ConsoleSession::disconnectLink() {
    thread_->invoke([](loop::BalanceLoop& l) { l.disconnectLink(); });
}
void ConsoleSession::stand() {
    thread_->invoke([](loop::BalanceLoop& l) { l.stand(); });
}
void ConsoleSession::walk(int steps) {
    loop::WalkRunSettings settings;
    settings.steps = steps; // the robot stands already (the button needs it), no time limit
    startWalk(settings);
}
void ConsoleSession::stop() {
    thread_->invoke([](loop::BalanceLoop& l) { l.stop(); });
}
void ConsoleSession::emergencyStop() {
    // Never waits on the loop's thread, and overtakes what is queued to it.
    if (thread_) {
        thread_->loop()->requestEmergencyStop();
    }
}
void ConsoleSession::resume() {
    thread_->invoke([](loop::BalanceLoop& l) { l.resume(); });
}

void ConsoleSession::useSvr(std::shared_ptr<const control::LoadedSvr> files) {
    // The "svr" controller choice uses it from the loop's next period on.
    std::shared_ptr<control::SvrController> svr;
    if (files) {
        svr =
            std::make_shared<control::SvrController>(files->model, files->scaling, files->features);
    }
    svrFiles_ = std::move(files);
    thread_->invoke([svr](loop::BalanceLoop& l) { l.setSvr(svr); });
}

void ConsoleSession::publish(loop::ParameterSetPtr set) {
    if (set) {
        exchange_->publish(*set);
    }
}

} // namespace zmp::app
