// zmpctl svr train: an epsilon-SVR fitted to a CSV of (e, Δe, correction), or to a teacher's
// (the PD's or the CoM-state PD's) rows of recorded walks, saved as libsvm's model, svm-scale's
// scaling and a sidecar (docs/controller.md).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"
#include "SvrCommand.h"

#include "control/ControlSamples.h"
#include "control/SvrFiles.h"
#include "control/SvrTrainer.h"
#include "control/TextFile.h"
#include "control/TextInput.h"
#include "session/TeacherSamples.h"

#include <cstdio>
#include <limits>

namespace zmp::cli {

namespace {

double positive(const CliParser& parser, const QString& name, double fallback) {
    const double v = parser.number(name, fallback, 0.0, std::numeric_limits<double>::max());
    if (!(v > 0.0)) {
        throw UsageError(QStringLiteral("--%1 must be > 0").arg(name).toStdString());
    }
    return v;
}

// The rows of --input, or of the sessions of --from-session (and the positional arguments after
// it); the outputs are refused first when one of them is an input.
control::ControlSamples trainingRows(const CliParser& parser, const std::filesystem::path& model,
                                     const std::optional<std::filesystem::path>& rowsOut) {
    std::vector<std::filesystem::path> inputs;
    if (parser.isSet(QStringLiteral("input"))) {
        inputs.push_back(localPath(parser.value(QStringLiteral("input"))));
    } else {
        for (const QString& file :
             parser.values(QStringLiteral("from-session")) + parser.positional().mid(1)) {
            inputs.push_back(localPath(file));
        }
    }
    control::refuseTrainingOverInput(model, inputs);
    if (rowsOut) {
        for (const auto& file : inputs) {
            control::refuseOutputOnInput(*rowsOut, {file});
        }
        for (const auto& output :
             {model, control::scalePathFor(model), control::sidecarPathFor(model)}) {
            control::refuseOutputOnInput(*rowsOut, {output});
        }
    }
    if (parser.isSet(QStringLiteral("input"))) {
        return control::loadControlSamples(inputs.front(), control::CsvTargets::Required);
    }
    try {
        return session::teacherSamples(inputs);
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
}

} // namespace

int runSvrTrain(const QStringList& arguments) {
    CliParser parser(QStringLiteral("svr train"),
                     QStringLiteral("Train an epsilon-SVR (libsvm) on a CSV with columns e_m, "
                                    "de_m (or com_e_m, com_de_m: a model of the CoM's error) and "
                                    "correction_rad (or correction_deg). Writes MODEL, "
                                    "MODEL.scale and MODEL.meta."));
    parser.addOption(
        {QStringLiteral("input"), QStringLiteral("The training CSV."), QStringLiteral("FILE.csv")});
    parser.addOption({QStringLiteral("from-session"),
                      QStringLiteral("Train on a teacher's rows of recorded walks (the PD's: "
                                     "e, de; the CoM-state PD's: com_e, com_de): this session "
                                     "and any further FILE arguments."),
                      QStringLiteral("FILE.db")});
    parser.addOption({QStringLiteral("save-rows"),
                      QStringLiteral("Also write the training rows as a CSV (what "
                                     "training.sha256 is the hash of)."),
                      QStringLiteral("FILE.csv")});
    parser.addOption({QStringLiteral("workers"),
                      QStringLiteral("Threads of the cross-validation (default: one a core)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("The model file to write."),
                      QStringLiteral("MODEL")});
    parser.addOption(
        {QStringLiteral("c"), QStringLiteral("Penalty C (default 1)."), QStringLiteral("C")});
    parser.addOption({QStringLiteral("epsilon"),
                      QStringLiteral("Tube half width in rad (default 0.1 x the targets' "
                                     "standard deviation)."),
                      QStringLiteral("E")});
    parser.addOption({QStringLiteral("gamma"),
                      QStringLiteral("Kernel gamma on the scaled features (default 0.5)."),
                      QStringLiteral("G")});
    parser.addOption({QStringLiteral("grid"),
                      QStringLiteral("Choose C, epsilon and gamma by k-fold cross-validation over "
                                     "the default grid.")});
    parser.addOption({QStringLiteral("folds"),
                      QStringLiteral("Folds of the cross-validation (default 5)."),
                      QStringLiteral("K")});
    parser.addOption({QStringLiteral("kernel"),
                      QStringLiteral("rbf (default), linear, polynomial or sigmoid."),
                      QStringLiteral("KERNEL")});
    parser.addOption({QStringLiteral("degree"),
                      QStringLiteral("Polynomial kernel's degree (default 3)."),
                      QStringLiteral("D")});
    parser.addOption({QStringLiteral("coef0"),
                      QStringLiteral("Polynomial and sigmoid kernels' coef0 (default 0)."),
                      QStringLiteral("R")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("The summary as one JSON object.")});
    parser.addOption({QStringLiteral("quiet"), QStringLiteral("No progress on standard error.")});
    parser.addPositional(QStringLiteral("FILE.db..."),
                         QStringLiteral("More sessions, after --from-session."));
    parser.addExclusive({QStringLiteral("input"), QStringLiteral("from-session")});
    if (!parser.parse(arguments, std::numeric_limits<int>::max())) {
        return Ok;
    }
    if (!parser.isSet(QStringLiteral("input")) && !parser.isSet(QStringLiteral("from-session"))) {
        throw UsageError("--input or --from-session is required");
    }
    if (!parser.isSet(QStringLiteral("output"))) {
        throw UsageError("--output is required");
    }
    if (parser.isSet(QStringLiteral("input")) && parser.positional().size() > 1) {
        throw UsageError(QStringLiteral("unexpected argument '%1' (sessions go after "
                                        "--from-session)")
                             .arg(printable(parser.positional().at(1), 80))
                             .toStdString());
    }
    const bool grid = parser.isSet(QStringLiteral("grid"));
    for (const char* given : {"c", "epsilon", "gamma"}) {
        if (grid && parser.isSet(QString::fromLatin1(given))) {
            throw UsageError(QStringLiteral("--grid chooses C, epsilon and gamma: do not give "
                                            "--%1 with it")
                                 .arg(given)
                                 .toStdString());
        }
    }
    if (!grid && parser.isSet(QStringLiteral("folds"))) {
        throw UsageError("--folds needs --grid");
    }

    // Every option checked before the input is read.
    control::TrainerOptions options;
    const QString kernel = parser.choice(QStringLiteral("kernel"), QStringLiteral("rbf"),
                                         {QStringLiteral("rbf"), QStringLiteral("linear"),
                                          QStringLiteral("polynomial"), QStringLiteral("sigmoid")});
    options.kernel.type = *control::kernelTypeFromString(kernel.toStdString());
    options.kernel.degree = static_cast<int>(parser.integer(QStringLiteral("degree"), 3, 0, 100));
    options.kernel.coef0 = parser.number(QStringLiteral("coef0"), 0.0, -1e6, 1e6);
    // svm-train's defaults, but epsilon scaled to the targets (below): its 0.1 assumes targets
    // of order 1.
    options.parameters.c = positive(parser, QStringLiteral("c"), 1.0);
    const double epsilon =
        parser.number(QStringLiteral("epsilon"), -1.0, 0.0, std::numeric_limits<double>::max());
    options.parameters.gamma = positive(parser, QStringLiteral("gamma"), 0.5);
    options.folds = static_cast<int>(parser.integer(QStringLiteral("folds"), 5, 2, 100));
    options.workers = static_cast<int>(parser.integer(QStringLiteral("workers"), 0, 1, 256));

    const std::filesystem::path model = localPath(parser.value(QStringLiteral("output")));
    std::optional<std::filesystem::path> rowsOut;
    if (parser.isSet(QStringLiteral("save-rows"))) {
        rowsOut = localPath(parser.value(QStringLiteral("save-rows")));
    }
    const control::ControlSamples samples = trainingRows(parser, model, rowsOut);
    if (rowsOut) {
        control::writeTextFile(*rowsOut, control::controlSamplesCsv(samples));
    }
    options.parameters.epsilon = epsilon >= 0.0 ? epsilon : 0.1 * control::targetSpread(samples);
    if (grid) {
        options.grid = control::defaultGrid(samples);
    }

    const bool quiet = parser.isSet(QStringLiteral("quiet"));
    const control::TrainingResult result =
        control::trainSvr(samples, options, [quiet](const control::TrainingProgress& p) {
            if (quiet || !p.finished) {
                return;
            }
            const control::HyperParameters& h = p.finished->parameters;
            std::fprintf(stderr,
                         "svr train: %d/%d: C %s, epsilon %s rad, gamma %s: cv mse %s rad^2\n",
                         p.done, p.total, control::formatShortest(h.c).c_str(),
                         control::formatShortest(h.epsilon).c_str(),
                         control::formatShortest(h.gamma).c_str(),
                         control::formatShortest(p.finished->cvMse_rad2).c_str());
        });
    control::saveTraining(result, samples, options, model);

    SvrRecord record{
        {QStringLiteral("model"), QString::fromStdString(model.string())},
        {QStringLiteral("scale"),
         result.scaling ? QString::fromStdString(control::scalePathFor(model).string())
                        : QString()},
        {QStringLiteral("sidecar"),
         QString::fromStdString(control::sidecarPathFor(model).string())},
        {QStringLiteral("rows"), static_cast<double>(samples.features.rows())},
        {QStringLiteral("reads"),
         QString::fromUtf8(std::string(control::featureNames(samples.kind).error) + "," +
                           std::string(control::featureNames(samples.kind).change))},
        {QStringLiteral("support_vectors"), static_cast<double>(result.model.supportVectorCount())},
        {QStringLiteral("c"), result.chosen.c},
        {QStringLiteral("epsilon_rad"), result.chosen.epsilon},
    };
    if (options.kernel.type != control::KernelType::Linear) {
        record.append({QStringLiteral("gamma"), result.chosen.gamma});
    }
    for (const control::GridPoint& p : result.grid) {
        if (p.parameters.c == result.chosen.c && p.parameters.epsilon == result.chosen.epsilon &&
            p.parameters.gamma == result.chosen.gamma) {
            record.append({QStringLiteral("cv_mse_rad2"), p.cvMse_rad2});
        }
    }
    record.append({QStringLiteral("training_rmse_rad"), result.trainingRmse_rad});
    printSvrRecord(record, parser.isSet(QStringLiteral("json")));
    return Ok;
}

} // namespace zmp::cli
