// zmpctl experiment figures: the paper's figures as PNG and SVG (Qwt offscreen) with the CSV of
// their numbers: Fig. 3 and Fig. 6 from the references (core/gait), and from two table2-style
// walks (the proposed reference with the SVR at 0.07 m / 2 s and 0.12 m / 2.9 s) the
// equivalents of Figs. 10-12 (docs/results.md).
#include "ExperimentOptions.h"

#include "experiment/Figures.h"
#include "experiment/Table2.h"
#include "loop/BalanceParameters.h"
#include "widgets/FigurePlot.h"

#include <QJsonArray>

namespace zmp::cli {

namespace {

ExperimentOutput drawFigures(experiment::Experiment& e) {
    const QString dir = QString::fromStdString(e.folder());
    std::vector<experiment::FigureData> figures{experiment::figure3(), experiment::figure6()};
    std::vector<experiment::WalkJob> jobs;
    std::vector<QString> tags, captions;
    for (const auto& gait : experiment::kTable2Gaits) {
        const QString tag = QString("B%1-Ts%2").arg(gait.stepLength_m).arg(gait.swingTime_s);
        jobs.push_back({e.defaults()
                            .with(loop::param::kStepLength, gait.stepLength_m)
                            .with(loop::param::kSwingTime, gait.swingTime_s)
                            .withChoice(loop::param::kReference, "proposed")
                            .withChoice(loop::param::kController, "svr"),
                        e.setup().seeds.front(),
                        "figures-" + tag.toStdString() + "-proposed-svr-seed" +
                            std::to_string(e.setup().seeds.front())});
        tags.push_back(tag);
        captions.push_back(QString("proposed reference, SVR, B %1 m, T_s %2 s, %3 gait, seed %4")
                               .arg(gait.stepLength_m)
                               .arg(gait.swingTime_s)
                               .arg(e.gaitKind())
                               .arg(e.setup().seeds.front()));
    }
    const auto records = e.run(jobs);
    ExperimentOutput out;
    out.table.title = QStringLiteral("Figures in %1").arg(dir);
    out.table.columns = {"figure", "files", "from"};
    QJsonArray walks;
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (!records[i].ran || !records[i].recorded) {
            continue;
        }
        walks.append(QJsonObject{{"session", e.sessionJson(jobs[i].label)},
                                 {"ended", records[i].summary.value("ended")},
                                 {"steps_done", records[i].result.stepsDone()}});
        // A walk cut short still shows what it did (its figures say how far it went).
        for (auto& f : experiment::walkFigures(e.sessionPath(jobs[i].label), tags[i],
                                               captions[i] + ", " +
                                                   records[i].summary.value("ended").toString())) {
            figures.push_back(std::move(f));
        }
    }
    QJsonArray files;
    for (const auto& f : figures) {
        QString error;
        if (!widgets::writeFigure(f, dir, &error)) {
            out.fileError = "figures: " + error.toStdString();
            break;
        }
        files.append(QJsonObject{{"figure", f.file},
                                 {"png", dir + "/" + f.file + ".png"},
                                 {"svg", dir + "/" + f.file + ".svg"},
                                 {"csv", dir + "/" + f.file + ".csv"}});
        out.table.rows.push_back({f.file, f.file + ".png .svg .csv",
                                  f.file.startsWith("fig3") || f.file.startsWith("fig6")
                                      ? QStringLiteral("the references")
                                      : QStringLiteral("a walk")});
    }
    out.json.insert("figures", files);
    out.json.insert("walks", walks);
    return out;
}

} // namespace

int runExperimentFigures(const QStringList& arguments) {
    ExperimentCommand command;
    command.name = QStringLiteral("figures");
    command.description = QStringLiteral(
        "The paper's figures as PNG and SVG (Qwt, offscreen) with the CSV of their numbers, in "
        "--output DIR (needed): Fig. 3 (the references and the CoM at the paper's values), Fig. "
        "6 (the proposed reference over swing times), and from two walks of the proposed "
        "reference with the SVR (0.07 m / 2 s, 0.12 m / 2.9 s; their sessions in DIR) the "
        "equivalents of Figs. 10-12: X_ZMP and X_ZMP_ref, the ankle, the designed and actual "
        "torso, the lateral angle. Exit codes as zmpctl experiment table2's.");
    command.addOptions = [](CliParser&) {
    };
    command.stepLengths = [](const CliParser&) {
        return experiment::table2StepLengths();
    };
    command.needsSvr = [](const CliParser&) {
        return true;
    };
    command.prepare = [](const CliParser& parser) {
        if (!parser.isSet("output")) {
            throw UsageError("--output DIR is needed: the folder the figures go to");
        }
        return [](experiment::Experiment& e) {
            return drawFigures(e);
        };
    };
    return runExperimentCommand(arguments, command);
}

} // namespace zmp::cli
