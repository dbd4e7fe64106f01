#pragma once
// The sweep's grid as a heat map (Qwt): XN_RMS of each cell by α and H, fallen cells grey and
// marked, the best cell outlined; in the Experiments window and written as PNG and SVG by
// zmpctl experiment sweep --output (docs/results.md).

#include "experiment/Sweep.h"

#include <QString>

class QWidget;
class QwtPlot;

namespace zmp::widgets {

/// A plot of `result`'s grid, owned by `parent`.
QwtPlot* makeSweepHeatMap(const experiment::SweepResult& result, QWidget* parent = nullptr);

/// Writes BASE.png and BASE.svg (each replaced whole or not at all). Needs a QApplication (an
/// offscreen one will do). False with *error saying why.
bool writeSweepHeatMap(const experiment::SweepResult& result, const QString& base,
                       QString* error = nullptr);

} // namespace zmp::widgets
