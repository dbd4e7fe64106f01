#include "loop/GaitFile.h"

#include <QCryptographicHash>
#include <QFile>

namespace zmp::loop {

std::string GaitFile::label() const {
    return path + " (sha256 " + sha256 + ")";
}

GaitFile loadGaitFile(const QString& path) {
    // Read within the bound every text input has (GaitCycle::readText): /dev/zero is refused.
    const std::string text = gait::GaitCycle::readText(QFile::encodeName(path).toStdString());
    const QByteArray bytes = QByteArray::fromStdString(text);
    GaitFile result;
    result.path = path.toStdString();
    result.sha256 =
        QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().toStdString();
    result.cycle =
        std::make_shared<const gait::GaitCycle>(gait::GaitCycle::parse(text, result.path));
    return result;
}

} // namespace zmp::loop
