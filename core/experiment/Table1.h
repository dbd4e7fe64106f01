#pragma once
// The paper's Table 1 (section IV) on the twin: walks at each swing time, α_e and H_e by eqs.
// 9-10 from each recorded walk's swing-phase ZMP, and the H law's line (eq. 11) through them;
// the paper's values beside (docs/results.md).

#include "Experiment.h"
#include "Spread.h"
#include "TextTable.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <string>
#include <vector>

namespace zmp::experiment {

struct Table1Spec {
    std::vector<double> swingTimes{1.8, 2.4}; ///< s, each in [0.5, 10]
    double stepLength_m = 0.07;
    std::string controller = "svr";  ///< svr, pd, none
    std::string reference = "fixed"; ///< the reference tracked meanwhile
};

struct Table1Row {
    double swingTime_s = 0;
    std::vector<double> alpha;
    std::vector<double> h;
    int walks = 0;
    QJsonArray walkList;
};

struct Table1Result {
    Table1Spec spec;
    std::vector<Table1Row> rows;
    std::vector<double> allAlpha;
    QJsonValue law; ///< {slope_per_s, intercept, residual_rms, points}, {error} or null
    QString lawText;
    QString gaitKind;
    int steps = 0;
    std::size_t seeds = 0;

    QJsonObject toJson(const QJsonObject& header) const;
    TextTable table() const;
};

/// Throws ExperimentUsageError naming a swing time outside kSwingTimeLimit ([0.5, 10] s).
void checkSwingTimes(const std::vector<double>& swingTimes);
/// "1.8,2.4" (--swing-times, the console's field) as swing times, checked; throws
/// ExperimentUsageError naming the item that is no swing time.
std::vector<double> parseSwingTimes(const QString& text);
/// Throws as checkSwingTimes(), ExperimentIoError as Experiment::run().
Table1Result runTable1(Experiment& experiment, const Table1Spec& spec);

} // namespace zmp::experiment
