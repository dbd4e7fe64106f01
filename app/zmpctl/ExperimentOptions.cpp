#include "ExperimentOptions.h"

#include "GaitOption.h"
#include "TerminationSignals.h"
#include "WalkOptions.h"

#include "experiment/ExperimentError.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ExperimentFiles.h"

#include <QJsonDocument>

#include <cstdio>

namespace zmp::cli {

namespace {

void addExperimentOptions(CliParser& parser) {
    parser.addOption({"seeds",
                      "Walks per configuration, with the simulator's seeds 1..N "
                      "(default 1).",
                      "n"});
    parser.addOption({"steps", "Steps per walk (default 4, as the paper's).", "n"});
    parser.addOption({"workers",
                      "Walks at once, each on its own threads (default: the processor's "
                      "cores). The results do not depend on it.",
                      "n"});
    parser.addOption({"json", "The table as one JSON object."});
    parser.addOption({"output",
                      "Record every walk as a session in this folder (made if missing; an "
                      "existing session file is never written over). Default: a temporary "
                      "folder, removed at the end.",
                      "dir"});
    addGaitOptions(parser);
    parser.addOption({"model",
                      "SVR model (libsvm format) for the SVR walks (default: "
                      "resources/control/default-svr.model).",
                      "file"});
    parser.addOption({"scaling", "svm-scale -s file of the model's features.", "file"});
}

experiment::ExperimentSetup setupFrom(const CliParser& parser, const ExperimentCommand& command) {
    experiment::ExperimentSetup setup;
    setup.name = command.name.toStdString();
    setup.robot = robot::paperRobot();
    setup.seeds.clear();
    using namespace experiment;
    const auto limit = [&parser](const NumberLimit& l, long long fallback) {
        return parser.integer(QString::fromLatin1(l.option), fallback,
                              static_cast<long long>(l.min), static_cast<long long>(l.max));
    };
    const auto seeds = limit(kSeedsLimit, static_cast<long long>(kSeedsLimit.fallback));
    for (long long s = 1; s <= seeds; ++s) {
        setup.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    setup.steps =
        static_cast<int>(limit(kStepsLimit, static_cast<long long>(kStepsLimit.fallback)));
    setup.workers = static_cast<int>(limit(kWorkersLimit, workersDefault()));
    // The designed gait by default: the human one (the paper's robot's) falls at 0.12 m / 2.9 s
    // on the simulated robot with every controller (docs/results.md).
    setup.gait = gaitFrom(parser, setup.robot, command.stepLengths(parser));
    if (command.needsSvr(parser)) {
        setup.svr = svrFrom(parser);
    }
    if (parser.isSet("output")) {
        setup.folder = parser.value("output").toStdString();
        if (setup.folder.empty()) {
            throw UsageError("--output: an empty folder name");
        }
    }
    return setup;
}

} // namespace

double numberOf(const CliParser& parser, const experiment::NumberLimit& l) {
    return parser.number(QString::fromLatin1(l.option), l.fallback, l.min, l.max);
}

QString controllerFrom(const CliParser& parser) {
    return parser.choice("controller", experiment::kControllerNames.front(),
                         experiment::kControllerNames);
}

int runExperimentCommand(const QStringList& arguments, const ExperimentCommand& command) {
    CliParser parser(QStringLiteral("experiment ") + command.name, command.description);
    addExperimentOptions(parser);
    command.addOptions(parser);
    if (!parser.parse(renameConstantH(arguments.mid(1)))) { // sweep's --h
        return Ok;
    }
    try {
        const auto run = command.prepare(parser);
        experiment::Experiment experiment(setupFrom(parser, command));
        app::TerminationSignals terminate;
        QObject::connect(
            &terminate, &app::TerminationSignals::received, &experiment.cancel(),
            [&experiment](int, const QString& name) { experiment.cancel().request(name); });
        const std::string prefix = "zmpctl experiment " + command.name.toStdString() + ": ";
        experiment.onProgress([&prefix](const experiment::WalkProgress& p) {
            std::fprintf(stderr, "%s%s\n", prefix.c_str(), experiment::progressText(p).c_str());
            std::fflush(stderr);
        });
        ExperimentOutput out = run(experiment);
        if (experiment.keepsSessions()) {
            widgets::writeExperimentFiles(out, QString::fromStdString(experiment.folder()));
        }
        if (parser.isSet("json")) {
            std::printf("%s\n", QJsonDocument(experiment.withHeader(out.json))
                                    .toJson(QJsonDocument::Compact)
                                    .constData());
        } else {
            std::printf("%s", qPrintable(out.table.render()));
            if (experiment.keepsSessions()) {
                std::printf("sessions in %s\n", experiment.folder().c_str());
            }
            if (experiment.interrupted()) {
                std::printf("interrupted: the walks above are those that ended\n");
            }
        }
        std::fflush(stdout);
        if (!out.fileError.empty()) {
            std::fprintf(stderr, "zmpctl experiment %s: %s\n", qPrintable(command.name),
                         out.fileError.c_str());
            return experiment.status() != 0 ? experiment.status() : IoError;
        }
        return experiment.status();
    } catch (const experiment::ExperimentUsageError& e) {
        throw UsageError(e.what());
    } catch (const experiment::ExperimentIoError& e) {
        throw IoFailure(e.what());
    }
}

} // namespace zmp::cli
