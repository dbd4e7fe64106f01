#include "widgets/FigurePlot.h"

#include "widgets/PlotExport.h"

#include <QDir>
#include <QPen>
#include <QSaveFile>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>

#include <algorithm>
#include <array>
#include <memory>

namespace zmp::widgets {

namespace {

// Distinct on white and in grey print (a colour-blind-safe set).
constexpr std::array<QRgb, 7> kColours{0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                       0xE69F00, 0x56B4E9, 0x000000};

} // namespace

QwtPlot* makeFigurePlot(const experiment::FigureData& figure, QWidget* parent) {
    auto* plot = new QwtPlot(parent);
    plot->setObjectName(figure.file);
    plot->setCanvasBackground(Qt::white);
    plot->setTitle(figure.title);
    plot->setAxisTitle(QwtPlot::xBottom, figure.xTitle);
    plot->setAxisTitle(QwtPlot::yLeft, figure.yTitle);
    plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QPen(QColor(220, 220, 220), 0));
    grid->attach(plot);
    for (std::size_t i = 0; i < figure.curves.size(); ++i) {
        const auto& c = figure.curves[i];
        auto* curve = new QwtPlotCurve(c.name);
        curve->setPen(QPen(QColor(kColours[i % kColours.size()]), 1.5));
        curve->setRenderHint(QwtPlotItem::RenderAntialiased);
        curve->setSamples(c.x.data(), c.y.data(),
                          static_cast<int>(std::min(c.x.size(), c.y.size())));
        curve->attach(plot);
    }
    plot->replot();
    return plot;
}

bool writePlotFiles(QwtPlot& plot, const QString& base, QSize size, QString* error) {
    plot.resize(size);
    const PlotExport out({&plot}, nullptr);
    return out.write(base + ".png", size, error) && out.write(base + ".svg", size, error);
}

bool writeFigure(const experiment::FigureData& figure, const QString& dir, QString* error) {
    const QString base = QDir(dir).filePath(figure.file);
    std::unique_ptr<QwtPlot> plot(makeFigurePlot(figure));
    if (!writePlotFiles(*plot, base, QSize(1200, 800), error)) {
        return false;
    }
    QSaveFile csv(base + ".csv");
    if (!csv.open(QIODevice::WriteOnly) || csv.write(figure.csv().toUtf8()) < 0 || !csv.commit()) {
        if (error) {
            *error = base + ".csv: " + csv.errorString();
        }
        return false;
    }
    return true;
}

} // namespace zmp::widgets
