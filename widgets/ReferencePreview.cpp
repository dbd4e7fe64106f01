#include "widgets/ReferencePreview.h"

#include "gait/Reference.h"
#include "loop/ReferencePlan.h"

#include <QLabel>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_text.h>

namespace zmp::widgets {
namespace {

QString number(double value, int decimals) {
    return QString::number(value, 'f', decimals);
}

} // namespace

ReferencePreview::ReferencePreview(const robot::RobotDescription& robot, QWidget* parent)
    : QWidget(parent)
    , robot_(robot) {
    setObjectName("referencePreview");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QwtText title(tr("Preview: two steps, pending over running"));
    QFont font = title.font();
    font.setPointSizeF(font.pointSizeF() * 0.9);
    font.setBold(true);
    title.setFont(font);
    plot_ = new QwtPlot(title, this);
    plot_->setObjectName("previewPlot");
    plot_->setAutoReplot(false);
    plot_->setFixedHeight(260); // readable, and the panel still scrolls in a 768 px screen
    plot_->setAxisTitle(QwtPlot::xBottom, tr("t (s)"));
    plot_->setAxisTitle(QwtPlot::yLeft, tr("x (m)"));
    plot_->insertLegend(new QwtLegend(plot_), QwtPlot::BottomLegend);
    auto* canvas = new QwtPlotCanvas(plot_); // raster canvas: works offscreen and everywhere
    plot_->setCanvas(canvas);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(200, 200, 200), 0, Qt::DotLine);
    grid->attach(plot_);
    const struct {
        const char* name;
        QColor colour;
    } looks[] = {{"X_ZMP_ref (pending)", QColor(220, 60, 40)},
                 {"X_CoM_ref (pending)", QColor(0, 90, 200)},
                 {"X_ZMP_ref (running)", QColor(220, 60, 40, 70)},
                 {"X_CoM_ref (running)", QColor(0, 90, 200, 70)}};
    for (const auto& look : looks) {
        auto* c = new QwtPlotCurve(tr(look.name));
        const bool running = look.colour.alpha() < 255;
        c->setPen(look.colour, running ? 3.0 : 1.5);
        c->setZ(running ? 10 : 20); // the running ones behind
        c->attach(plot_);
        curves_.push_back(c);
    }
    readout_ = new QLabel(this);
    readout_->setObjectName("previewReadout");
    readout_->setWordWrap(true);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    warning_ = new QLabel(this);
    warning_->setObjectName("previewWarning");
    warning_->setWordWrap(true);
    warning_->setStyleSheet(QStringLiteral("color: #b06000"));
    warning_->setVisible(false);
    layout->addWidget(plot_, 1);
    layout->addWidget(readout_);
    layout->addWidget(warning_);
}

std::vector<std::string> ReferencePreview::draw(const loop::ParameterModel& model,
                                                std::span<const double> values, Curve zmp,
                                                Curve com) {
    const gait::Reference reference(loop::referenceParameters(model, values, robot_));
    const gait::GaitClock& clock = reference.clock();
    const double from = clock.stepStart(0);
    const double span = clock.stepStart(2) - from;
    QVector<QPointF> zmpPoints;
    QVector<QPointF> comPoints;
    for (int i = 0; i < kSamples; ++i) {
        const double t = from + span * i / (kSamples - 1);
        const gait::ReferenceSample s = reference.at(t).world;
        zmpPoints.append({t, s.zmp});
        comPoints.append({t, s.com});
    }
    curve(zmp)->setSamples(zmpPoints);
    curve(com)->setSamples(comPoints);
    std::vector<std::string> warnings;
    for (const gait::ParameterProblem& w : reference.warnings()) {
        warnings.push_back(w.message);
    }
    return warnings;
}

void ReferencePreview::preview(const loop::ParameterSet& running, std::span<const double> pending) {
    try {
        draw(running.model(), running.values(), Curve::RunningZmp, Curve::RunningCom);
    } catch (const std::exception&) {
        // The running set was taken by the loop, so this cannot happen; draw nothing for it.
        curve(Curve::RunningZmp)->setSamples(QVector<QPointF>{});
        curve(Curve::RunningCom)->setSamples(QVector<QPointF>{});
    }
    problem_.clear();
    warnings_.clear();
    const loop::ParameterModel& model = running.model();
    const gait::ReferenceParameters r = loop::referenceParameters(model, pending, robot_);
    try {
        for (const std::string& w : draw(model, pending, Curve::PendingZmp, Curve::PendingCom)) {
            warnings_.append(QString::fromStdString(w));
        }
    } catch (const std::exception& e) {
        problem_ = QString::fromUtf8(e.what());
        curve(Curve::PendingZmp)->setSamples(QVector<QPointF>{});
        curve(Curve::PendingCom)->setSamples(QVector<QPointF>{});
    }
    const double doubleSupport = r.stepTime - r.swingTime;
    QString text = tr("T0 = %1 s · T_ds = %2 s · b = %3 m · H(T_s = %4 s) = %5 by the law")
                       .arg(number(r.stepTime, 3), number(doubleSupport, 3), number(r.halfFoot, 4),
                            number(r.swingTime, 2), number(r.hLaw(r.swingTime), 3));
    if (r.kind != gait::ReferenceKind::Proposed) {
        text += tr("; not used by this reference");
    } else if (r.constantH) {
        text += tr("; in use: the constant H = %1").arg(number(*r.constantH, 3));
    }
    readout_->setText(text);
    const QStringList shown = problem_.isEmpty() ? warnings_ : QStringList{problem_};
    warning_->setText(shown.join(QStringLiteral("\n")));
    warning_->setStyleSheet(problem_.isEmpty() ? QStringLiteral("color: #b06000")
                                               : QStringLiteral("color: #c02020"));
    warning_->setVisible(!shown.isEmpty());
    plot_->replot();
}

QString ReferencePreview::readout() const {
    return readout_->text();
}

std::vector<QPointF> ReferencePreview::points(Curve c) const {
    std::vector<QPointF> result;
    const QwtSeriesData<QPointF>* series = curve(c)->data();
    for (size_t i = 0; i < series->size(); ++i) {
        result.push_back(series->sample(i));
    }
    return result;
}

} // namespace zmp::widgets
