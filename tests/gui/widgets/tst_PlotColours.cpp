// The live plots' colours in the light and the dark palette, offscreen: every curve, the
// foot's edges and their labels, the step numbers (over the canvas and over both support
// shadings), the run breaks and the legends' text stand out from what they are drawn on by WCAG 2's
// contrast ratio of 3:1 at least (graphics and large text), and the legends follow the palette (a
// dark legend on a dark canvas), also when the palette changes under plots already made. The oracle
// is WCAG 2's relative luminance, written out here.
#include "widgets/ColorScheme.h"
#include "widgets/LivePlots.h"
#include "widgets/SupportShading.h"

#include "robot/DescriptionLoader.h"

#include <QApplication>
#include <QPen>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <cmath>

using namespace zmp::widgets;

namespace {

/// WCAG 2.x relative luminance of an sRGB colour (its definition of "relative luminance").
double luminance(const QColor& c) {
    const auto linear = [](double v) {
        return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * linear(c.redF()) + 0.7152 * linear(c.greenF()) + 0.0722 * linear(c.blueF());
}

/// WCAG 2.x contrast ratio, (L1 + 0.05) / (L2 + 0.05) with L1 the lighter.
double contrast(const QColor& a, const QColor& b) {
    const double la = luminance(a);
    const double lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

/// `over` (translucent) laid on the opaque `under`: what the eye sees.
QColor over(const QColor& top, const QColor& under) {
    const double a = top.alphaF();
    return QColor::fromRgbF(static_cast<float>(top.redF() * a + under.redF() * (1 - a)),
                            static_cast<float>(top.greenF() * a + under.greenF() * (1 - a)),
                            static_cast<float>(top.blueF() * a + under.blueF() * (1 - a)));
}

constexpr double kMinimum = 3.0;

/// Every colour drawn on `plots`' canvases against what it is drawn on: "what: ratio" for each
/// below kMinimum.
QStringList lowContrast(const LivePlots& plots) {
    QStringList low;
    const auto check = [&low](const QString& what, const QColor& fg, const QColor& bg) {
        const double r = contrast(fg, bg);
        if (r < kMinimum)
            low << QStringLiteral("%1 %2 on %3: %4:1")
                       .arg(what, fg.name(), bg.name())
                       .arg(r, 0, 'f', 2);
    };
    for (QwtPlot* plot : plots.plots()) {
        const QColor canvas = plot->canvasBackground().color();
        const QString name = plot->objectName();
        for (const QwtPlotItem* item : plot->itemList()) {
            const QString what = name + QLatin1Char(' ') + item->title().text();
            switch (item->rtti()) {
            case QwtPlotItem::Rtti_PlotCurve:
                check(what, static_cast<const QwtPlotCurve*>(item)->pen().color(), canvas);
                break;
            case QwtPlotItem::Rtti_PlotMarker: {
                const auto* m = static_cast<const QwtPlotMarker*>(item);
                check(what + QStringLiteral(" line"), m->linePen().color(), canvas);
                check(what + QStringLiteral(" label"), m->label().color(), canvas);
                break;
            }
            case QwtPlotItem::Rtti_PlotLegend: {
                const auto* l = static_cast<const QwtPlotLegendItem*>(item);
                const QColor behind = over(l->backgroundBrush().color(), canvas);
                check(what + QStringLiteral(" legend text"), l->textPen().color(), behind);
                break;
            }
            case SupportShading::kRtti: {
                const auto* s = static_cast<const SupportShading*>(item);
                for (const auto& [shade, under] :
                     {std::pair{QStringLiteral("canvas"), canvas},
                      std::pair{QStringLiteral("single support"),
                                over(SupportShading::singleSupportColour(), canvas)},
                      std::pair{QStringLiteral("double support"),
                                over(SupportShading::doubleSupportColour(), canvas)}}) {
                    check(what + QStringLiteral(" step number on ") + shade, s->stepNumberColour(),
                          under);
                    check(what + QStringLiteral(" run break on ") + shade, s->runBreakColour(),
                          under);
                }
                break;
            }
            default:
                break;
            }
        }
    }
    return low;
}

/// The legends' backgrounds as seen on their canvas: dark on a dark palette, light on a light.
bool legendsFollow(const LivePlots& plots, bool dark) {
    for (QwtPlot* plot : plots.plots()) {
        const QColor canvas = plot->canvasBackground().color();
        if ((luminance(canvas) < 0.18) != dark)
            return false;
        for (const QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotLegend)) {
            const auto* l = static_cast<const QwtPlotLegendItem*>(item);
            if ((luminance(over(l->backgroundBrush().color(), canvas)) < 0.18) != dark)
                return false;
        }
    }
    return true;
}

} // namespace

class TestPlotColours : public QObject {
    Q_OBJECT
private slots:
    void palettes_data() {
        QTest::addColumn<int>("choice");
        QTest::addColumn<bool>("dark");
        QTest::newRow("light") << static_cast<int>(ColorScheme::Choice::Light) << false;
        QTest::newRow("dark") << static_cast<int>(ColorScheme::Choice::Dark) << true;
    }

    // Plots made in the palette.
    void everyColourStandsOut_data() { palettes_data(); }
    void everyColourStandsOut() {
        QFETCH(int, choice);
        QFETCH(bool, dark);
        ColorScheme::apply(static_cast<ColorScheme::Choice>(choice));
        SampleHistory history;
        LivePlots plots(history, zmp::robot::paperRobot().normalisation);
        const QStringList low = lowContrast(plots);
        QVERIFY2(low.isEmpty(), qPrintable(low.join(QStringLiteral("\n"))));
        QVERIFY(legendsFollow(plots, dark));
        // Every curve was looked at: the oracle saw the designed angles too.
        int curves = 0;
        for (QwtPlot* plot : plots.plots())
            curves += static_cast<int>(plot->itemList(QwtPlotItem::Rtti_PlotCurve).size());
        QVERIFY(curves >= 8);
        ColorScheme::apply(ColorScheme::Choice::FollowDesktop);
    }

    // Plots made in one palette follow when the operator picks the other (View ▸ Colours).
    void thePlotsFollowAChangeOfPalette_data() { palettes_data(); }
    void thePlotsFollowAChangeOfPalette() {
        QFETCH(int, choice);
        QFETCH(bool, dark);
        ColorScheme::apply(dark ? ColorScheme::Choice::Light : ColorScheme::Choice::Dark);
        SampleHistory history;
        LivePlots plots(history, zmp::robot::paperRobot().normalisation);
        QVERIFY(legendsFollow(plots, !dark));
        ColorScheme::apply(static_cast<ColorScheme::Choice>(choice));
        QTRY_VERIFY(legendsFollow(plots, dark));
        const QStringList low = lowContrast(plots);
        QVERIFY2(low.isEmpty(), qPrintable(low.join(QStringLiteral("\n"))));
        ColorScheme::apply(ColorScheme::Choice::FollowDesktop);
    }
};

QTEST_MAIN(TestPlotColours)
#include "tst_PlotColours.moc"
