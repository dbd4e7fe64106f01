#include "Table2.h"

#include "ExperimentError.h"
#include "ExperimentLimits.h"
#include "PaperValues.h"

#include "loop/BalanceParameters.h"

#include <algorithm>

namespace zmp::experiment {

namespace {

/// "proposed < fixed < kurt" by mean XN_RMS, the references that walked every time.
QString orderOf(const std::vector<const Table2Cell*>& cells) {
    std::vector<const Table2Cell*> sorted;
    for (const Table2Cell* c : cells) {
        if (!c->xn.empty() && static_cast<int>(c->xn.size()) == c->walks) {
            sorted.push_back(c);
        }
    }
    std::stable_sort(sorted.begin(), sorted.end(), [](const Table2Cell* a, const Table2Cell* b) {
        return spreadOf(a->xn).mean < spreadOf(b->xn).mean;
    });
    QStringList names;
    for (const Table2Cell* c : sorted) {
        names << c->reference;
    }
    return names.join(QStringLiteral(" < "));
}

bool paperCell(const Table2Cell& cell) {
    return cell.controller == "svr" &&
           paper::table2At(cell.gait.stepLength_m, cell.gait.swingTime_s,
                           cell.reference.toStdString());
}

} // namespace

std::vector<double> table2StepLengths() {
    std::vector<double> lengths;
    for (const auto& g : kTable2Gaits) {
        lengths.push_back(g.stepLength_m);
    }
    return lengths;
}

void checkControllers(const QStringList& controllers) {
    const std::string names = kControllerNames.join(QStringLiteral(", ")).toStdString();
    for (const QString& c : controllers) {
        if (!kControllerNames.contains(c)) {
            throw ExperimentUsageError("--controllers: '" + c.left(40).toStdString() +
                                       "' is none of " + names);
        }
    }
    if (controllers.isEmpty() || QStringList(controllers).removeDuplicates() > 0) {
        throw ExperimentUsageError("--controllers: name each of " + names + " at most once");
    }
}

Table2Result runTable2(Experiment& experiment, const Table2Spec& spec) {
    checkControllers(spec.controllers);
    const QStringList& controllers = spec.controllers;
    const auto& seeds = experiment.setup().seeds;
    Table2Result out;
    out.spec = spec;
    out.gaitKind = experiment.gaitKind();
    out.steps = experiment.setup().steps;
    out.seeds = seeds.size();

    std::vector<WalkJob> jobs;
    for (const Table2Gait& gait : kTable2Gaits) {
        for (const QString& controller : controllers) {
            for (const QString& reference : kTable2References) {
                out.cells.push_back({gait, reference, controller, {}, {}, 0, {}});
                const loop::ParameterSet parameters =
                    experiment.defaults()
                        .with(loop::param::kStepLength, gait.stepLength_m)
                        .with(loop::param::kSwingTime, gait.swingTime_s)
                        .withChoice(loop::param::kReference, reference.toStdString())
                        .withChoice(loop::param::kController, controller.toStdString());
                for (std::uint64_t seed : seeds) {
                    jobs.push_back({parameters, seed,
                                    "table2-B" + labelNumber(gait.stepLength_m) + "-Ts" +
                                        labelNumber(gait.swingTime_s) + "-" +
                                        reference.toStdString() + "-" + controller.toStdString() +
                                        "-seed" + std::to_string(seed)});
                }
            }
        }
    }
    const std::vector<WalkRecord> records = experiment.run(jobs);
    for (std::size_t i = 0; i < records.size(); ++i) {
        const WalkRecord& w = records[i];
        Table2Cell& cell = out.cells[i / seeds.size()];
        if (!w.ran) {
            continue;
        }
        ++cell.walks;
        // Only a walk that walked every step asked for counts in the means.
        if (w.walked()) {
            cell.xn.push_back(w.xnRms());
            cell.nm.push_back(w.nmRmsDeg());
        }
        cell.walkList.append(experiment.walkJson(jobs[i], w));
    }
    for (const Table2Gait& gait : kTable2Gaits) {
        for (const QString& controller : controllers) {
            std::vector<const Table2Cell*> group;
            for (const Table2Cell& cell : out.cells) {
                if (cell.gait.stepLength_m == gait.stepLength_m && cell.controller == controller) {
                    group.push_back(&cell);
                }
            }
            const QString order = orderOf(group); // null when no reference walked every time
            out.orders.append(QJsonObject{{"step_length_m", gait.stepLength_m},
                                          {"swing_time_s", gait.swingTime_s},
                                          {"controller", controller},
                                          {"by_xn_rms", order.isEmpty() ? QJsonValue() : order}});
        }
    }
    return out;
}

QJsonObject Table2Result::toJson(const QJsonObject& header) const {
    QJsonArray rows;
    for (const Table2Cell& cell : cells) {
        const auto p = paper::table2At(cell.gait.stepLength_m, cell.gait.swingTime_s,
                                       cell.reference.toStdString());
        rows.append(QJsonObject{
            {"step_length_m", cell.gait.stepLength_m},
            {"swing_time_s", cell.gait.swingTime_s},
            {"reference", cell.reference},
            {"controller", cell.controller},
            {"walks", cell.walks},
            {"walked", static_cast<int>(cell.xn.size())},
            {"xn_rms", experiment::toJson(spreadOf(cell.xn))},
            {"nm_rms_deg", experiment::toJson(spreadOf(cell.nm))},
            {"paper", paperCell(cell) ? QJsonValue(QJsonObject{{"xn_rms", p->xnRms},
                                                               {"nm_rms_deg", p->nmRmsDeg}})
                                      : QJsonValue()},
            {"per_walk", cell.walkList},
        });
    }
    QJsonObject o = header;
    o.insert("rows", rows);
    o.insert("order", orders);
    return o;
}

TextTable Table2Result::table() const {
    TextTable t;
    t.title = QString("Table 2 on the simulated robot: %1 gait, %2 steps a walk, seeds 1-%3; "
                      "ours: mean ± sd over the walks that walked; the paper's with its SVR")
                  .arg(gaitKind)
                  .arg(steps)
                  .arg(seeds);
    t.columns = {"B, T_s", "reference",    "controller", "walked",
                 "XN_RMS", "NM_RMS (deg)", "paper XN",   "paper NM"};
    for (const Table2Cell& cell : cells) {
        const auto p = paper::table2At(cell.gait.stepLength_m, cell.gait.swingTime_s,
                                       cell.reference.toStdString());
        const bool ofPaper = paperCell(cell);
        t.rows.push_back({QString::number(cell.gait.stepLength_m) + " m, " +
                              QString::number(cell.gait.swingTime_s) + " s",
                          cell.reference, cell.controller,
                          QString("%1/%2").arg(cell.xn.size()).arg(cell.walks),
                          spreadText(spreadOf(cell.xn), 3), spreadText(spreadOf(cell.nm), 2),
                          ofPaper ? QString::number(p->xnRms, 'f', 3) : QString(),
                          ofPaper ? QString::number(p->nmRmsDeg, 'f', 3) : QString()});
    }
    for (const auto& o : orders) {
        const QJsonObject order = o.toObject();
        t.notes << QString("order by XN_RMS, %1 m / %2 s, %3: %4")
                       .arg(order.value("step_length_m").toDouble())
                       .arg(order.value("swing_time_s").toDouble())
                       .arg(order.value("controller").toString(),
                            order.value("by_xn_rms").isNull()
                                ? QStringLiteral("no reference walked every time")
                                : order.value("by_xn_rms").toString());
    }
    t.notes << QStringLiteral(
        "the paper's order by XN_RMS (SVR): proposed < fixed < kurt at both gaits");
    return t;
}

} // namespace zmp::experiment
