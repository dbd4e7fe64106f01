#pragma once

#include "session/PerformanceIndexes.h"

#include <QWidget>

#include <vector>

class QLabel;
class QTableWidget;
class QwtPlot;

namespace zmp::widgets {

/// A recorded walk and its what-if re-run side by side (issue 14): X_ZMP_ref and the correction
/// of both walks overlaid on one time axis (with the measured X_ZMP, the same in both: the
/// re-run is open loop), and their indexes (eqs. 12-13) per step and for the walk.
class RunComparison : public QWidget {
    Q_OBJECT
public:
    /// What the plots draw, in SI units, one entry per point (at most a few thousand).
    struct Trace {
        std::vector<double> t_s;
        std::vector<double> zmp_m; ///< measured X_ZMP, the recording's
        std::vector<double> refRecorded_m;
        std::vector<double> refRerun_m;
        std::vector<double> correctionRecorded_rad;
        std::vector<double> correctionRerun_rad;
    };

    explicit RunComparison(QWidget* parent = nullptr);

    /// Shows both walks; `note` says what changed and that it is open loop.
    void setRuns(const Trace& trace, const session::WalkIndexes& recorded,
                 const session::WalkIndexes& rerun, const QString& note);

    /// The indexes table: a row for the walk, then one per step; columns XN_RMS recorded,
    /// XN_RMS re-run, NM_RMS recorded (deg), NM_RMS re-run (deg).
    QTableWidget* indexes() const { return table_; }
    QwtPlot* referencePlot() const { return referencePlot_; }
    QwtPlot* correctionPlot() const { return correctionPlot_; }

private:
    QLabel* note_ = nullptr;
    QwtPlot* referencePlot_ = nullptr;
    QwtPlot* correctionPlot_ = nullptr;
    QTableWidget* table_ = nullptr;
};

} // namespace zmp::widgets
