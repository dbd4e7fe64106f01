// zmpctl: the console's core from the command line, for scripts and for tests.
#include "Command.h"
#include "StandardStreams.h"

#include "core/Version.h"

#include <QApplication>
#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>

namespace {

void printUsage(std::FILE* out) {
    // The "or:" lines are the GNU form that help2man reads as the man page's SYNOPSIS.
    std::fprintf(out, "Usage: zmpctl <command> [options]\n  or:  zmpctl --version | --help\n"
                      "  or:  zmpctl <command> --help\n\nCommands:\n");
    for (const auto& command : zmp::cli::commands()) {
        std::fprintf(out, "  %-12s %s\n", command.name, command.summary);
    }
    std::fprintf(out, "\nExit codes: 0 done, 1 internal failure, 2 usage or bad input, "
                      "3 the robot fell, 4 link lost, 5 file error.\n");
}

// The program, its standard output checked by main() once it is done.
int run(int argc, char** argv) {
    // zmpctl experiment draws its figures and heat maps with Qwt, whose plots are widgets: a
    // QApplication there, offscreen unless the caller chose a platform (no display is needed).
    std::unique_ptr<QCoreApplication> app;
    if (argc > 1 && std::strcmp(argv[1], "experiment") == 0) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        app = std::make_unique<QApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    zmp::cli::useLocaleFreeNumbers();
    QCoreApplication::setApplicationName(QStringLiteral("zmpctl"));
    QCoreApplication::setApplicationVersion(QString::fromUtf8(zmp::kVersion));
    QCoreApplication::setOrganizationName(QString::fromUtf8(zmp::kOrganisation));

    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.isEmpty()) {
        printUsage(stderr);
        return zmp::cli::BadInput;
    }
    const QString first = arguments.first();
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        std::printf("zmpctl %s\n", zmp::kVersion);
        return zmp::cli::Ok;
    }
    if (first == QLatin1String("--help") || first == QLatin1String("-h") ||
        first == QLatin1String("help")) {
        printUsage(stdout);
        return zmp::cli::Ok;
    }
    for (const auto& command : zmp::cli::commands()) {
        if (first == QLatin1String(command.name)) {
            try {
                return command.run(arguments);
            } catch (const zmp::cli::UsageError& e) {
                std::fprintf(stderr, "zmpctl %s: %s\n", command.name, e.what());
                return zmp::cli::BadInput;
            } catch (const zmp::cli::IoFailure& e) {
                std::fprintf(stderr, "zmpctl %s: %s\n", command.name, e.what());
                return zmp::cli::IoError;
            } catch (const std::exception& e) {
                std::fprintf(stderr, "zmpctl %s: internal error: %s\n", command.name, e.what());
                return zmp::cli::Failure;
            }
        }
    }
    std::fprintf(stderr, "zmpctl: unknown command '%s'. Run 'zmpctl --help' for the commands.\n",
                 qPrintable(zmp::cli::printable(first, 40)));
    return zmp::cli::BadInput;
}

} // namespace

int main(int argc, char** argv) {
    zmp::cli::guardStandardStreams();
    return zmp::cli::finishStandardOutput("zmpctl", run(argc, argv));
}
