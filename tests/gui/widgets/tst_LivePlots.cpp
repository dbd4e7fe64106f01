// The live plots offscreen (issue 13, "plots that read like an instrument"): the history they
// read (bounded, continued across a new run, its support phases), the channels (the designed
// angles taken back from the command), the shared time axis, pause, zoom and the wheel, the
// cursor's reading, the time window, the operator's choices, the shading, and the export.
#include "tst_ImageInk.h"
#include "widgets/ChannelSeries.h"
#include "widgets/LivePlots.h"
#include "widgets/LivePlotsCurve.h"
#include "widgets/PlotCursor.h"
#include "widgets/PlotExport.h"

#include "robot/DescriptionLoader.h"
#include "robot/Topology.h"

#include <QCheckBox>
#include <QImage>
#include <QPushButton>
#include <QSet>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <QXmlStreamReader>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <cmath>
#include <functional>
#include <map>

using namespace zmp::widgets;
using zmp::session::LoopState;
using zmp::session::SupportPhase;

namespace {

zmp::session::LoopSample sampleAt(double t) {
    zmp::session::LoopSample s;
    s.robotTime_s = t;
    s.xZmp_m = 0.047 * std::sin(t);
    s.xZmpRef_m = 0.02;
    s.thetaTorso_rad = 25.0 * M_PI / 180.0 * 0.5; // half the torso's scale
    return s;
}

/// A walk's samples at 100 Hz: step k from k-1 s to k s, its first 0.2 s in double support.
zmp::session::LoopSample walkingAt(double t) {
    zmp::session::LoopSample s = sampleAt(t);
    s.state = LoopState::Walking;
    s.step = 1 + static_cast<int>(std::floor(t + 1e-9));
    s.phase = t - std::floor(t + 1e-9) < 0.2 - 1e-9 ? SupportPhase::Double : SupportPhase::Single;
    return s;
}

void fill(SampleHistory& history, double from, double to, bool walking = false) {
    for (int i = static_cast<int>(std::lround(from * 100)); i <= std::lround(to * 100); ++i) {
        history.append(walking ? walkingAt(i * 0.01) : sampleAt(i * 0.01));
    }
}

QwtScaleDiv timeAxis(const QwtPlot* plot) {
    return plot->axisScaleDiv(QwtPlot::xBottom);
}

/// The mean colour of a 7x7 patch of `image` around (x, y).
QColor patch(const QImage& image, int x, int y) {
    int r = 0, g = 0, b = 0, n = 0;
    for (int dx = -3; dx <= 3; ++dx) {
        for (int dy = -3; dy <= 3; ++dy) {
            const QColor c = image.pixelColor(x + dx, y + dy);
            r += c.red();
            g += c.green();
            b += c.blue();
            ++n;
        }
    }
    return {r / n, g / n, b / n};
}

/// 60 s at 100 Hz of sampleAt() with uniform noise of `amplitude_m` on X_ZMP (a fixed
/// sequence from `seed`), each sample then changed by `change` when there is one.
void fillNoisy(SampleHistory& history, std::uint32_t seed, double amplitude_m,
               const std::function<void(int, zmp::session::LoopSample&)>& change = {}) {
    for (int i = 0; i <= 6000; ++i) {
        zmp::session::LoopSample s = sampleAt(i * 0.01);
        seed = seed * 1664525u + 1013904223u;
        s.xZmp_m += amplitude_m * (static_cast<double>(seed >> 8) / double(1u << 24) - 0.5);
        if (change)
            change(i, s);
        history.append(s);
    }
}

struct ShownPlots {
    explicit ShownPlots(const SampleHistory& history)
        : plots(history, zmp::robot::paperRobot().normalisation) {
        plots.resize(1000, 700);
        plots.show();
    }
    /// Waits until shown, fills `history` up to `to` s and replots; false if never shown.
    bool filled(SampleHistory& history, double to, bool walking = false) {
        if (!QTest::qWaitForWindowExposed(&plots))
            return false;
        fill(history, 0, to, walking);
        plots.refresh();
        return true;
    }
    LivePlots plots;
};

} // namespace

class TestLivePlots : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void historyIsBoundedByTimeAndCount() {
        SampleHistory byTime(2.0);
        fill(byTime, 0, 5);
        QVERIFY(byTime.time(0) >= 5.0 - 2.0 - 1e-9);
        QCOMPARE(byTime.latestTime(), 5.0);
        SampleHistory byCount(600.0, 100);
        fill(byCount, 0, 5);
        QCOMPARE(byCount.size(), std::size_t{100});
        QCOMPARE(byCount.latestTime(), 5.0);
        // The console's: 10 min at 100 Hz.
        SampleHistory console;
        QCOMPARE(console.capacity(), std::size_t{60000});
        QCOMPARE(console.duration(), 600.0);
        fill(console, 0, 610);
        QVERIFY(console.size() <= 60000);
        QVERIFY(console.earliestTime() >= 610.0 - 600.0 - 1e-9);
    }

    void historyGoesOnAcrossANewRun() {
        SampleHistory history;
        fill(history, 0, 5);
        const std::size_t before = history.size();
        history.append(sampleAt(0.0)); // the robot's clock restarted: reconnected
        history.append(sampleAt(0.01));
        QCOMPARE(history.size(), before + 2); // kept, not cleared
        QCOMPARE(history.runBreaks().size(), std::size_t{1});
        QVERIFY(std::abs(history.time(before) - 5.01) < 1e-9); // one period after the last
        QVERIFY(std::abs(history.latestTime() - 5.02) < 1e-9);
        QCOMPARE(history.at(before).robotTime_s, 0.0); // the sample itself as it came
        history.clear();
        QVERIFY(history.empty());
        QVERIFY(history.runBreaks().empty());
    }

    void historyKeepsTheWalksSupportPhases() {
        SampleHistory history;
        fill(history, 0, 0.5); // standing: no phase
        history.clear();
        fill(history, 0, 1.99, true);
        history.append(sampleAt(2.0)); // standing again
        const auto& phases = history.phases();
        // step 1: double [0, 0.2), single to 1; step 2: double, single to 1.99
        QCOMPARE(phases.size(), std::size_t{4});
        QCOMPARE(phases[0].step, 1);
        QCOMPARE(phases[0].phase, SupportPhase::Double);
        QCOMPARE(phases[1].phase, SupportPhase::Single);
        QVERIFY(std::abs(phases[1].begin_s - 0.19) < 1e-9); // no gap: where the last ended
        QCOMPARE(phases[2].step, 2);
        QCOMPARE(phases[2].phase, SupportPhase::Double);
        QVERIFY(std::abs(phases[3].end_s - 1.99) < 1e-9);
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
        ChannelSeries torso(history, torsoChannels(n)[0], true);
        QVERIFY(std::abs(torso.sample(0).y() - 0.5) < 1e-12);
        torso.setNormalised(false);
        QVERIFY(std::abs(torso.sample(0).y() - 12.5) < 1e-12); // degrees
    }

    void designedAnglesAreTheCommandLessTheCorrections() {
        using zmp::robot::Side;
        for (Side side : {Side::Left, Side::Right}) {
            // The design: hip 0.3, knee -0.5, ankle 0.1 on the support leg.
            const auto leg = zmp::robot::leg(side);
            zmp::session::LoopSample s;
            s.supportFoot =
                side == Side::Left ? zmp::session::Foot::Left : zmp::session::Foot::Right;
            s.torsoCorrection_rad = 0.03;
            s.ankleCorrection_rad = 0.02;
            s.jointCommand_rad[zmp::robot::index(leg.hip)] = 0.3 + 0.03;
            s.jointCommand_rad[zmp::robot::index(leg.knee)] = -0.5;
            s.jointCommand_rad[zmp::robot::index(leg.ankle)] = 0.1 + 0.02;
            // torso = -(hip + knee + ankle) = 0.1 (docs/gait.md's angle convention)
            QVERIFY(std::abs(designedTorsoPitch(s) - 0.1) < 1e-12);
            QVERIFY(std::abs(designedSupportAnkle(s) - 0.1) < 1e-12);
        }
    }

    void seriesHandsQwtOnlyItsWindow() {
        SampleHistory history;
        fill(history, 0, 100);
        ChannelSeries s(history, zmpChannels(zmp::robot::paperRobot().normalisation)[0], false);
        s.setTimeWindow(10.0, 20.0);
        QCOMPARE(s.size(), std::size_t{1001 + 2}); // 10.00 ... 20.00 and one on each side
        QVERIFY(s.sample(0).x() < 10.0);
        QVERIFY(s.sample(s.size() - 1).x() > 20.0);
        QVERIFY(s.boundingRect().left() < 10.0 && s.boundingRect().right() > 20.0);
        history.clear();
        QCOMPARE(s.size(), std::size_t{0}); // looked up again: nothing read out of bounds
    }

    void fourPlotsOnOneTimeAxis() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(shown.filled(history, 30));
        QCOMPARE(plots.plots().size(), std::size_t{4});
        const QStringList titles{"X_ZMP (mm)", "θ lateral (°)", "θ torso (°)", "θ ankle (°)"};
        for (std::size_t i = 0; i < 4; ++i) {
            QwtPlot* p = plots.plots()[i];
            QCOMPARE(p->axisTitle(QwtPlot::yLeft).text(), titles[static_cast<int>(i)]);
            QCOMPARE(timeAxis(p).lowerBound(), 10.0); // the default 20 s window
            QCOMPARE(timeAxis(p).upperBound(), 30.0);
            QCOMPARE(p->isAxisVisible(QwtPlot::xBottom), i == 3); // one time scale, at the bottom
            // The canvases line up: the same left edge for the same time.
            QCOMPARE(p->canvas()->mapTo(&plots, QPoint(0, 0)).x(),
                     plots.plots()[0]->canvas()->mapTo(&plots, QPoint(0, 0)).x());
        }
        // The foot's edges are on the X_ZMP axis.
        const QwtScaleDiv y = plots.zmpPlot()->axisScaleDiv(QwtPlot::yLeft);
        QVERIFY(y.lowerBound() <= -47.0 && y.upperBound() >= 47.0);
    }

    void replotsOnlyWhenTheHistoryChanged() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        plots.setTimeWindow(10.0);
        QVERIFY(QTest::qWaitForWindowExposed(&plots));
        const auto before = plots.replots();
        fill(history, 0, 0.99);
        QTRY_VERIFY(plots.replots() > before); // the refresh timer picks the change up
        const auto afterData = plots.replots();
        plots.refresh();
        plots.refresh();
        QCOMPARE(plots.replots(), afterData);                   // nothing new: no redraw
        QCOMPARE(timeAxis(plots.zmpPlot()).upperBound(), 10.0); // the window, until data passes
    }

    void timeWindowFrom5sTo10min() {
        SampleHistory history;
        fill(history, 0, 700);
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(QTest::qWaitForWindowExposed(&plots));
        plots.setTimeWindow(1.0);
        QCOMPARE(plots.timeWindow(), 5.0);
        QCOMPARE(timeAxis(plots.zmpPlot()).range(), 5.0);
        plots.setTimeWindow(3600.0);
        QCOMPARE(plots.timeWindow(), 600.0);
        // The history holds 60 000 samples (599.99 s): the window starts at its oldest.
        QCOMPARE(timeAxis(plots.plots()[3]).range(), 600.0);
        QCOMPARE(timeAxis(plots.plots()[3]).lowerBound(), history.earliestTime());
    }

    void normalisedBoxSwitchesTheView() {
        SampleHistory history;
        history.append(sampleAt(M_PI / 2));
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        auto* box = plots.findChild<QCheckBox*>(QStringLiteral("normalisedBox"));
        QVERIFY(box && !box->isChecked()); // millimetres and degrees by default
        const auto* curve =
            static_cast<QwtPlotCurve*>(plots.zmpPlot()->itemList(QwtPlotItem::Rtti_PlotCurve)[0]);
        QCOMPARE(curve->sample(0).y(), 47.0);
        box->setChecked(true);
        QVERIFY(plots.normalised());
        QCOMPARE(curve->sample(0).y(), 1.0);
        QCOMPARE(plots.zmpPlot()->axisTitle(QwtPlot::yLeft).text(), QStringLiteral("X_ZMP / X_S"));
        QCOMPARE(plots.plots()[2]->axisTitle(QwtPlot::yLeft).text(),
                 QStringLiteral("θ torso / 25°"));
    }

    void pausedPlotsStayWhileTheHistoryGoesOn() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(shown.filled(history, 30));
        QSignalSpy paused(&plots, &LivePlots::pausedChanged);
        QTest::mouseClick(plots.findChild<QPushButton*>(QStringLiteral("pauseButton")),
                          Qt::LeftButton);
        QVERIFY(plots.paused());
        QCOMPARE(paused.count(), 1);
        const auto replots = plots.replots();
        fill(history, 30.01, 40);
        plots.refresh();
        QCOMPARE(plots.replots(), replots);
        QCOMPARE(timeAxis(plots.zmpPlot()).upperBound(), 30.0); // the view stays
        QCOMPARE(history.latestTime(), 40.0);                   // the data went on
        QTest::mouseClick(plots.findChild<QPushButton*>(QStringLiteral("liveButton")),
                          Qt::LeftButton);
        QVERIFY(!plots.paused());
        QCOMPARE(timeAxis(plots.zmpPlot()).upperBound(), 40.0);
    }

    void zoomAndWheelPauseAndEveryPlotFollowsTheTime() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(shown.filled(history, 30));
        auto* cursor = plots.plots()[2]->canvas()->findChild<PlotCursor*>();
        QVERIFY(cursor);
        cursor->zoom(QRectF(15.0, -5.0, 5.0, 10.0)); // what a dragged rectangle does
        QTRY_VERIFY(plots.paused());
        for (QwtPlot* p : plots.plots()) {
            QTRY_COMPARE(timeAxis(p).lowerBound(), 15.0);
            QCOMPARE(timeAxis(p).upperBound(), 20.0);
        }
        plots.resetView();
        QCOMPARE(timeAxis(plots.plots()[0]).upperBound(), 30.0);
        // The wheel on any canvas zooms time, on every plot.
        QWidget* canvas = plots.plots()[1]->canvas();
        const QPointF at(canvas->width() / 2.0, canvas->height() / 2.0);
        QWheelEvent wheel(at, canvas->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas, &wheel);
        QTRY_VERIFY(plots.paused());
        const double width = timeAxis(plots.plots()[1]).range();
        QVERIFY2(width < 20.0, qPrintable(QString::number(width)));
        for (QwtPlot* p : plots.plots()) {
            QTRY_COMPARE(timeAxis(p).range(), width);
        }
    }

    void cursorReadsEveryCurveAtItsTime() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        fill(history, 0, 10);
        plots.refresh();
        auto* cursor = plots.zmpPlot()->canvas()->findChild<PlotCursor*>();
        // At t = pi/2 (nearest sample 1.57): X_ZMP = 47 sin(1.57) mm, the reference 20 mm.
        const QString text = cursor->textAt(QPointF(M_PI / 2, 0.0)).text();
        QVERIFY2(text.contains(QStringLiteral("t 1.57 s")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("X_ZMP 47.00 mm")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("X_ZMP reference 20.00 mm")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("CoM")), qPrintable(text)); // hidden: not read
    }

    void choicesGoToSettingsAndBack() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        plots.setChoices({{"window_s", 120.0}, {"normalised", true}, {"com_reference", true}});
        QCOMPARE(plots.timeWindow(), 120.0);
        QVERIFY(plots.normalised());
        QVERIFY(plots.comReferenceShown());
        const QVariantMap saved = plots.choices();
        QCOMPARE(saved.value("window_s").toDouble(), 120.0);
        QCOMPARE(saved.value("normalised").toBool(), true);
        QCOMPARE(saved.value("com_reference").toBool(), true);
        plots.setChoices({{"window_s", "garbage"}, {"unknown", 3}});
        QCOMPARE(plots.timeWindow(), 120.0); // what cannot be read is left as it was
        plots.setChoices({{"window_s", 1e9}});
        QCOMPARE(plots.timeWindow(), 120.0);
    }

    void supportPhasesAreShadedAndStepsNumbered() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(QTest::qWaitForWindowExposed(&plots));
        plots.setTimeWindow(5.0);
        fill(history, 0, 4.99, true);
        plots.refresh();
        QwtPlot* plot = plots.plots()[1]; // θ lateral: 0 throughout, the curve in the middle
        const QImage image = plot->canvas()->grab().toImage();
        const QwtScaleMap x = plot->canvasMap(QwtPlot::xBottom);
        const int low = image.height() * 4 / 5; // clear of the curve and of the legend
        const QColor single = patch(image, static_cast<int>(x.transform(2.6)), low);
        const QColor twofeet = patch(image, static_cast<int>(x.transform(2.1)), low);
        QVERIFY2(single.blue() > single.red() + 10, qPrintable(single.name()));
        QVERIFY2(twofeet.red() > twofeet.blue() + 10, qPrintable(twofeet.name()));
    }

    void exportsPngAndSvg() {
        SampleHistory history;
        ShownPlots shown(history);
        LivePlots& plots = shown.plots;
        QVERIFY(shown.filled(history, 20, true));
        QTemporaryDir dir;
        QString error;
        const QString png = dir.filePath(QStringLiteral("plots.png"));
        QVERIFY2(plots.exporter()->write(png, QSize(1200, 900), &error), qPrintable(error));
        QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 900));
        const zmp::test::Ink ink = zmp::test::inkOf(image, qRgb(0, 90, 200)); // X_ZMP's pen
        QVERIFY2(ink.colours > 20, qPrintable(QString::number(ink.colours)));
        QVERIFY2(ink.pen > 100, qPrintable(QString::number(ink.pen)));

        const QString svg = dir.filePath(QStringLiteral("plots.svg"));
        QVERIFY2(plots.exporter()->write(svg, QSize(1200, 900), &error), qPrintable(error));
        QFile file(svg);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        int elements = 0;
        QString root;
        while (!xml.atEnd()) {
            if (xml.readNext() == QXmlStreamReader::StartElement) {
                if (elements++ == 0)
                    root = xml.name().toString();
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QCOMPARE(root, QStringLiteral("svg"));
        QVERIFY(elements > 50);
        QVERIFY(QSvgRenderer(svg).isValid());

        const QString text = dir.filePath(QStringLiteral("plots.txt"));
        QVERIFY(!plots.exporter()->write(text, QSize(10, 10), &error));
        QVERIFY2(error.contains(QStringLiteral(".png or .svg")), qPrintable(error));
        QVERIFY(!QFile::exists(text));
        QVERIFY(!plots.exporter()->write(dir.filePath(QStringLiteral("no/such/dir/p.png")),
                                         QSize(10, 10), &error));
        QVERIFY(!error.isEmpty());
    }

    void weededCurveKeepsEveryPixelColumnsLowestAndHighest() {
        // 60 s at 100 Hz (6 samples a column on a 950-pixel canvas), noisy, with spikes, a
        // step and a stretch slower than the columns: the drawn segments must reach, on each
        // pixel column, exactly the lowest and the highest sample that falls on it. The oracle
        // maps the history's own samples (not the series) and rounds them itself.
        SampleHistory history;
        fillNoisy(history, 12345, 0.004, [](int i, zmp::session::LoopSample& s) {
            if (i % 997 == 0)
                s.xZmp_m += 0.03; // a one-sample spike
            if (i > 3000)
                s.xZmp_m += 0.01; // a step
            if (i > 4000 && i < 4400)
                s.xZmp_m = 0.001 * (i - 4000) / 40.0; // a slow ramp: exact lines to merge
        });
        const Channel channel = zmpChannels(zmp::robot::paperRobot().normalisation)[0];
        ChannelSeries series(history, channel, false);
        series.setTimeWindow(3.0, 57.0);
        QwtScaleMap x;
        x.setScaleInterval(3.0, 57.0);
        x.setPaintInterval(0, 949);
        QwtScaleMap y;
        y.setScaleInterval(-70.0, 70.0);
        y.setPaintInterval(399, 0);
        std::vector<QLineF> segments;
        LivePlotsCurve::weed(series, x, y, 0, series.size() - 1, segments);

        using Extent = std::pair<long, long>;
        const auto widen = [](std::map<long, Extent>& m, long column, long value) {
            auto [it, fresh] = m.try_emplace(column, value, value);
            if (!fresh) {
                it->second.first = std::min(it->second.first, value);
                it->second.second = std::max(it->second.second, value);
            }
        };
        std::map<long, Extent> raw;
        const auto [begin, end] = history.range(3.0, 57.0);
        for (std::size_t i = begin; i < end; ++i) {
            const double mm = 1000.0 * history.at(i).xZmp_m;
            widen(raw, std::lround(x.transform(history.time(i))), std::lround(y.transform(mm)));
        }
        std::map<long, Extent> drawn;
        for (const QLineF& l : segments) {
            const long x1 = std::lround(l.x1()), x2 = std::lround(l.x2());
            if (x1 == x2) {
                widen(drawn, x1, std::lround(l.y1()));
                widen(drawn, x1, std::lround(l.y2()));
                continue;
            }
            // A segment across columns passes each at the y of its line (merged runs).
            for (long c = std::min(x1, x2); c <= std::max(x1, x2); ++c) {
                const double yc = l.y1() + (l.y2() - l.y1()) * double(c - x1) / double(x2 - x1);
                QVERIFY2(std::abs(yc - std::round(yc)) < 1e-9, "a segment between pixels");
                widen(drawn, c, std::lround(yc));
            }
        }
        QCOMPARE(drawn.size(), raw.size());
        for (const auto& [column, extent] : raw) {
            QVERIFY2(drawn.count(column), qPrintable(QString::number(column)));
            QCOMPARE(drawn.at(column), extent);
        }
        // What it is for: at most two segments a column, not the window's 5,400 samples.
        QVERIFY2(segments.size() <= 2 * raw.size(), qPrintable(QString::number(segments.size())));
        QVERIFY(series.size() > 5400);
    }

    void weededCurveIsDrawnAsEverySampleWouldBe() {
        // The plots as the operator sees them: a canvas drawn by the live plots' curve and the
        // same samples drawn by Qwt's own curve with no filtering, same pen: the same pixels
        // to within one (a segment's square end where a polyline bevels its joins), and as many.
        SampleHistory history;
        fillNoisy(history, 99, 0.003);
        const Channel channel = zmpChannels(zmp::robot::paperRobot().normalisation)[0];
        const auto draw = [&](QwtPlotCurve* curve) {
            QwtPlot plot;
            plot.setAutoReplot(false);
            plot.setCanvasBackground(Qt::white);
            plot.setAxisScale(QwtPlot::xBottom, 0.0, 60.0);
            plot.setAxisScale(QwtPlot::yLeft, -60.0, 60.0);
            curve->setPen(QColor(0, 90, 200), 1.5);
            curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
            auto* series = new ChannelSeries(history, channel, false);
            series->setTimeWindow(0.0, 60.0);
            curve->setData(series);
            curve->attach(&plot);
            plot.resize(1000, 400);
            plot.replot();
            return plot.canvas()->grab().toImage();
        };
        auto* every = new QwtPlotCurve;
        every->setPaintAttribute(QwtPlotCurve::FilterPoints, false);
        every->setPaintAttribute(QwtPlotCurve::ClipPolygons, false);
        const QImage expected = draw(every);
        const QImage weeded = draw(new LivePlotsCurve);
        QCOMPARE(weeded.size(), expected.size());
        const QRgb pen = qRgb(0, 90, 200);
        const auto inkedAt = [pen](const QImage& image, int px, int py) {
            return px >= 0 && py >= 0 && px < image.width() && py < image.height() &&
                   image.pixel(px, py) == pen;
        };
        // Each inked pixel of either has an inked pixel of the other within one pixel.
        const auto near = [&](const QImage& a, const QImage& b) {
            int inked = 0, far = 0;
            for (int py = 0; py < a.height(); ++py) {
                for (int px = 0; px < a.width(); ++px) {
                    if (!inkedAt(a, px, py))
                        continue;
                    ++inked;
                    bool found = false;
                    for (int dy = -1; dy <= 1 && !found; ++dy)
                        for (int dx = -1; dx <= 1 && !found; ++dx)
                            found = inkedAt(b, px + dx, py + dy);
                    far += found ? 0 : 1;
                }
            }
            return std::pair{inked, far};
        };
        const auto [inkedEvery, farFromWeeded] = near(expected, weeded);
        const auto [inkedWeeded, farFromEvery] = near(weeded, expected);
        QVERIFY2(inkedEvery > 5000, qPrintable(QString::number(inkedEvery)));
        QCOMPARE(farFromWeeded, 0);
        QCOMPARE(farFromEvery, 0);
        // As much ink: the same line width (a thinner or bolder pen would be far off this).
        QVERIFY2(std::abs(inkedWeeded - inkedEvery) * 10 < inkedEvery,
                 qPrintable(QStringLiteral("%1 against %2").arg(inkedWeeded).arg(inkedEvery)));
    }
};

QTEST_MAIN(TestLivePlots)
#include "tst_LivePlots.moc"
