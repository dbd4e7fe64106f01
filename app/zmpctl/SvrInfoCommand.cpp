// zmpctl svr info: what a model is (kernel, support vectors), how its features are scaled and,
// from its sidecar, what it was trained on and with which hyperparameters.
#include "CliOptions.h"
#include "Command.h"
#include "SvrCommand.h"

#include "control/SvrFiles.h"

#include <QJsonObject>

namespace zmp::cli {

int runSvrInfo(const QStringList& arguments) {
    CliParser parser(QStringLiteral("svr info"),
                     QStringLiteral("Kernel, support vectors, scaling and training of a model."));
    addModelOptions(parser);
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    const control::LoadedSvr loaded = loadModelOptions(parser);
    const control::SvrModel& m = loaded.model;
    const control::Kernel& k = m.kernel();

    SvrRecord record{
        {QStringLiteral("model"), QString::fromStdString(loaded.modelPath.string())},
        {QStringLiteral("svm_type"), QString::fromUtf8(control::toString(m.svmType()).data())},
        {QStringLiteral("kernel"), QString::fromUtf8(control::toString(k.type).data())},
    };
    if (k.type == control::KernelType::Polynomial) {
        record.append({QStringLiteral("degree"), k.degree});
    }
    if (k.type != control::KernelType::Linear) {
        record.append({QStringLiteral("gamma"), k.gamma});
    }
    if (k.type == control::KernelType::Polynomial || k.type == control::KernelType::Sigmoid) {
        record.append({QStringLiteral("coef0"), k.coef0});
    }
    record.append({QStringLiteral("support_vectors"), static_cast<double>(m.supportVectorCount())});
    record.append({QStringLiteral("features"), static_cast<double>(m.dimension())});
    const control::SvrFeatureNames reads = control::featureNames(loaded.features);
    record.append({QStringLiteral("reads"),
                   QString::fromUtf8(std::string(reads.error) + "," + std::string(reads.change))});
    record.append({QStringLiteral("rho"), m.rho()});
    record.append({QStringLiteral("scale"), QString::fromStdString(loaded.scalePath.string())});
    if (loaded.scaling) {
        record.append({QStringLiteral("scale.lower"), loaded.scaling->lower()});
        record.append({QStringLiteral("scale.upper"), loaded.scaling->upper()});
        for (const auto& r : loaded.scaling->ranges()) {
            record.append({QStringLiteral("scale.feature%1.min").arg(r.index), r.min});
            record.append({QStringLiteral("scale.feature%1.max").arg(r.index), r.max});
        }
        record.append({QStringLiteral("scale.target"), loaded.scaling->target().has_value()});
    }
    record.append({QStringLiteral("sidecar"), QString::fromStdString(loaded.sidecarPath.string())});
    if (loaded.sidecar) {
        for (const auto& [key, value] : loaded.sidecar->entries()) {
            record.append({QStringLiteral("sidecar.") + QString::fromStdString(key),
                           QString::fromStdString(value)});
        }
    }
    printSvrRecord(record, parser.isSet(QStringLiteral("json")));
    return Ok;
}

} // namespace zmp::cli
