// zmpctl svr: the SVR balance controller's models. `svr train` fits one to a CSV of
// (e, Δe, correction), `svr predict` evaluates one on a CSV, `svr info` describes one.
#include "SvrCommand.h"

#include "Command.h"

#include "control/Errors.h"
#include "control/TextInput.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <cstdio>

namespace zmp::cli {

namespace {

struct Action {
    const char* name;
    const char* summary;
    int (*run)(const QStringList&);
};

constexpr std::array kActions{
    Action{"train", "Train a model on a CSV of features and correction_rad, or on sessions.",
           &runSvrTrain},
    Action{"predict", "One correction per row of a CSV of the model's features.", &runSvrPredict},
    Action{"info", "Kernel, support vectors, scaling and training of a model.", &runSvrInfo},
};

void printUsage(std::FILE* out) {
    std::fprintf(out, "Usage: zmpctl svr <action> [options]\n       zmpctl svr <action> --help\n"
                      "\nActions:\n");
    for (const Action& action : kActions) {
        std::fprintf(out, "  %-10s %s\n", action.name, action.summary);
    }
}

} // namespace

int runSvr(const QStringList& arguments) {
    const QString action = arguments.value(1);
    if (action == QLatin1String("--help") || action == QLatin1String("-h")) {
        printUsage(stdout);
        return Ok;
    }
    if (action.isEmpty() || action.startsWith(QLatin1Char('-'))) {
        printUsage(stderr);
        throw UsageError("an action is needed: train, predict or info");
    }
    for (const Action& a : kActions) {
        if (action == QLatin1String(a.name)) {
            // The core's errors become zmpctl's: bad input exits 2, a file error 5.
            try {
                return a.run(arguments.mid(1));
            } catch (const control::InputError& e) {
                throw UsageError(e.what());
            } catch (const control::FileError& e) {
                throw IoFailure(e.what());
            }
        }
    }
    throw UsageError(QStringLiteral("unknown action '%1' (train, predict or info)")
                         .arg(QString::fromStdString(control::printable(action.toStdString())))
                         .toStdString());
}

void addModelOptions(CliParser& parser) {
    parser.addOption({QStringLiteral("model"), QStringLiteral("The model (libsvm's format)."),
                      QStringLiteral("MODEL")});
    parser.addOption({QStringLiteral("scale"),
                      QStringLiteral("A scaling file (svm-scale -s); default: the one MODEL.meta "
                                     "names, else none."),
                      QStringLiteral("FILE")});
}

control::LoadedSvr loadModelOptions(const CliParser& parser) {
    if (!parser.isSet(QStringLiteral("model"))) {
        throw UsageError("--model is required");
    }
    std::optional<std::filesystem::path> scale;
    if (parser.isSet(QStringLiteral("scale"))) {
        scale = parser.value(QStringLiteral("scale")).toStdString();
    }
    return control::loadSvr(parser.value(QStringLiteral("model")).toStdString(), scale);
}

void printSvrRecord(const SvrRecord& record, bool json) {
    if (json) {
        QJsonObject object;
        for (const auto& [name, value] : record) {
            object.insert(name, value);
        }
        std::printf("%s\n", QJsonDocument(object).toJson(QJsonDocument::Compact).constData());
        return;
    }
    for (const auto& [name, value] : record) {
        const QString text = value.isDouble()
                                 ? QString::fromStdString(control::formatShortest(value.toDouble()))
                                 : value.toVariant().toString();
        // A sidecar's keys and values are the file's: escaped, they cannot drive the terminal.
        std::printf("%-22s %s\n", qPrintable(printable(name)), qPrintable(printable(text)));
    }
}

} // namespace zmp::cli
