#include "Table1.h"

#include "ExperimentError.h"
#include "ExperimentLimits.h"
#include "PaperValues.h"

#include "estimation/HLawFit.h"
#include "estimation/SwingEstimate.h"
#include "loop/BalanceParameters.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"

#include <cmath>

namespace zmp::experiment {

namespace {

/// Eqs. 9-10 on the single-support samples of the walking steps of a recorded session, X_S the
/// robot's (its normalisation). Throws estimation::EstimationError when there are none.
estimation::SwingEstimate swingEstimateOf(const std::string& sessionPath, double xs) {
    session::SessionReader reader(sessionPath);
    std::vector<estimation::SwingSample> swing;
    reader.forEachSample(session::SampleRange::all(), [&](const session::LoopSample& s) {
        if (session::isWalkingState(s.state) && s.phase == session::SupportPhase::Single) {
            swing.push_back({s.step, s.xZmp_m});
        }
    });
    return estimation::estimateSwing(swing, xs);
}

} // namespace

void checkSwingTimes(const std::vector<double>& swingTimes) {
    const NumberLimit& limit = kSwingTimeLimit;
    for (double t : swingTimes) {
        if (!std::isfinite(t) || t < limit.min || t > limit.max) {
            throw ExperimentUsageError("--swing-times: '" + labelNumber(t) +
                                       "' is not a swing time in [" + labelNumber(limit.min) +
                                       ", " + labelNumber(limit.max) + "] s");
        }
    }
}

std::vector<double> parseSwingTimes(const QString& text) {
    std::vector<double> times;
    for (const QString& item : text.split(',')) {
        bool ok = false;
        const double t = item.trimmed().toDouble(&ok);
        if (!ok) {
            throw ExperimentUsageError(
                "--swing-times: '" + item.left(40).toStdString() + "' is not a swing time in [" +
                labelNumber(kSwingTimeLimit.min) + ", " + labelNumber(kSwingTimeLimit.max) + "] s");
        }
        times.push_back(t);
    }
    checkSwingTimes(times); // the range is the experiment's rule
    return times;
}

Table1Result runTable1(Experiment& experiment, const Table1Spec& spec) {
    checkSwingTimes(spec.swingTimes);
    const auto& seeds = experiment.setup().seeds;
    const double xs = experiment.setup().robot.normalisation.xZmpM;
    Table1Result out;
    out.spec = spec;
    out.gaitKind = experiment.gaitKind();
    out.steps = experiment.setup().steps;
    out.seeds = seeds.size();

    std::vector<WalkJob> jobs;
    for (double t : spec.swingTimes) {
        out.rows.push_back({t, {}, {}, 0, {}});
        const loop::ParameterSet parameters =
            experiment.defaults()
                .with(loop::param::kStepLength, spec.stepLength_m)
                .with(loop::param::kSwingTime, t)
                .withChoice(loop::param::kReference, spec.reference)
                .withChoice(loop::param::kController, spec.controller);
        for (std::uint64_t seed : seeds) {
            jobs.push_back({parameters, seed,
                            "table1-B" + labelNumber(spec.stepLength_m) + "-Ts" + labelNumber(t) +
                                "-" + spec.reference + "-" + spec.controller + "-seed" +
                                std::to_string(seed)});
        }
    }
    const std::vector<WalkRecord> records = experiment.run(jobs);

    for (std::size_t i = 0; i < records.size(); ++i) {
        const WalkRecord& w = records[i];
        Table1Row& row = out.rows[i / seeds.size()];
        if (!w.ran) {
            continue;
        }
        ++row.walks;
        QJsonObject walk{{"seed", static_cast<qint64>(jobs[i].seed)},
                         {"ended", loop::machineName(w.outcome())},
                         {"steps_done", w.result.stepsDone()}};
        if (w.recorded) {
            walk.insert("session", experiment.sessionJson(jobs[i].label));
        }
        // α_e and H_e only of a walk that walked every step (eqs. 9-10 are over n steps).
        if (w.recorded && w.walked()) {
            try {
                const auto e = swingEstimateOf(experiment.sessionPath(jobs[i].label), xs);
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

    // Eq. 11: the line through the mean H_e of each swing time.
    std::vector<estimation::HPoint> points;
    for (const Table1Row& row : out.rows) {
        if (!row.h.empty()) {
            points.push_back({row.swingTime_s, spreadOf(row.h).mean});
        }
    }
    out.lawText = QStringLiteral("not fitted: fewer than two swing times with H_e");
    try {
        if (points.size() >= 2) {
            const auto fit = estimation::fitHLaw(points);
            out.law = QJsonObject{{"slope_per_s", fit.law.slope},
                                  {"intercept", fit.law.intercept},
                                  {"residual_rms", fit.residualRms},
                                  {"points", fit.points}};
            out.lawText = QString("H_e(T_s) = %1·T_s + %2")
                              .arg(fit.law.slope, 0, 'f', 3)
                              .arg(fit.law.intercept, 0, 'f', 3);
        }
    } catch (const std::exception& e) {
        out.lawText = QStringLiteral("not fitted: ") + QString::fromUtf8(e.what());
        out.law = QJsonObject{{"error", QString::fromUtf8(e.what())}};
    }
    for (const Table1Row& row : out.rows) {
        out.allAlpha.insert(out.allAlpha.end(), row.alpha.begin(), row.alpha.end());
    }
    return out;
}

QJsonObject Table1Result::toJson(const QJsonObject& header) const {
    QJsonArray list;
    for (const Table1Row& row : rows) {
        const auto p = paper::table1At(row.swingTime_s);
        list.append(QJsonObject{
            {"swing_time_s", row.swingTime_s},
            {"walks", row.walks},
            {"alpha_e", experiment::toJson(spreadOf(row.alpha))},
            {"h_e", experiment::toJson(spreadOf(row.h))},
            {"paper",
             p ? QJsonValue(QJsonObject{{"alpha_e", p->alphaE}, {"h_e", p->hE}}) : QJsonValue()},
            {"per_walk", row.walkList},
        });
    }
    QJsonObject o = header;
    o.insert("step_length_m", spec.stepLength_m);
    o.insert("controller", QString::fromStdString(spec.controller));
    o.insert("reference", QString::fromStdString(spec.reference));
    o.insert("rows", list);
    o.insert("alpha_e", experiment::toJson(spreadOf(allAlpha)));
    o.insert("h_law", law);
    o.insert("paper", QJsonObject{{"alpha_e", paper::kAlphaE},
                                  {"h_law", QJsonObject{{"slope_per_s", paper::kHSlope},
                                                        {"intercept", paper::kHIntercept}}}});
    return o;
}

TextTable Table1Result::table() const {
    TextTable t;
    t.title =
        QString("Table 1 on the simulated robot: %1 gait, B %2 m, %3 steps a walk, "
                "controller %4, reference %5, seeds 1-%6; mean ± sd over the walks that "
                "walked")
            .arg(gaitKind)
            .arg(spec.stepLength_m)
            .arg(steps)
            .arg(QString::fromStdString(spec.controller), QString::fromStdString(spec.reference))
            .arg(seeds);
    t.columns = {"T_s (s)", "walked", "alpha_e", "H_e", "paper a_e", "paper H_e"};
    for (const Table1Row& row : rows) {
        const auto p = paper::table1At(row.swingTime_s);
        t.rows.push_back(
            {QString::number(row.swingTime_s), QString("%1/%2").arg(row.h.size()).arg(row.walks),
             spreadText(spreadOf(row.alpha), 3), spreadText(spreadOf(row.h), 3),
             p ? QString::number(p->alphaE) : QString(), p ? QString::number(p->hE) : QString()});
    }
    t.notes << QString("alpha_e over all walks: %1 (paper: %2)")
                   .arg(spreadText(spreadOf(allAlpha), 3))
                   .arg(paper::kAlphaE);
    t.notes << QString("H law (eq. 11): %1 (paper: H_e(T_s) = %2·T_s + %3)")
                   .arg(lawText)
                   .arg(paper::kHSlope)
                   .arg(paper::kHIntercept);
    return t;
}

} // namespace zmp::experiment
