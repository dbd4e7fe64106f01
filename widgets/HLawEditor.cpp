#include "widgets/HLawEditor.h"

#include "estimation/EstimationError.h"
#include "gait/HLaw.h"
#include "widgets/DecimalText.h"
#include "widgets/ParameterPanel.h"
#include "widgets/SessionEstimateText.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace zmp::widgets {
namespace {

// Labels naming the sessions on the plot up to this many points; past it the table names them
// (a cloud of labels names nothing).
constexpr std::size_t kLabelledPoints = 20;

QString lawText(const gait::LinearHLaw& law) {
    return QStringLiteral("H = %1·T_s %2 %3")
        .arg(law.slope, 0, 'f', 3)
        .arg(law.intercept < 0 ? QLatin1Char('-') : QLatin1Char('+'))
        .arg(std::abs(law.intercept), 0, 'f', 3);
}

QwtPlotCurve* pointCurve(const QString& title, QwtSymbol::Style style, const QColor& colour) {
    auto* c = new QwtPlotCurve(title);
    c->setStyle(QwtPlotCurve::NoCurve);
    c->setSymbol(new QwtSymbol(style, QBrush(colour), QPen(colour, 1.5), QSize(9, 9)));
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol);
    c->setZ(30);
    return c;
}

QwtPlotCurve* lineCurve(const QString& title, const QColor& colour, Qt::PenStyle style) {
    auto* c = new QwtPlotCurve(title);
    c->setPen(colour, 1.5, style);
    c->setLegendAttribute(QwtPlotCurve::LegendShowLine);
    c->setZ(20);
    return c;
}

} // namespace

HLawEditor::HLawEditor(ParameterPanel& parameters, QWidget* parent)
    : SessionAnalysisDialog(QStringLiteral("hlaw"), tr("H law"), parent)
    , parameters_(parameters) {
    QVBoxLayout* layout = content();

    plot_ = new QwtPlot(this);
    plot_->setObjectName("hlawPlot");
    plot_->setAutoReplot(false);
    plot_->setCanvas(new QwtPlotCanvas(plot_)); // raster canvas: works offscreen too
    plot_->setAxisTitle(QwtPlot::xBottom, tr("T_s (s)"));
    plot_->setAxisTitle(QwtPlot::yLeft, tr("H"));
    plot_->insertLegend(new QwtLegend(plot_), QwtPlot::BottomLegend);
    plot_->setMinimumHeight(220);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(200, 200, 200), 0, Qt::DotLine);
    grid->attach(plot_);
    curves_ = {pointCurve(tr("H_e of a session (fitted)"), QwtSymbol::Ellipse, QColor(0, 90, 200)),
               pointCurve(tr("left out (see the table)"), QwtSymbol::XCross, QColor(200, 30, 30)),
               lineCurve(tr("fitted line"), QColor(0, 90, 200), Qt::SolidLine),
               lineCurve(tr("paper, eq. 11: %1").arg(lawText(gait::LinearHLaw{})),
                         QColor(120, 120, 120), Qt::DashLine)};
    for (QwtPlotCurve* c : curves_) {
        c->attach(plot_);
    }
    residuals_ = new QwtPlotIntervalCurve(tr("residuals"));
    residuals_->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto* bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
    bar->setPen(QPen(QColor(0, 90, 200, 150), 1.0));
    bar->setWidth(5);
    residuals_->setSymbol(bar);
    residuals_->setZ(25);
    residuals_->attach(plot_);

    table_ = new QTableWidget(0, NoteColumn + 1, this);
    table_->setObjectName("hlawTable");
    table_->setHorizontalHeaderLabels({tr("Session"), tr("T_s (s)"), tr("H_e"), tr("Line's H"),
                                       tr("Residual"), tr("Used / why left out")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(plot_);
    split->addWidget(table_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    summary_ = new QLabel(this);
    summary_->setObjectName("hlawSummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(summary_);
    apply_ = finish(tr("Apply to pending"),
                    tr("Put the fitted slope and intercept into the pending parameters; Apply "
                       "in the parameter panel sends them"));
    connect(apply_, &QPushButton::clicked, this, &HLawEditor::apply);
    resize(820, 640);
    setEstimates({});
}

void HLawEditor::setReading(const QStringList& paths) {
    setEstimates({});
    showReading(paths);
}

void HLawEditor::setEstimates(session::SessionEstimates estimates) {
    estimates_ = std::move(estimates);
    setMessage({});
    setSources(estimates_.entries().empty()
                   ? tr("No sessions chosen.")
                   : tr("%n session(s): %1", nullptr, static_cast<int>(estimates_.entries().size()))
                         .arg(sessionNames(estimates_.entries())));
    fitPoints();
    fillTable();
    draw();
    summary_->setText(summary());
    apply_->setEnabled(fit_.has_value());
}

void HLawEditor::fitPoints() {
    fit_.reset();
    fitProblem_.clear();
    const auto results = estimates_.results();
    const session::HLawPoints points = session::hLawPoints(results);
    try {
        fit_ = estimation::fitHLaw(points.points); // eq. 11's form, as zmpctl hlaw
    } catch (const estimation::EstimationError& e) {
        fitProblem_ = points.points.size() < 2
                          ? tr("%n point(s) to fit: a line needs two swing times at least", nullptr,
                               static_cast<int>(points.points.size()))
                          : QString::fromUtf8(e.what());
    }
}

void HLawEditor::fillTable() {
    const auto& entries = estimates_.entries();
    table_->setRowCount(static_cast<int>(entries.size()));
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const int row = static_cast<int>(i);
        auto cell = [&](int column, const QString& text, const QString& tip = {}) {
            auto* item = new QTableWidgetItem(text);
            item->setToolTip(tip.isEmpty() ? text : tip);
            table_->setItem(row, column, item);
        };
        const auto& e = entries[i];
        cell(SessionColumn, fileName(e.path), QString::fromStdString(e.path));
        if (!e.result) {
            cell(NoteColumn, tr("left out: %1").arg(QString::fromStdString(e.error)));
            continue;
        }
        const auto ts = e.result->swingTime_s();
        const double h = e.result->estimate.hE;
        cell(SwingTimeColumn, ts ? QString::number(*ts, 'f', 2) : QString());
        cell(HColumn, decimalText(h, 4), QString::number(h, 'g', 17));
        const std::string why = e.result->hLawExclusion();
        if (!why.empty()) {
            cell(NoteColumn, tr("left out: %1").arg(QString::fromStdString(why)));
            continue;
        }
        cell(NoteColumn, tr("used"));
        if (fit_) {
            const double line = fit_->law.line(*ts);
            cell(FittedColumn, decimalText(line, 4));
            cell(ResidualColumn, decimalText(h - line, 4), QString::number(h - line, 'g', 17));
        }
    }
    table_->resizeColumnsToContents();
}

void HLawEditor::draw() {
    for (QwtPlotMarker* m : labels_) {
        m->detach();
        delete m;
    }
    labels_.clear();
    QVector<QPointF> used;
    QVector<QPointF> leftOut;
    QVector<QwtIntervalSample> bars;
    double tMin = gait::LinearHLaw{}.validFromSwingTime; // the paper's measured span
    double tMax = 2.4;
    for (const session::SessionEstimate* e : estimates_.results()) {
        const auto ts = e->swingTime_s();
        if (!ts) {
            continue; // no one T_s: no place on this axis (the table says so)
        }
        const QPointF p(*ts, e->estimate.hE);
        tMin = std::min(tMin, *ts);
        tMax = std::max(tMax, *ts);
        if (e->hLawExclusion().empty()) {
            used << p;
            if (fit_) {
                const double line = fit_->law.line(*ts);
                bars << QwtIntervalSample(*ts, std::min(line, p.y()), std::max(line, p.y()));
            }
        } else {
            leftOut << p;
        }
        if (labels_.size() < kLabelledPoints) {
            auto* label = new QwtPlotMarker;
            QwtText text(fileName(e->path));
            QFont font = text.font();
            font.setPointSizeF(font.pointSizeF() * 0.85);
            text.setFont(font);
            label->setLabel(text);
            label->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
            label->setValue(p);
            label->setZ(40);
            label->attach(plot_);
            labels_.push_back(label);
        }
    }
    curve(Series::Fitted)->setSamples(used);
    curve(Series::LeftOut)->setSamples(leftOut);
    residuals_->setSamples(bars);
    const double pad = 0.1 * (tMax - tMin);
    const double x0 = tMin - pad;
    const double x1 = tMax + pad;
    const auto lineOf = [&](const gait::LinearHLaw& law) {
        return QVector<QPointF>{{x0, law.line(x0)}, {x1, law.line(x1)}};
    };
    curve(Series::Line)->setSamples(fit_ ? lineOf(fit_->law) : QVector<QPointF>{});
    curve(Series::Line)
        ->setTitle(fit_ ? tr("fitted: %1").arg(lawText(fit_->law)) : tr("fitted line (none)"));
    curve(Series::PaperLine)->setSamples(lineOf(gait::LinearHLaw{}));
    plot_->replot();
}

QString HLawEditor::summary() const {
    if (!fit_) {
        return fitProblem_.isEmpty() ? QString() : tr("No line: %1.").arg(fitProblem_);
    }
    const gait::LinearHLaw paper;
    return tr("Fitted by least squares: %1 (slope %2 1/s, intercept %3), residual RMS %4 over "
              "%n point(s); the paper's (eq. 11): %5.",
              nullptr, fit_->points)
        .arg(lawText(fit_->law))
        .arg(fit_->law.slope, 0, 'g', 6)
        .arg(fit_->law.intercept, 0, 'g', 6)
        .arg(fit_->residualRms, 0, 'g', 3)
        .arg(lawText(paper));
}

std::vector<QPointF> HLawEditor::points(Series series) const {
    const QwtSeriesData<QPointF>* samples = curve(series)->data();
    std::vector<QPointF> out;
    for (std::size_t i = 0; i < samples->size(); ++i) {
        out.push_back(samples->sample(i));
    }
    return out;
}

std::size_t HLawEditor::residualBars() const {
    return residuals_->dataSize();
}

QStringList HLawEditor::pointLabels() const {
    QStringList out;
    for (const QwtPlotMarker* m : labels_) {
        out << m->label().text();
    }
    return out;
}

bool HLawEditor::apply() {
    if (!fit_) {
        setMessage(tr("Nothing to apply: %1").arg(fitProblem_));
        return false;
    }
    return putPending(parameters_, session::withHLaw(parameters_.pendingSet(), fit_->law));
}

} // namespace zmp::widgets
