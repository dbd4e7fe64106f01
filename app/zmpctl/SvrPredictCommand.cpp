// zmpctl svr predict: the controller's correction for each row of a CSV of (e, Δe), exactly as
// the balance loop computes it (scaling, model), at full precision.
#include "CliOptions.h"
#include "Command.h"
#include "SvrCommand.h"

#include "control/ControlSamples.h"
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "control/TextInput.h"

#include <cstdio>
#include <iostream>

namespace zmp::cli {

int runSvrPredict(const QStringList& arguments) {
    CliParser parser(QStringLiteral("svr predict"),
                     QStringLiteral("One correction per row of a CSV with columns e_m and de_m "
                                    "(standard input without --input). Prints CSV: e_m, de_m, "
                                    "correction_rad."));
    addModelOptions(parser);
    parser.addOption({QStringLiteral("input"), QStringLiteral("The CSV (default: standard input)."),
                      QStringLiteral("FILE.csv")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    control::LoadedSvr loaded = loadModelOptions(parser);
    control::SvrController controller(std::move(loaded.model), std::move(loaded.scaling));

    const control::ControlSamples samples =
        parser.isSet(QStringLiteral("input"))
            ? control::loadControlSamples(parser.value(QStringLiteral("input")).toStdString(),
                                          control::CsvTargets::Ignored)
            : control::readControlSamples(std::cin, "<stdin>", control::CsvTargets::Ignored);

    std::string out = "e_m,de_m,correction_rad\n";
    for (Eigen::Index i = 0; i < samples.features.rows(); ++i) {
        const double e = samples.features(i, 0);
        const double de = samples.features(i, 1);
        // The period does not enter an SVR: Δe is already per period.
        const double c = controller.correction({e, de, 0.0});
        out += control::formatShortest(e) + "," + control::formatShortest(de) + "," +
               control::formatShortest(c) + "\n";
    }
    if (std::fputs(out.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
        throw IoFailure("cannot write to standard output");
    }
    return Ok;
}

} // namespace zmp::cli
