// zmpctl info: what this zmpctl is and which libraries it runs on, for bug reports.
#include "CliOptions.h"
#include "Command.h"

#include "core/Version.h"

#include <Eigen/Core>
#include <QJsonDocument>
#include <QJsonObject>
#include <libsvm/svm.h>
#include <mujoco/mujoco.h>
#include <sqlite3.h>

#include <cstdio>

namespace zmp::cli {

int runInfo(const QStringList& arguments) {
    CliParser parser(QStringLiteral("info"),
                     QStringLiteral("Versions of zmpctl and of the libraries it runs on."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    const QJsonObject info{
        {"zmp", kVersion},
        {"qt", qVersion()},
        {"eigen", QStringLiteral("%1.%2.%3")
                      .arg(EIGEN_WORLD_VERSION)
                      .arg(EIGEN_MAJOR_VERSION)
                      .arg(EIGEN_MINOR_VERSION)},
        {"libsvm", QStringLiteral("%1.%2").arg(libsvm_version / 100).arg(libsvm_version % 100)},
        {"sqlite", sqlite3_libversion()},
        {"mujoco", mj_versionString()},
    };
    if (parser.isSet(QStringLiteral("json"))) {
        std::printf("%s\n", QJsonDocument(info).toJson(QJsonDocument::Compact).constData());
        return Ok;
    }
    for (auto it = info.begin(); it != info.end(); ++it) {
        std::printf("%-8s %s\n", qPrintable(it.key()), qPrintable(it.value().toString()));
    }
    return Ok;
}

} // namespace zmp::cli
