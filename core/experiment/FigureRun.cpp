#include "FigureRun.h"

#include "Table2.h"

#include "loop/BalanceParameters.h"

namespace zmp::experiment {

FigureRun runFigures(Experiment& e) {
    FigureRun out;
    out.figures = {figure3(), figure6()};
    const std::uint64_t seed = e.setup().seeds.front();
    std::vector<WalkJob> jobs;
    std::vector<QString> tags, captions;
    for (const auto& gait : kTable2Gaits) {
        const QString tag = QString("B%1-Ts%2").arg(gait.stepLength_m).arg(gait.swingTime_s);
        jobs.push_back(
            {e.defaults()
                 .with(loop::param::kStepLength, gait.stepLength_m)
                 .with(loop::param::kSwingTime, gait.swingTime_s)
                 .withChoice(loop::param::kReference, "proposed")
                 .withChoice(loop::param::kController, "svr"),
             seed, "figures-" + tag.toStdString() + "-proposed-svr-seed" + std::to_string(seed)});
        tags.push_back(tag);
        captions.push_back(QString("proposed reference, SVR, B %1 m, T_s %2 s, %3 gait, seed %4")
                               .arg(gait.stepLength_m)
                               .arg(gait.swingTime_s)
                               .arg(e.gaitKind())
                               .arg(seed));
    }
    const auto records = e.run(jobs);
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (!records[i].ran || !records[i].recorded) {
            continue;
        }
        out.walks.append(QJsonObject{{"session", e.sessionJson(jobs[i].label)},
                                     {"ended", records[i].summary.value("ended")},
                                     {"steps_done", records[i].result.stepsDone()}});
        // A walk cut short still shows what it did (its figures say how far it went).
        for (auto& f :
             walkFigures(e.sessionPath(jobs[i].label), tags[i],
                         captions[i] + ", " + records[i].summary.value("ended").toString())) {
            out.figures.push_back(std::move(f));
        }
    }
    return out;
}

} // namespace zmp::experiment
