#include "loop/ParameterPreset.h"

#include <QFile>
#include <QSaveFile>

namespace zmp::loop::preset {
namespace {

[[noreturn]] void fail(const QString& path, const std::string& why) {
    throw PresetError(path.toStdString() + ": " + why);
}

} // namespace

void save(const QString& path, const ParameterSet& set) {
    QSaveFile file(path); // replaced whole on commit(), or not at all
    if (!file.open(QIODevice::WriteOnly)) {
        fail(path, file.errorString().toStdString());
    }
    const QByteArray bytes = QByteArray::fromStdString(set.toJson() + "\n");
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        fail(path, file.errorString().toStdString());
    }
}

std::vector<double> load(const QString& path, const ParameterModel& model) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        fail(path, file.errorString().toStdString());
    }
    const QByteArray bytes = file.read(kMaxBytes + 1);
    if (file.error() != QFileDevice::NoError) {
        fail(path, file.errorString().toStdString());
    }
    if (bytes.size() > kMaxBytes) {
        fail(path, "larger than " + std::to_string(kMaxBytes) + " bytes: not a parameter preset");
    }
    try {
        return parametersFromJson(model, std::string_view(bytes.constData(), bytes.size()));
    } catch (const ParameterError& e) {
        fail(path, e.what());
    }
}

} // namespace zmp::loop::preset
