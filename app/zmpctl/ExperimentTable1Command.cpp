// zmpctl experiment table1: the paper's Table 1 (section IV) on the simulated robot: walks at
// each swing time, α_e and H_e by eqs. 9-10 from each recorded walk's swing-phase ZMP, and the
// H law's line (eq. 11) through them; the paper's values beside (docs/results.md).
#include "ExperimentPaper.h"
#include "ExperimentSupport.h"

#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"
#include "gait/ParameterCheck.h"
#include "loop/BalanceParameters.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <cstdio>

namespace zmp::cli {

namespace {

std::vector<double> swingTimesFrom(const CliParser& parser) {
    if (!parser.isSet("swing-times")) {
        return {paper::kTable1[0].swingTime_s, paper::kTable1[1].swingTime_s};
    }
    std::vector<double> times;
    for (const QString& item : parser.value("swing-times").split(',')) {
        bool ok = false;
        const double t = item.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(t) || t < 0.5 || t > 10) {
            throw UsageError("--swing-times: '" + item.left(40).toStdString() +
                             "' is not a swing time in [0.5, 10] s");
        }
        times.push_back(t);
    }
    return times;
}

struct Row {
    double swingTime_s;
    std::vector<double> alpha;
    std::vector<double> h;
    int walks = 0;
    QJsonArray walkList;
};

} // namespace

int runExperimentTable1(const QStringList& arguments) {
    CliParser parser(QStringLiteral("experiment table1"),
                     QStringLiteral("The paper's Table 1 on the simulated robot: walks at each "
                                    "swing time, α_e and H_e (eqs. 9-10) from each walk's "
                                    "swing-phase ZMP, the H law (eq. 11) fitted through them; "
                                    "the paper's values beside. A progress line per walk on "
                                    "stderr. Exit codes as zmpctl experiment table2's."));
    addExperimentOptions(parser);
    parser.addOption(
        {"swing-times", "Swing times T_s, comma-separated (default 1.8,2.4).", "list"});
    parser.addOption({"step-length", "Step length B (default 0.07 m).", "m"});
    parser.addOption({"controller", "svr (default, the paper's), pd or none.", "name"});
    parser.addOption({"reference",
                      "The reference tracked meanwhile: fixed (default), kurt, "
                      "shifted or proposed.",
                      "name"});
    if (!parser.parse(arguments.mid(1))) {
        return Ok;
    }
    const std::vector<double> swingTimes = swingTimesFrom(parser);
    const double stepLength = parser.number("step-length", 0.07, 0.001, 0.15);
    const QString controller =
        parser.choice("controller", QStringLiteral("svr"), {"svr", "pd", "none"});
    const QString reference = parser.choice("reference", QStringLiteral("fixed"),
                                            {"fixed", "kurt", "shifted", "proposed"});
    Experiment experiment(parser, "table1", {&stepLength, 1}, controller == "svr");
    const double xs = experiment.robot().normalisation.xZmpM;

    std::vector<Row> rows;
    for (double t : swingTimes) {
        rows.push_back({t, {}, {}, 0, {}});
    }
    experiment.setTotal(static_cast<int>(rows.size() * experiment.seeds().size()));
    for (Row& row : rows) {
        const loop::ParameterSet parameters =
            experiment.defaults()
                .with(loop::param::kStepLength, stepLength)
                .with(loop::param::kSwingTime, row.swingTime_s)
                .withChoice(loop::param::kReference, reference.toStdString())
                .withChoice(loop::param::kController, controller.toStdString());
        for (std::uint64_t seed : experiment.seeds()) {
            if (experiment.interrupted()) {
                break;
            }
            const std::string label = "table1-B" + shortNumber(stepLength) + "-Ts" +
                                      shortNumber(row.swingTime_s) + "-" + reference.toStdString() +
                                      "-" + controller.toStdString() + "-seed" +
                                      std::to_string(seed);
            const ExperimentWalk w = experiment.walk(parameters, seed, label);
            ++row.walks;
            QJsonObject walk{{"seed", static_cast<qint64>(seed)},
                             {"ended", loop::machineName(w.result.ended().outcome)},
                             {"steps_done", w.result.stepsDone()}};
            if (w.recorded) {
                walk.insert("session",
                            experiment.keepsSessions()
                                ? QJsonValue(QString::fromStdString(experiment.sessionPath(label)))
                                : QJsonValue());
            }
            // α_e and H_e only of a walk that walked every step (eqs. 9-10 are over n steps).
            if (w.recorded && w.result.ended().outcome == loop::WalkOutcome::Walked) {
                try {
                    const auto e = swingEstimateOf(experiment.sessionPath(label), xs);
                    if (e.alphaE) {
                        row.alpha.push_back(*e.alphaE);
                    }
                    row.h.push_back(e.hE);
                    walk.insert("alpha_e", e.alphaE ? QJsonValue(*e.alphaE) : QJsonValue());
                    walk.insert("h_e", e.hE);
                    walk.insert("swing_steps", e.steps);
                    walk.insert("beyond_xs", e.beyondXs);
                } catch (const std::exception& e) {
                    walk.insert("estimate_error", QString::fromUtf8(e.what()));
                }
            }
            row.walkList.append(walk);
        }
    }

    // Eq. 11: the line through the mean H_e of each swing time.
    std::vector<estimation::HPoint> points;
    for (const Row& row : rows) {
        if (!row.h.empty()) {
            points.push_back({row.swingTime_s, spreadOf(row.h).mean});
        }
    }
    QJsonValue law;
    QString lawText = QStringLiteral("not fitted: fewer than two swing times with H_e");
    try {
        if (points.size() >= 2) {
            const auto fit = estimation::fitHLaw(points);
            law = QJsonObject{{"slope_per_s", fit.law.slope},
                              {"intercept", fit.law.intercept},
                              {"residual_rms", fit.residualRms},
                              {"points", fit.points}};
            lawText = QString("H_e(T_s) = %1·T_s + %2")
                          .arg(fit.law.slope, 0, 'f', 3)
                          .arg(fit.law.intercept, 0, 'f', 3);
        }
    } catch (const std::exception& e) {
        lawText = QStringLiteral("not fitted: ") + QString::fromUtf8(e.what());
        law = QJsonObject{{"error", QString::fromUtf8(e.what())}};
    }
    std::vector<double> allAlpha;
    for (const Row& row : rows) {
        allAlpha.insert(allAlpha.end(), row.alpha.begin(), row.alpha.end());
    }

    if (experiment.json()) {
        QJsonArray out;
        for (const Row& row : rows) {
            const auto p = paper::table1At(row.swingTime_s);
            out.append(QJsonObject{
                {"swing_time_s", row.swingTime_s},
                {"walks", row.walks},
                {"alpha_e", toJson(spreadOf(row.alpha))},
                {"h_e", toJson(spreadOf(row.h))},
                {"paper", p ? QJsonValue(QJsonObject{{"alpha_e", p->alphaE}, {"h_e", p->hE}})
                            : QJsonValue()},
                {"per_walk", row.walkList},
            });
        }
        QJsonObject o = experiment.header();
        o.insert("step_length_m", stepLength);
        o.insert("controller", controller);
        o.insert("reference", reference);
        o.insert("rows", out);
        o.insert("alpha_e", toJson(spreadOf(allAlpha)));
        o.insert("h_law", law);
        o.insert("paper", QJsonObject{{"alpha_e", paper::kAlphaE},
                                      {"h_law", QJsonObject{{"slope_per_s", paper::kHSlope},
                                                            {"intercept", paper::kHIntercept}}}});
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
    } else {
        std::printf("Table 1 on the simulated robot: %s gait, B %g m, %d steps a walk, "
                    "controller %s, reference %s, seeds 1-%zu; mean ± sd over the walks that "
                    "walked\n",
                    qPrintable(experiment.gaitKind()), stepLength, experiment.steps(),
                    qPrintable(controller), qPrintable(reference), experiment.seeds().size());
        std::printf("%-8s %-7s %-16s %-16s %-9s %s\n", "T_s (s)", "walked", "alpha_e", "H_e",
                    "paper a_e", "paper H_e");
        for (const Row& row : rows) {
            const auto p = paper::table1At(row.swingTime_s);
            // Padded by characters, not bytes: "±" is two bytes of UTF-8.
            std::printf("%-8g %-7s %s %s %-9s %s\n", row.swingTime_s,
                        qPrintable(QString("%1/%2").arg(row.h.size()).arg(row.walks)),
                        qPrintable(spreadText(spreadOf(row.alpha), 3).leftJustified(16)),
                        qPrintable(spreadText(spreadOf(row.h), 3).leftJustified(16)),
                        p ? qPrintable(QString::number(p->alphaE)) : "",
                        p ? qPrintable(QString::number(p->hE)) : "");
        }
        std::printf("alpha_e over all walks: %s (paper: %g)\n",
                    qPrintable(spreadText(spreadOf(allAlpha), 3)), paper::kAlphaE);
        std::printf("H law (eq. 11): %s (paper: H_e(T_s) = %g·T_s + %g)\n", qPrintable(lawText),
                    paper::kHSlope, paper::kHIntercept);
        experiment.printSessionsLine();
    }
    std::fflush(stdout);
    return experiment.status();
}

} // namespace zmp::cli
