#pragma once
// The tuning sweep: the proposed reference (eqs. 7-8) with a constant H walked on the twin over
// a grid of α and H, XN_RMS and NM_RMS (eqs. 12-13) per cell, and the best cell, so that an
// operator finds α and H for a new gait before trying it on the robot (docs/results.md).

#include "Experiment.h"
#include "GridAxis.h"
#include "Spread.h"
#include "TextTable.h"

#include <QJsonArray>
#include <QJsonObject>

#include <optional>
#include <string>
#include <vector>

namespace zmp::experiment {

struct SweepSpec {
    GridAxis alpha{0, 0.25, 6};
    GridAxis h{0.2, 0.7, 6};
    double stepLength_m = 0.07;
    double swingTime_s = 2.0;
    std::string controller = "svr";
};

/// How a cell's walks went: all walked; one fell (the cell is marked fallen, never best); one
/// ended otherwise (lost link, timed out, refused); or cancelled before all were walked.
enum class CellState { Walked, Fell, NotWalked, Cancelled };
const char* cellStateName(CellState s);

struct SweepCell {
    double alpha = 0;
    double h = 0;
    std::vector<double> xn; ///< of the walks that walked
    std::vector<double> nm;
    int walks = 0; ///< walks that ran
    CellState state = CellState::Walked;
    QJsonArray walkList;
};

struct SweepResult {
    SweepSpec spec;
    /// Row-major: α index i, H index j at i * h.count + j.
    std::vector<SweepCell> cells;
    /// The best cell: the lowest mean XN_RMS among the cells whose every walk walked (ties: the
    /// lower NM_RMS, then the first in the grid); none when no cell walked.
    std::optional<std::size_t> best;
    QString gaitKind;
    int steps = 0;
    std::size_t seeds = 0;

    const SweepCell& at(int alphaIndex, int hIndex) const {
        return cells[static_cast<std::size_t>(alphaIndex * spec.h.count + hIndex)];
    }
    QJsonObject toJson(const QJsonObject& header) const;
    TextTable table() const;
};

/// The rule best is chosen by, said in the text and the JSON.
inline constexpr const char* kBestRule =
    "lowest mean XN_RMS among the cells whose every walk walked; ties: lower NM_RMS, then the "
    "first in the grid";

/// The best of `cells` by kBestRule; none when no cell walked every walk.
std::optional<std::size_t> bestCellOf(const std::vector<SweepCell>& cells);

/// Throws ExperimentIoError as Experiment::run().
SweepResult runSweep(Experiment& experiment, const SweepSpec& spec);

} // namespace zmp::experiment
