// zmpctl svr predict: the controller's correction for each row of a CSV of the model's features
// ((e, Δe), or the CoM's error and its change), exactly as the balance loop computes it
// (scaling, model), at full precision.
#include "CliOptions.h"
#include "Command.h"
#include "SvrCommand.h"

#include "control/ControlSamples.h"
#include "control/Errors.h"
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "control/TextInput.h"

#include <cstdio>
#include <iostream>

namespace zmp::cli {

int runSvrPredict(const QStringList& arguments) {
    CliParser parser(QStringLiteral("svr predict"),
                     QStringLiteral("One correction per row of a CSV with the model's feature "
                                    "columns, e_m and de_m (or com_e_m and com_de_m for a model "
                                    "of the CoM's error; standard input without --input). Prints "
                                    "CSV: the two features, correction_rad."));
    addModelOptions(parser);
    parser.addOption({QStringLiteral("input"), QStringLiteral("The CSV (default: standard input)."),
                      QStringLiteral("FILE.csv")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    control::LoadedSvr loaded = loadModelOptions(parser);
    const std::string modelPath = loaded.modelPath.string();
    control::SvrController controller(std::move(loaded.model), std::move(loaded.scaling),
                                      loaded.features);

    const std::string source = parser.isSet(QStringLiteral("input"))
                                   ? parser.value(QStringLiteral("input")).toStdString()
                                   : std::string("<stdin>");
    const control::ControlSamples samples =
        parser.isSet(QStringLiteral("input"))
            ? control::loadControlSamples(source, control::CsvTargets::Ignored)
            : control::readControlSamples(std::cin, source, control::CsvTargets::Ignored);
    const control::SvrFeatureNames names = control::featureNames(controller.features());
    if (samples.kind != controller.features()) {
        const control::SvrFeatureNames given = control::featureNames(samples.kind);
        throw control::InputError(source + ": the rows give " + std::string(given.error) + ", " +
                                  std::string(given.change) + "; the model " + modelPath +
                                  " reads " + std::string(names.error) + ", " +
                                  std::string(names.change));
    }

    std::string out =
        std::string(names.error) + "," + std::string(names.change) + ",correction_rad\n";
    for (Eigen::Index i = 0; i < samples.features.rows(); ++i) {
        const double e = samples.features(i, 0);
        const double de = samples.features(i, 1);
        // The period does not enter an SVR: the change is already per period.
        const double c = controller.correctionOf({e, de});
        out += control::formatShortest(e) + "," + control::formatShortest(de) + "," +
               control::formatShortest(c) + "\n";
    }
    if (std::fputs(out.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
        throw IoFailure("cannot write to standard output");
    }
    return Ok;
}

} // namespace zmp::cli
