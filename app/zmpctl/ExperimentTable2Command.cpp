// zmpctl experiment table2: the paper's Table 2 (section VI) on the simulated robot: the three
// references on one gait at both of the paper's gaits, with the SVR (the paper's), the PD (its
// teacher) and no controller, each walk recorded; the paper's values beside (docs/results.md).
#include "ExperimentPaper.h"
#include "ExperimentSupport.h"

#include "loop/BalanceParameters.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace zmp::cli {

namespace {

struct Condition {
    double stepLength_m;
    double swingTime_s;
};
constexpr std::array kConditions{Condition{0.07, 2.0}, Condition{0.12, 2.9}};
const QStringList kReferences{"fixed", "kurt", "proposed"};

struct Cell {
    Condition condition;
    QString reference;
    QString controller;
    std::vector<double> xn;
    std::vector<double> nm;
    int walks = 0;
    QJsonArray walkList;
};

/// "proposed < fixed < kurt" by mean XN_RMS, the references that walked every time.
QString orderOf(const std::vector<const Cell*>& cells) {
    std::vector<const Cell*> sorted;
    for (const Cell* c : cells) {
        if (!c->xn.empty() && static_cast<int>(c->xn.size()) == c->walks) {
            sorted.push_back(c);
        }
    }
    std::sort(sorted.begin(), sorted.end(), [](const Cell* a, const Cell* b) {
        return spreadOf(a->xn).mean < spreadOf(b->xn).mean;
    });
    QStringList names;
    for (const Cell* c : sorted) {
        names << c->reference;
    }
    return names.join(QStringLiteral(" < "));
}

} // namespace

int runExperimentTable2(const QStringList& arguments) {
    CliParser parser(QStringLiteral("experiment table2"),
                     QStringLiteral("The paper's Table 2 on the simulated robot: XN_RMS and "
                                    "NM_RMS (eqs. 12-13) of the fixed, Kurt's and the proposed "
                                    "references at 0.07 m / 2 s and 0.12 m / 2.9 s, with the "
                                    "SVR, the PD and no controller; the paper's values beside. "
                                    "A progress line per walk on stderr. Exit codes: 0 every "
                                    "walk walked, else the first other walk's (3 fell, 4, 6, "
                                    "7, 8), 130 interrupted, 2 usage, 5 a file error."));
    addExperimentOptions(parser);
    parser.addOption({"controllers",
                      "Controllers to walk with, comma-separated (default "
                      "svr,pd,none).",
                      "list"});
    if (!parser.parse(arguments.mid(1))) {
        return Ok;
    }
    QStringList controllers = parser.isSet("controllers")
                                  ? parser.value("controllers").split(',', Qt::SkipEmptyParts)
                                  : QStringList{"svr", "pd", "none"};
    for (const QString& c : controllers) {
        if (c != "svr" && c != "pd" && c != "none") {
            throw UsageError("--controllers: '" + c.left(40).toStdString() +
                             "' is none of svr, pd, none");
        }
    }
    if (controllers.isEmpty() || controllers.removeDuplicates() > 0) {
        throw UsageError("--controllers: name each of svr, pd, none at most once");
    }
    const std::array<double, 2> lengths{kConditions[0].stepLength_m, kConditions[1].stepLength_m};
    Experiment experiment(parser, "table2", lengths, controllers.contains("svr"));

    std::vector<Cell> cells;
    for (const Condition& condition : kConditions) {
        for (const QString& controller : controllers) {
            for (const QString& reference : kReferences) {
                cells.push_back({condition, reference, controller, {}, {}, 0, {}});
            }
        }
    }
    experiment.setTotal(static_cast<int>(cells.size() * experiment.seeds().size()));
    for (Cell& cell : cells) {
        const loop::ParameterSet parameters =
            experiment.defaults()
                .with(loop::param::kStepLength, cell.condition.stepLength_m)
                .with(loop::param::kSwingTime, cell.condition.swingTime_s)
                .withChoice(loop::param::kReference, cell.reference.toStdString())
                .withChoice(loop::param::kController, cell.controller.toStdString());
        for (std::uint64_t seed : experiment.seeds()) {
            if (experiment.interrupted()) {
                break;
            }
            const std::string label =
                "table2-B" + shortNumber(cell.condition.stepLength_m) + "-Ts" +
                shortNumber(cell.condition.swingTime_s) + "-" + cell.reference.toStdString() + "-" +
                cell.controller.toStdString() + "-seed" + std::to_string(seed);
            const ExperimentWalk w = experiment.walk(parameters, seed, label);
            const QJsonObject summary = w.result.toJson();
            ++cell.walks;
            // Only a walk that walked every step asked for counts in the means.
            if (w.result.ended().outcome == loop::WalkOutcome::Walked) {
                cell.xn.push_back(summary.value("xn_rms").toDouble());
                cell.nm.push_back(summary.value("nm_rms").toDouble());
            }
            cell.walkList.append(QJsonObject{
                {"seed", static_cast<qint64>(seed)},
                {"ended", summary.value("ended")},
                {"steps_done", w.result.stepsDone()},
                {"xn_rms", summary.value("xn_rms")},
                {"nm_rms_deg", summary.value("nm_rms")},
                {"session", experiment.keepsSessions()
                                ? QJsonValue(QString::fromStdString(experiment.sessionPath(label)))
                                : QJsonValue()},
            });
        }
    }

    QJsonArray rows;
    QJsonArray orders;
    for (const Condition& condition : kConditions) {
        for (const QString& controller : controllers) {
            std::vector<const Cell*> group;
            for (const Cell& cell : cells) {
                if (cell.condition.stepLength_m == condition.stepLength_m &&
                    cell.controller == controller) {
                    group.push_back(&cell);
                }
            }
            // Null when no reference walked every time.
            const QString order = orderOf(group);
            orders.append(QJsonObject{{"step_length_m", condition.stepLength_m},
                                      {"swing_time_s", condition.swingTime_s},
                                      {"controller", controller},
                                      {"by_xn_rms", order.isEmpty() ? QJsonValue() : order}});
        }
    }
    for (const Cell& cell : cells) {
        const auto p = paper::table2At(cell.condition.stepLength_m, cell.condition.swingTime_s,
                                       cell.reference.toStdString());
        const bool paperCell = p && cell.controller == "svr";
        rows.append(QJsonObject{
            {"step_length_m", cell.condition.stepLength_m},
            {"swing_time_s", cell.condition.swingTime_s},
            {"reference", cell.reference},
            {"controller", cell.controller},
            {"walks", cell.walks},
            {"walked", static_cast<int>(cell.xn.size())},
            {"xn_rms", toJson(spreadOf(cell.xn))},
            {"nm_rms_deg", toJson(spreadOf(cell.nm))},
            {"paper",
             paperCell ? QJsonValue(QJsonObject{{"xn_rms", p->xnRms}, {"nm_rms_deg", p->nmRmsDeg}})
                       : QJsonValue()},
            {"per_walk", cell.walkList},
        });
    }
    if (experiment.json()) {
        QJsonObject out = experiment.header();
        out.insert("rows", rows);
        out.insert("order", orders);
        std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
    } else {
        std::printf("Table 2 on the simulated robot: %s gait, %d steps a walk, seeds 1-%zu; "
                    "ours: mean ± sd over the walks that walked; the paper's with its SVR\n",
                    qPrintable(experiment.gaitKind()), experiment.steps(),
                    experiment.seeds().size());
        std::printf("%-14s %-9s %-10s %-7s %-16s %-16s %-8s %s\n", "B, T_s", "reference",
                    "controller", "walked", "XN_RMS", "NM_RMS (deg)", "paper XN", "paper NM");
        for (const Cell& cell : cells) {
            const auto p = paper::table2At(cell.condition.stepLength_m, cell.condition.swingTime_s,
                                           cell.reference.toStdString());
            const bool paperCell = p && cell.controller == "svr";
            const QString gaitText = QString::number(cell.condition.stepLength_m) + " m, " +
                                     QString::number(cell.condition.swingTime_s) + " s";
            // Padded by characters, not bytes: "±" is two bytes of UTF-8.
            std::printf("%-14s %-9s %-10s %-7s %s %s %-8s %s\n", qPrintable(gaitText),
                        qPrintable(cell.reference), qPrintable(cell.controller),
                        qPrintable(QString("%1/%2").arg(cell.xn.size()).arg(cell.walks)),
                        qPrintable(spreadText(spreadOf(cell.xn), 3).leftJustified(16)),
                        qPrintable(spreadText(spreadOf(cell.nm), 2).leftJustified(16)),
                        paperCell ? qPrintable(QString::number(p->xnRms, 'f', 3)) : "",
                        paperCell ? qPrintable(QString::number(p->nmRmsDeg, 'f', 3)) : "");
        }
        for (const auto& o : orders) {
            const QJsonObject order = o.toObject();
            std::printf("order by XN_RMS, %g m / %g s, %s: %s\n",
                        order.value("step_length_m").toDouble(),
                        order.value("swing_time_s").toDouble(),
                        qPrintable(order.value("controller").toString()),
                        order.value("by_xn_rms").isNull()
                            ? "no reference walked every time"
                            : qPrintable(order.value("by_xn_rms").toString()));
        }
        std::printf("the paper's order by XN_RMS (SVR): proposed < fixed < kurt at both gaits\n");
        experiment.printSessionsLine();
    }
    std::fflush(stdout);
    return experiment.status();
}

} // namespace zmp::cli
