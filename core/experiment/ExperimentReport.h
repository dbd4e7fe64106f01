#pragma once
// What an experiment gives back, whoever runs it (zmpctl experiment, the console's Experiments
// menu): its JSON members, its table, the sweep's grid (the heat map) and the figures (drawn
// and written by widgets/ExperimentFiles), and the body that runs each experiment, one for
// both programs.

#include "Experiment.h"
#include "Figures.h"
#include "Sweep.h"
#include "Table1.h"
#include "Table2.h"
#include "TextTable.h"

#include <QJsonObject>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace zmp::experiment {

struct ExperimentReport {
    QJsonObject json; ///< the experiment's members, after Experiment::header()'s
    TextTable table;
    /// A file that could not be written (a figure, the heat map): zmpctl says it on stderr
    /// after the table and exits 5 unless a walk's status comes first.
    std::string fileError;
    std::optional<SweepResult> sweep; ///< a sweep's grid, for its heat map
    std::vector<FigureData> figures;  ///< the figures' data, to draw and write
};

/// Runs an experiment on `Experiment` (on the calling thread, its walks on the workers).
using ExperimentBody = std::function<ExperimentReport(Experiment&)>;

ExperimentBody table1Body(Table1Spec spec);
ExperimentBody table2Body(Table2Spec spec);
ExperimentBody sweepBody(SweepSpec spec);
/// runFigures(): the figures' data and the walks; the files are written by the caller.
ExperimentBody figuresBody();

} // namespace zmp::experiment
