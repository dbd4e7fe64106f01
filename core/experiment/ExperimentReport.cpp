#include "ExperimentReport.h"

#include "FigureRun.h"

namespace zmp::experiment {

namespace {

/// A table's or the sweep's JSON members and text, as zmpctl prints them.
template <class Result> ExperimentReport reportOf(const Result& r) {
    ExperimentReport out;
    out.json = r.toJson({});
    out.table = r.table();
    return out;
}

} // namespace

ExperimentBody table1Body(Table1Spec spec) {
    return [spec = std::move(spec)](Experiment& e) {
        return reportOf(runTable1(e, spec));
    };
}

ExperimentBody table2Body(Table2Spec spec) {
    return [spec = std::move(spec)](Experiment& e) {
        return reportOf(runTable2(e, spec));
    };
}

ExperimentBody sweepBody(SweepSpec spec) {
    return [spec = std::move(spec)](Experiment& e) {
        SweepResult r = runSweep(e, spec);
        ExperimentReport out = reportOf(r);
        out.sweep = std::move(r);
        return out;
    };
}

ExperimentBody figuresBody() {
    return [](Experiment& e) {
        FigureRun run = runFigures(e);
        ExperimentReport out;
        out.json.insert("walks", run.walks);
        out.figures = std::move(run.figures);
        return out;
    };
}

} // namespace zmp::experiment
