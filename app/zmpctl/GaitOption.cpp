#include "GaitOption.h"

#include "gait/HumanGait.h"
#include "gait/RecordedGait.h"
#include "resources/ResourceLocator.h"

namespace zmp::cli {

void addGaitOptions(CliParser& parser) {
    parser.addOption({"gait",
                      "designed (the default: the CoM on the designed path) or human (a human "
                      "cycle's joint angles with their own body motion, as the paper's robot "
                      "walked; docs/gait.md).",
                      "name"});
    parser.addOption({"gait-file",
                      "The gait cycle of this CSV file (docs/gait.md): with --gait designed on "
                      "the designed CoM path, with --gait human as the human gait.",
                      "file.csv"});
}

loop::GaitFile gaitFrom(const CliParser& parser, const robot::RobotDescription& robot,
                        std::span<const double> stepLengths, const QString& defaultGait) {
    const QString name = parser.isSet("gait") ? parser.value("gait") : defaultGait;
    if (name != "designed" && name != "human") {
        throw UsageError("--gait: '" + name.left(40).toStdString() +
                         "' is neither designed nor human");
    }
    const bool human = name == "human";
    QString path;
    if (parser.isSet("gait-file")) {
        path = parser.value("gait-file");
    } else if (human) {
        const auto found =
            resources::ResourceLocator::forThisProgram().find(gait::kHumanCycleResource);
        if (!found) {
            throw IoFailure("--gait human: no " + gait::kHumanCycleResource.string() +
                            " in the resources folders ($ZMP_RESOURCES, the installed "
                            "share/zmp-console, the source tree)");
        }
        path = QString::fromStdString(found->string());
    } else {
        return {};
    }
    const char* option = parser.isSet("gait-file") ? "--gait-file: " : "--gait human: ";
    try {
        loop::GaitFile file = loop::loadGaitFile(path);
        file.human = human;
        for (double b : stepLengths) {
            if (human) {
                gait::HumanGait(robot, file.cycle).scaleFor(b);
            } else {
                gait::RecordedGait(robot, file.cycle).scaleFor(b);
            }
        }
        return file;
    } catch (const gait::GaitFileIoError& e) {
        throw IoFailure(e.what());
    } catch (const std::invalid_argument& e) {
        throw UsageError(option + std::string(e.what()));
    }
}

} // namespace zmp::cli
