#include "widgets/ChannelSeries.h"
#include "widgets/LivePlots.h"

#include "robot/DescriptionLoader.h"

#include <QCheckBox>
#include <QStandardPaths>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>

#include <cmath>

using namespace zmp::widgets;

namespace {

zmp::session::LoopSample sampleAt(double t) {
    zmp::session::LoopSample s;
    s.robotTime_s = t;
    s.xZmp_m = 0.047 * std::sin(t);
    s.xZmpRef_m = 0.02;
    s.thetaTorso_rad = 25.0 * M_PI / 180.0 * 0.5; // half the torso's scale
    return s;
}

} // namespace

class TestLivePlots : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void historyKeepsOnlyItsWindow() {
        SampleHistory history(2.0);
        for (int i = 0; i <= 500; ++i) {
            history.append(sampleAt(i * 0.01));
        }
        QVERIFY(history.at(0).robotTime_s >= 5.0 - 2.0 - 1e-9);
        QCOMPARE(history.latestTime(), 5.0);
        history.append(sampleAt(0.0)); // the robot's clock restarted: a new run
        QCOMPARE(history.size(), std::size_t{1});
    }

    void seriesShowsThePapersScaleOrPhysicalUnits() {
        SampleHistory history;
        history.append(sampleAt(M_PI / 2)); // x_zmp = X_S
        const Normalisation n =
            zmp::robot::paperRobot().normalisation; // the paper: X_S 47 mm, torso 25 deg
        ChannelSeries zmp(history, zmpChannels(n)[0], true);
        QCOMPARE(zmp.sample(0).y(), 1.0);
        zmp.setNormalised(false);
        QCOMPARE(zmp.sample(0).y(), 47.0); // mm
        ChannelSeries torso(history, angleChannels(n)[1], true);
        QVERIFY(std::abs(torso.sample(0).y() - 0.5) < 1e-12);
        torso.setNormalised(false);
        QVERIFY(std::abs(torso.sample(0).y() - 12.5) < 1e-12); // degrees
    }

    void replotsOnlyWhenTheHistoryChanged() {
        SampleHistory history(10.0);
        LivePlots plots(history, zmp::robot::paperRobot().normalisation);
        plots.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plots));
        const auto before = plots.replots();
        for (int i = 0; i < 100; ++i) {
            history.append(sampleAt(i * 0.01));
        }
        QTRY_VERIFY(plots.replots() > before); // the refresh timer picks the change up
        const auto afterData = plots.replots();
        plots.refresh();
        plots.refresh();
        QCOMPARE(plots.replots(), afterData); // nothing new: no redraw
        const auto div = plots.zmpPlot()->axisScaleDiv(QwtPlot::xBottom);
        QCOMPARE(div.upperBound(), 10.0); // the window, until the data passes it
    }

    void normalisedBoxSwitchesTheView() {
        SampleHistory history;
        history.append(sampleAt(M_PI / 2));
        LivePlots plots(history, zmp::robot::paperRobot().normalisation);
        plots.show();
        auto* box = plots.findChild<QCheckBox*>(QStringLiteral("normalisedBox"));
        QVERIFY(box && box->isChecked());
        box->setChecked(false);
        QVERIFY(!plots.normalised());
        const auto items = plots.zmpPlot()->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(items.size(), 2);
        const auto* curve = static_cast<QwtPlotCurve*>(items.first());
        QCOMPARE(curve->sample(0).y(), 47.0);
    }
};

QTEST_MAIN(TestLivePlots)
#include "tst_LivePlots.moc"
