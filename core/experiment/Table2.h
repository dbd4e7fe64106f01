#pragma once
// The paper's Table 2 (section VI) on the twin: the three references on one gait at both of the
// paper's gaits, with the SVR (the paper's), the PD (its teacher), no controller and the
// CoM-state PD (not the paper's), each walk recorded; the paper's values beside
// (docs/results.md).

#include "Experiment.h"
#include "ExperimentLimits.h"
#include "Spread.h"
#include "TextTable.h"

#include <QJsonArray>
#include <QJsonObject>

#include <string>
#include <vector>

namespace zmp::experiment {

/// The paper's two gaits (B, T_s) and three references.
struct Table2Gait {
    double stepLength_m;
    double swingTime_s;
};
inline constexpr Table2Gait kTable2Gaits[] = {{0.07, 2.0}, {0.12, 2.9}};
inline const QStringList kTable2References{"fixed", "kurt", "proposed"};

struct Table2Spec {
    QStringList controllers = kControllerNames; ///< each once; svr, pd, none, com by default
};

struct Table2Cell {
    Table2Gait gait;
    QString reference;
    QString controller;
    std::vector<double> xn;
    std::vector<double> nm;
    int walks = 0;
    QJsonArray walkList;
};

struct Table2Result {
    Table2Spec spec;
    std::vector<Table2Cell> cells;
    QJsonArray orders;
    QString gaitKind;
    int steps = 0;
    std::size_t seeds = 0;

    QJsonObject toJson(const QJsonObject& header) const;
    TextTable table() const;
};

/// Throws ExperimentUsageError for a controller that is not one of kControllerNames or is named
/// twice.
void checkControllers(const QStringList& controllers);
/// Throws as checkControllers(), ExperimentIoError as Experiment::run().
Table2Result runTable2(Experiment& experiment, const Table2Spec& spec);
/// The step lengths table2 walks (the gait is checked against each).
std::vector<double> table2StepLengths();

} // namespace zmp::experiment
