#include "ExperimentFiles.h"

#include "FigurePlot.h"
#include "SweepHeatMap.h"

#include <QDir>
#include <QJsonArray>

namespace zmp::widgets {

namespace {

void writeHeatMap(experiment::ExperimentReport& report, const QString& folder) {
    const QString base = QDir(folder).filePath(kSweepHeatMapName);
    QString error;
    if (writeSweepHeatMap(*report.sweep, base, &error)) {
        report.json.insert("heat_map", QJsonArray{base + ".png", base + ".svg"});
        report.table.notes << QStringLiteral("heat map: %1.png, %1.svg").arg(base);
    } else {
        report.fileError = "sweep: the heat map: " + error.toStdString();
    }
}

void writeFigures(experiment::ExperimentReport& report, const QString& folder) {
    report.table.title = QStringLiteral("Figures in %1").arg(folder);
    report.table.columns = {"figure", "files", "from"};
    QJsonArray files;
    for (const auto& f : report.figures) {
        QString error;
        if (!writeFigure(f, folder, &error)) {
            report.fileError = "figures: " + error.toStdString();
            break;
        }
        const QString base = folder + "/" + f.file;
        files.append(QJsonObject{{"figure", f.file},
                                 {"png", base + ".png"},
                                 {"svg", base + ".svg"},
                                 {"csv", base + ".csv"}});
        report.table.rows.push_back({f.file, f.file + ".png .svg .csv",
                                     f.file.startsWith("fig3") || f.file.startsWith("fig6")
                                         ? QStringLiteral("the references")
                                         : QStringLiteral("a walk")});
    }
    report.json.insert("figures", files);
}

} // namespace

void writeExperimentFiles(experiment::ExperimentReport& report, const QString& folder) {
    if (report.sweep) {
        writeHeatMap(report, folder);
    }
    if (!report.figures.empty()) {
        writeFigures(report, folder);
    }
}

} // namespace zmp::widgets
