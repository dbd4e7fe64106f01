#include "ApplicationSetup.h"
#include "CliOptions.h"
#include "ConnectionDocks.h"
#include "ConsoleOptions.h"
#include "ConsoleSession.h"
#include "DisplayGuard.h"
#include "MainWindow.h"
#include "ReplayWindow.h"
#include "ScriptedWalk.h"
#include "StandardStreams.h"
#include "TerminationSignals.h"

#include "core/Version.h"
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "session/SessionError.h"

#include <QApplication>
#include <QJsonDocument>
#include <QJsonObject>

#include <memory>
#include <optional>

#include <cstdio>

int main(int argc, char** argv) {
    zmp::cli::guardStandardStreams();
    // The command line is read before the QApplication is made: --help, --version and a usage
    // error need no display (the application aborts without one).
    QStringList arguments;
    for (int i = 1; i < argc; ++i) {
        arguments << QString::fromLocal8Bit(argv[i]);
    }
    std::optional<zmp::app::ConsoleOptions> options;
    try {
        options = zmp::app::parseConsoleOptions(arguments);
    } catch (const zmp::cli::UsageError& e) {
        std::fprintf(stderr, "zmp-console: %s\nRun 'zmp-console --help' for the options.\n",
                     e.what());
        return zmp::cli::BadInput;
    } catch (const zmp::cli::IoFailure& e) { // a file named on the line cannot be read
        std::fprintf(stderr, "zmp-console: %s\n", e.what());
        return zmp::cli::IoError;
    }
    if (!options) {
        return zmp::cli::finishStandardOutput("zmp-console", zmp::cli::Ok); // --help
    }
    if (options->showVersion) {
        std::printf("zmp-console %s\n", zmp::kVersion);
        return zmp::cli::finishStandardOutput("zmp-console", zmp::cli::Ok);
    }
    std::optional<zmp::app::DisplayGuard> noDisplay(std::in_place);
    QApplication app(argc, argv);
    noDisplay.reset();
    zmp::app::setUpApplication(); // names (QSettings), icon, colours: once, here

    zmp::robot::RobotDescription robot;
    try {
        robot = options->robotFile.isEmpty()
                    ? zmp::robot::paperRobot()
                    : zmp::robot::loadRobotDescription(options->robotFile.toStdString());
    } catch (const zmp::robot::DescriptionFileError& e) {
        std::fprintf(stderr, "zmp-console: %s\n", e.what());
        return 5;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "zmp-console: --robot: %s\n", e.what());
        return 2;
    }
    if (!options->replayPath.isEmpty()) {
        // Replay: a recording in a window of its own; no link, no robot, nothing recorded.
        std::unique_ptr<zmp::app::ReplayWindow> replay;
        try {
            replay = std::make_unique<zmp::app::ReplayWindow>(options->replayPath, robot);
        } catch (const zmp::session::SessionError& e) {
            std::fprintf(stderr, "zmp-console: --replay: %s\n", e.what());
            return e.kind() == zmp::session::SessionError::Kind::Io ? zmp::cli::IoError
                                                                    : zmp::cli::BadInput;
        }
        replay->show();
        return QApplication::exec();
    }
    // The gait file, read and checked against the default step length before anything is
    // recorded or connects: malformed or unwalkable is a usage error, unreadable an I/O one.
    zmp::loop::GaitFile gaitFile;
    if (!options->gaitFile.isEmpty()) {
        try {
            gaitFile = zmp::app::ConsoleSession::readGaitFile(
                options->gaitFile, robot,
                zmp::loop::ParameterSet::defaults(zmp::loop::makeBalanceParameterModel())
                    .value(zmp::loop::param::kStepLength));
        } catch (const zmp::gait::GaitFileIoError& e) {
            std::fprintf(stderr, "zmp-console: %s\n", e.what());
            return 5;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "zmp-console: --gait-file: %s\n", e.what());
            return 2;
        }
    }
    zmp::app::takeRememberedTarget(*options); // the last connection, unless the line names one
    zmp::app::ConsoleSession session(robot, *options);
    if (!options->recordPath.isEmpty() && session.recordingPath().isEmpty()) {
        std::fprintf(stderr, "zmp-console: --record: cannot record into %s\n",
                     qPrintable(options->recordPath));
        return 5;
    }
    if (gaitFile.cycle) {
        session.useGait(gaitFile); // queued before the connection: walked from the first step
    }
    auto window = std::make_unique<zmp::app::MainWindow>(session);
    std::unique_ptr<zmp::app::ScriptedWalk> scripted;
    if (options->walkSteps > 0) {
        scripted = std::make_unique<zmp::app::ScriptedWalk>(session, options->walkSteps,
                                                            options->exitAfterWalk);
    }
    window->show();
    if (options->connectAtStart && !scripted) {
        session.connectLink(); // a scripted walk connects itself
    }
    // SIGTERM / SIGINT: the robot holds, the recording is closed, the status says interrupted.
    zmp::app::TerminationSignals terminate;
    QObject::connect(
        &terminate, &zmp::app::TerminationSignals::received, &session,
        [&](int, const QString& name) {
            const QString why = QStringLiteral("interrupted: %1").arg(name);
            if (auto* run = session.walkInProgress()) {
                // --walk's or the button's: quits once the robot holds, with the
                // outcome's status (interrupted, or what ended it first).
                QObject::connect(run, &zmp::loop::WalkRun::finished, &app,
                                 [run] { QApplication::exit(run->result().status()); });
                run->interrupt(name);
                return;
            }
            session.letGo(zmp::loop::WalkOutcome::Interrupted, why);
            QApplication::exit(zmp::loop::exitCode(zmp::loop::WalkOutcome::Interrupted));
        });
    const int status = QApplication::exec();
    if (!options->exitAfterWalk) {
        return status;
    }
    // The recording is closed (every sample written) before the summary says so; the window,
    // which watches the loop, goes first.
    window.reset();
    QString recordError = session.recordingError(); // the default recording could not start
    const bool recorded = !session.recordingPath().isEmpty();
    const bool recordOk = session.finish(&recordError) && recordError.isEmpty();
    const QJsonObject summary = scripted->report().toJson(QJsonObject{
        {"recording", session.recordingPath()},
        {"recording_error", recordError.isEmpty() ? QJsonValue() : QJsonValue(recordError)},
        {"loop_scheduling", QString::fromStdString(session.scheduling())},
        {"recorded", recorded || options->record ? QJsonValue(recordOk) : QJsonValue()},
        {"gait",
         gaitFile.cycle ? QString::fromStdString(gaitFile.path) : QStringLiteral("designed")},
    });
    std::printf("%s\n", QJsonDocument(summary).toJson(QJsonDocument::Compact).constData());
    if (options->record && !recordOk) {
        std::fprintf(stderr, "zmp-console: %s: %s\n",
                     recorded ? "recording failed" : "not recorded", qPrintable(recordError));
        return 5;
    }
    return status;
}
