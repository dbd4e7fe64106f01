#pragma once
// The walks behind the paper's figures (zmpctl experiment figures, the console's Figures…):
// Fig. 3 and Fig. 6 from the references, and from one walk of the proposed reference with the SVR
// at each of Table 2's gaits the equivalents of Figs. 10-12 (docs/results.md).

#include "Experiment.h"
#include "Figures.h"

#include <QJsonArray>

#include <vector>

namespace zmp::experiment {

struct FigureRun {
    std::vector<FigureData> figures; ///< Fig. 3, Fig. 6, then each recorded walk's
    QJsonArray walks;                ///< {session, ended, steps_done} of each recorded walk
};

/// Walks the figures' walks (the first seed of the setup; the SVR) and reads their figures from
/// the recordings; a walk cut short still gives its figures, captioned with how it ended. Throws
/// ExperimentIoError as Experiment::run(), session errors when a recording cannot be read.
FigureRun runFigures(Experiment& experiment);

} // namespace zmp::experiment
