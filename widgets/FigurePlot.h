#pragma once
// An experiment's figure (experiment::FigureData) as a Qwt plot, and the files of a plot: PNG
// and SVG through PlotExport (QwtPlotRenderer), offscreen (docs/results.md).

#include "experiment/Figures.h"

#include <QSize>
#include <QString>

class QWidget;
class QwtPlot;

namespace zmp::widgets {

/// A plot of `figure`'s curves with a legend, owned by `parent`.
QwtPlot* makeFigurePlot(const experiment::FigureData& figure, QWidget* parent = nullptr);

/// Writes BASE.png and BASE.svg of `plot` at `size` pixels (each replaced whole or not at all).
/// Needs a QApplication (an offscreen one will do). False with *error saying why.
bool writePlotFiles(QwtPlot& plot, const QString& base, QSize size, QString* error = nullptr);

/// Writes BASE.png, BASE.svg and BASE.csv (the curves' numbers) of `figure`, BASE the folder
/// `dir` and the figure's file name. False with *error saying why.
bool writeFigure(const experiment::FigureData& figure, const QString& dir,
                 QString* error = nullptr);

} // namespace zmp::widgets
