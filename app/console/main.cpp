#include "ConsoleOptions.h"
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "core/Version.h"
#include "robot/DescriptionLoader.h"

#include <QApplication>

#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("zmp-console"));
    QApplication::setApplicationDisplayName(QString::fromUtf8(zmp::kApplicationName));
    QApplication::setApplicationVersion(QString::fromUtf8(zmp::kVersion));
    QApplication::setOrganizationName(QString::fromUtf8(zmp::kOrganisation));

    QString error;
    QString help;
    const auto options = zmp::app::parseConsoleOptions(QApplication::arguments(), &error, &help);
    if (!options) {
        std::fprintf(stderr, "zmp-console: %s\nRun 'zmp-console --help' for the options.\n",
                     qPrintable(error));
        return 2;
    }
    if (options->showHelp) {
        std::fputs(qPrintable(help), stdout);
        return 0;
    }
    if (options->showVersion) {
        std::printf("zmp-console %s\n", zmp::kVersion);
        return 0;
    }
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
    zmp::app::ConsoleSession session(robot, *options);
    zmp::app::MainWindow window(session);
    window.show();
    if (options->connectAtStart) {
        session.connectLink();
    }
    return QApplication::exec();
}
