#include "loop/GaitFile.h"

#include <QCryptographicHash>
#include <QFile>

namespace zmp::loop {

std::string GaitFile::label() const {
    return path + " (sha256 " + sha256 + ")";
}

GaitFile loadGaitFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw gait::GaitFileIoError(path.toStdString() + ": cannot open the gait file: " +
                                    file.errorString().toStdString());
    }
    const QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError) {
        throw gait::GaitFileIoError(path.toStdString() + ": cannot read the gait file: " +
                                    file.errorString().toStdString());
    }
    GaitFile result;
    result.path = path.toStdString();
    result.sha256 =
        QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().toStdString();
    result.cycle = std::make_shared<const gait::GaitCycle>(gait::GaitCycle::parse(
        std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), result.path));
    return result;
}

} // namespace zmp::loop
