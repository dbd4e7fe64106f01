#pragma once

#include <QObject>
#include <QSize>
#include <QString>

#include <vector>

class QAction;
class QPainter;
class QRectF;
class QWidget;
class QwtPlot;

namespace zmp::widgets {

/// The plots as shown, stacked top to bottom in one picture, as PNG or SVG (QwtPlotRenderer):
/// File ▸ Export plots. The file is replaced whole or not at all (QSaveFile).
class PlotExport : public QObject {
    Q_OBJECT
public:
    static constexpr QSize kDefaultSize{1600, 1200};

    /// `parent` is the widget the file dialog belongs to.
    PlotExport(std::vector<QwtPlot*> plots, QWidget* parent);

    /// "Export plots…": asks for a file (without blocking: the window stays live) and writes it.
    QAction* action() const { return action_; }
    /// Writes `path`: SVG when it ends in .svg, PNG when in .png (else refused), `size` pixels.
    /// False with *error saying why.
    bool write(const QString& path, QSize size = kDefaultSize, QString* error = nullptr) const;

signals:
    void exported(const QString& path);
    void failed(const QString& path, const QString& why);

private:
    void chooseFile();
    void render(QPainter& painter, const QRectF& rect) const;

    std::vector<QwtPlot*> plots_;
    QWidget* parent_;
    QAction* action_;
};

} // namespace zmp::widgets
