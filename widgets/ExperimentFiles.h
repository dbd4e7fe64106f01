#pragma once
// The files an experiment leaves beside its sessions, drawn with Qwt offscreen: the sweep's heat
// map and the paper's figures (PNG, SVG, CSV); zmpctl experiment and the console's Experiments
// menu write the same files (docs/results.md).

#include "experiment/ExperimentReport.h"

#include <QString>

namespace zmp::widgets {

/// The heat map's files' base name in the folder: sweep-heatmap.png and .svg.
inline const QString kSweepHeatMapName = QStringLiteral("sweep-heatmap");

/// Writes `report`'s files into `folder` (each replaced whole or not at all): the sweep's heat
/// map when it has a sweep, its figures when it has some; names them in its JSON ("heat_map",
/// "figures") and its table (a note; a row a figure), or says in fileError what could not be
/// written. Needs a QApplication and the GUI thread (an offscreen one will do).
void writeExperimentFiles(experiment::ExperimentReport& report, const QString& folder);

} // namespace zmp::widgets
