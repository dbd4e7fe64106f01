#include "Sweep.h"

#include "loop/BalanceParameters.h"

namespace zmp::experiment {

const char* cellStateName(CellState s) {
    switch (s) {
    case CellState::Walked:
        return "walked";
    case CellState::Fell:
        return "fell";
    case CellState::NotWalked:
        return "not walked";
    case CellState::Cancelled:
        return "cancelled";
    }
    return "?";
}

std::optional<std::size_t> bestCellOf(const std::vector<SweepCell>& cells) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const SweepCell& c = cells[i];
        if (c.state != CellState::Walked || c.xn.empty()) {
            continue; // a fallen cell is never best
        }
        if (!best) {
            best = i;
            continue;
        }
        const SweepCell& b = cells[*best];
        const double cx = spreadOf(c.xn).mean, bx = spreadOf(b.xn).mean;
        if (cx < bx || (cx == bx && spreadOf(c.nm).mean < spreadOf(b.nm).mean)) {
            best = i;
        }
    }
    return best;
}

SweepResult runSweep(Experiment& experiment, const SweepSpec& spec) {
    const auto& seeds = experiment.setup().seeds;
    SweepResult out;
    out.spec = spec;
    out.gaitKind = experiment.gaitKind();
    out.steps = experiment.setup().steps;
    out.seeds = seeds.size();

    const loop::ParameterSet base = experiment.defaults()
                                        .with(loop::param::kStepLength, spec.stepLength_m)
                                        .with(loop::param::kSwingTime, spec.swingTime_s)
                                        .withChoice(loop::param::kReference, "proposed")
                                        .withChoice(loop::param::kHMode, "constant")
                                        .withChoice(loop::param::kController, spec.controller);
    std::vector<WalkJob> jobs;
    for (double a : spec.alpha.values()) {
        for (double h : spec.h.values()) {
            SweepCell cell;
            cell.alpha = a;
            cell.h = h;
            out.cells.push_back(cell);
            const loop::ParameterSet parameters =
                base.with(loop::param::kAlpha, a).with(loop::param::kH, h);
            for (std::uint64_t seed : seeds) {
                jobs.push_back({parameters, seed,
                                "sweep-B" + labelNumber(spec.stepLength_m) + "-Ts" +
                                    labelNumber(spec.swingTime_s) + "-a" + labelNumber(a) + "-H" +
                                    labelNumber(h) + "-" + spec.controller + "-seed" +
                                    std::to_string(seed)});
            }
        }
    }
    const std::vector<WalkRecord> records = experiment.run(jobs);
    for (std::size_t i = 0; i < records.size(); ++i) {
        const WalkRecord& w = records[i];
        SweepCell& cell = out.cells[i / seeds.size()];
        if (!w.ran) {
            if (cell.state == CellState::Walked) {
                cell.state = CellState::Cancelled;
            }
            continue;
        }
        ++cell.walks;
        if (w.walked()) {
            cell.xn.push_back(w.xnRms());
            cell.nm.push_back(w.nmRmsDeg());
        } else if (w.outcome() == loop::WalkOutcome::Fell) {
            cell.state = CellState::Fell;
        } else if (w.outcome() == loop::WalkOutcome::Interrupted) {
            if (cell.state == CellState::Walked) {
                cell.state = CellState::Cancelled;
            }
        } else if (cell.state != CellState::Fell) {
            cell.state = CellState::NotWalked;
        }
        cell.walkList.append(experiment.walkJson(jobs[i], w));
    }
    out.best = bestCellOf(out.cells);
    return out;
}

QJsonObject SweepResult::toJson(const QJsonObject& header) const {
    QJsonArray list;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const SweepCell& c = cells[i];
        list.append(QJsonObject{
            {"alpha", c.alpha},
            {"h", c.h},
            {"state", cellStateName(c.state)},
            {"walks", c.walks},
            {"walked", static_cast<int>(c.xn.size())},
            {"xn_rms", experiment::toJson(spreadOf(c.xn))},
            {"nm_rms_deg", experiment::toJson(spreadOf(c.nm))},
            {"best", best && *best == i},
            {"per_walk", c.walkList},
        });
    }
    QJsonObject o = header;
    o.insert("step_length_m", spec.stepLength_m);
    o.insert("swing_time_s", spec.swingTime_s);
    o.insert("controller", QString::fromStdString(spec.controller));
    o.insert("reference", QStringLiteral("proposed"));
    o.insert(
        "alpha",
        QJsonObject{{"from", spec.alpha.from}, {"to", spec.alpha.to}, {"count", spec.alpha.count}});
    o.insert("h", QJsonObject{{"from", spec.h.from}, {"to", spec.h.to}, {"count", spec.h.count}});
    o.insert("cells", list);
    o.insert("best", best ? QJsonValue(QJsonObject{{"alpha", cells[*best].alpha},
                                                   {"h", cells[*best].h},
                                                   {"xn_rms", spreadOf(cells[*best].xn).mean},
                                                   {"nm_rms_deg", spreadOf(cells[*best].nm).mean}})
                          : QJsonValue());
    o.insert("best_rule", QString::fromUtf8(kBestRule));
    return o;
}

TextTable SweepResult::table() const {
    TextTable t;
    t.title = QString("Sweep on the simulated robot: proposed reference, constant H, %1 gait, "
                      "B %2 m, T_s %3 s, controller %4, %5 steps a walk, seeds 1-%6; mean ± sd "
                      "over the walks that walked")
                  .arg(gaitKind)
                  .arg(spec.stepLength_m)
                  .arg(spec.swingTime_s)
                  .arg(QString::fromStdString(spec.controller))
                  .arg(steps)
                  .arg(seeds);
    t.columns = {"alpha", "H", "walked", "XN_RMS", "NM_RMS (deg)", ""};
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const SweepCell& c = cells[i];
        QString mark =
            c.state == CellState::Walked ? QString() : QString::fromUtf8(cellStateName(c.state));
        if (best && *best == i) {
            mark = QStringLiteral("best");
        }
        // The grid's values as typed (the shortest decimal that reads back), not rounded.
        t.rows.push_back({QString::fromStdString(labelNumber(c.alpha)),
                          QString::fromStdString(labelNumber(c.h)),
                          QString("%1/%2").arg(c.xn.size()).arg(c.walks),
                          spreadText(spreadOf(c.xn), 3), spreadText(spreadOf(c.nm), 2), mark});
    }
    if (best) {
        const SweepCell& b = cells[*best];
        t.notes << QString("best: alpha %1, H %2: XN_RMS %3, NM_RMS %4 deg (%5)")
                       .arg(QString::fromStdString(labelNumber(b.alpha)),
                            QString::fromStdString(labelNumber(b.h)))
                       .arg(spreadOf(b.xn).mean, 0, 'f', 3)
                       .arg(spreadOf(b.nm).mean, 0, 'f', 2)
                       .arg(QString::fromUtf8(kBestRule));
    } else {
        t.notes << QStringLiteral("best: none (no cell walked every walk)");
    }
    return t;
}

} // namespace zmp::experiment
