// The live plots on a real walk of the simulated robot (lock-step MuJoCo, the whole protocol
// path), offscreen, in their default view: every plotted sample is on its axis's scale, and the
// torso is not a flat line (issue 13: the normalised view had 94 % of the ankle off its ±1.2
// scale and the torso a flat line). The oracle is the plots' own axes and curves as drawn,
// read through Qwt, against the samples' values.
#include "widgets/LivePlots.h"
#include "widgets/SampleHistory.h"

#include "tst_SimulatedWalk.h"

#include <QStandardPaths>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>

using namespace zmp;

namespace {

struct CurveScale {
    qsizetype samples = 0;  ///< samples inside the shown time window
    qsizetype offScale = 0; ///< of them, outside the y axis's interval
    double span = 0;        ///< the samples' y range over the axis's range
};

/// What curve `title` on any of `plots`' QwtPlots shows against its plot's axes.
CurveScale scaleOf(const QWidget& plots, const QString& title) {
    CurveScale c;
    for (QwtPlot* plot : plots.findChildren<QwtPlot*>()) {
        const QwtScaleDiv x = plot->axisScaleDiv(QwtPlot::xBottom);
        const QwtScaleDiv y = plot->axisScaleDiv(QwtPlot::yLeft);
        for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve)) {
            auto* curve = static_cast<QwtPlotCurve*>(item);
            if (curve->title().text() != title)
                continue;
            double lo = 1e300;
            double hi = -1e300;
            for (size_t i = 0; i < curve->dataSize(); ++i) {
                const QPointF p = curve->sample(i);
                if (!x.contains(p.x()))
                    continue;
                ++c.samples;
                c.offScale += y.contains(p.y()) ? 0 : 1;
                lo = std::min(lo, p.y());
                hi = std::max(hi, p.y());
            }
            c.span = c.samples ? (hi - lo) / y.range() : 0.0;
        }
    }
    return c;
}

} // namespace

class TestPlotScales : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everySampleOfAWalkIsOnScale() {
        widgets::SampleHistory history;
        const auto walk = test::walkSimulatedRobot(4, "proposed", 120000,
                                                   [&](const auto& s) { history.append(s); });
        QVERIFY(walk.walked);
        widgets::LivePlots plots(history, robot::paperRobot().normalisation);
        plots.resize(1000, 700);
        plots.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plots));
        plots.refresh();
        QStringList faults;
        // The measured curves must fill their axes; references and designs share them and must
        // be on them (the designed torso is upright: a flat line at 0 is what it is).
        const std::vector<std::pair<const char*, bool>> curves = {{"X_ZMP", true},
                                                                  {"X_ZMP reference", false},
                                                                  {"θ lateral", true},
                                                                  {"θ torso", true},
                                                                  {"θ torso designed", false},
                                                                  {"θ ankle", true},
                                                                  {"θ ankle designed", false}};
        for (const auto& [name, measured] : curves) {
            const CurveScale c = scaleOf(plots, QString::fromUtf8(name));
            const double off =
                c.samples ? 100.0 * static_cast<double>(c.offScale) / c.samples : 0.0;
            qInfo("%s: %lld samples shown, %lld off scale (%.1f %%), span %.1f %% of the axis",
                  name, static_cast<long long>(c.samples), static_cast<long long>(c.offScale), off,
                  100.0 * c.span);
            if (c.samples < 500)
                faults << QStringLiteral("%1: %2 samples shown").arg(name).arg(c.samples);
            if (c.offScale != 0)
                faults << QStringLiteral("%1: %2 % off scale").arg(name).arg(off);
            // Fitted, not lost in a scale made for another signal: the samples' range covers
            // at least a quarter of the axis.
            if (measured && c.span < 0.25)
                faults << QStringLiteral("%1: spans %2 % of its axis").arg(name).arg(100 * c.span);
        }
        QVERIFY2(faults.isEmpty(), qPrintable(faults.join(QStringLiteral("; "))));
    }
};

QTEST_MAIN(TestPlotScales)
#include "tst_PlotScales.moc"
