#include "widgets/PlotExport.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

namespace zmp::widgets {

PlotExport::PlotExport(std::vector<QwtPlot*> plots, QWidget* parent)
    : QObject(parent)
    , plots_(std::move(plots))
    , parent_(parent)
    , action_(new QAction(tr("&Export plots…"), this)) {
    action_->setObjectName("actionExportPlots");
    action_->setToolTip(tr("Save the plots as shown as a PNG image or an SVG drawing"));
    connect(action_, &QAction::triggered, this, &PlotExport::chooseFile);
}

void PlotExport::render(QPainter& painter, const QRectF& rect) const {
    // Each plot keeps its share of the height it has on the screen.
    double total = 0;
    for (const QwtPlot* plot : plots_) {
        total += std::max(plot->height(), 1);
    }
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame);
    double top = rect.top();
    for (QwtPlot* plot : plots_) {
        const double h = rect.height() * std::max(plot->height(), 1) / total;
        renderer.render(plot, &painter, QRectF(rect.left(), top, rect.width(), h));
        top += h;
    }
}

bool PlotExport::write(const QString& path, QSize size, QString* error) const {
    const auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QStringLiteral("png") && suffix != QStringLiteral("svg"))
        return fail(tr("%1: the file must end in .png or .svg").arg(path));
    if (size.isEmpty())
        return fail(tr("%1: an empty picture").arg(path));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(tr("%1: %2").arg(path, file.errorString()));
    const QRectF rect(QPointF(0, 0), QSizeF(size));
    if (suffix == QStringLiteral("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(rect);
        svg.setTitle(tr("ZMP Console plots"));
        QPainter painter(&svg);
        render(painter, rect);
    } else {
        QImage image(size, QImage::Format_RGB32);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            render(painter, rect);
        }
        if (!image.save(&file, "PNG"))
            return fail(tr("%1: the PNG could not be written").arg(path));
    }
    if (!file.commit())
        return fail(tr("%1: %2").arg(path, file.errorString()));
    return true;
}

void PlotExport::chooseFile() {
    auto* dialog = new QFileDialog(parent_, tr("Export plots"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setNameFilters({tr("PNG image (*.png)"), tr("SVG drawing (*.svg)")});
    connect(dialog, &QFileDialog::fileSelected, this, [this, dialog](const QString& chosen) {
        QString path = chosen;
        if (QFileInfo(path).suffix().isEmpty()) {
            path += dialog->selectedNameFilter().contains(QStringLiteral("svg"))
                        ? QStringLiteral(".svg")
                        : QStringLiteral(".png");
        }
        QString why;
        if (write(path, PlotExport::kDefaultSize, &why))
            emit exported(path);
        else
            emit failed(path, why);
    });
    // Not modal (open() would be window-modal and keep the emergency stop's button out of reach;
    // widgets/FileChooser.h): this one reads its name filter when a file is chosen.
    dialog->setWindowModality(Qt::NonModal);
    dialog->show();
}

} // namespace zmp::widgets
