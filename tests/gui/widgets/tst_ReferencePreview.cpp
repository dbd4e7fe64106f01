#include "gait/Reference.h"
#include "loop/BalanceParameters.h"
#include "loop/ReferencePlan.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ReferencePreview.h"

#include <QtTest>

#include <cmath>

using namespace zmp;
using Curve = widgets::ReferencePreview::Curve;

namespace {

loop::ParameterSet defaults() {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel());
}

} // namespace

class TestReferencePreview : public QObject {
    Q_OBJECT
private:
    robot::RobotDescription robot_ = robot::paperRobot();

private slots:
    void theCurvesAreCoresReferenceAtTheirSampleTimes() {
        widgets::ReferencePreview preview(robot_);
        const auto pending = defaults().with(loop::param::kAlpha, 0.3).with(loop::param::kDsp, 8);
        preview.preview(defaults(), pending.values());
        const gait::Reference reference(
            loop::referenceParameters(pending.model(), pending.values(), robot_));
        const auto zmp = preview.points(Curve::PendingZmp);
        const auto com = preview.points(Curve::PendingCom);
        QCOMPARE(zmp.size(), std::size_t(widgets::ReferencePreview::kSamples));
        for (std::size_t i = 0; i < zmp.size(); ++i) {
            const auto point = reference.at(zmp[i].x());
            QCOMPARE(zmp[i].y(), point.world.zmp);
            QCOMPARE(com[i].x(), zmp[i].x());
            QCOMPARE(com[i].y(), point.world.com);
        }
        // Two steps: T0 = T_s·DSP/(DSP−2) = 2·8/6 s, from step 0's start -T_ds/2 = -T0/DSP.
        const double t0 = 2.0 * 8 / 6;
        QVERIFY(std::abs(zmp.front().x() + t0 / 8) < 1e-12);
        QVERIFY(std::abs(zmp.back().x() - (2 * t0 - t0 / 8)) < 1e-12);
        // The running set drawn behind is the defaults'.
        const gait::Reference running(
            loop::referenceParameters(defaults().model(), defaults().values(), robot_));
        const auto behind = preview.points(Curve::RunningZmp);
        QCOMPARE(behind[100].y(), running.at(behind[100].x()).world.zmp);
    }

    void theFixedReferenceHoldsTheFootCentre() {
        widgets::ReferencePreview preview(robot_);
        const auto fixed = defaults().withChoice(loop::param::kReference, "fixed");
        preview.preview(defaults(), fixed.values());
        // T_s = 2 s, DSP = 20: T0 = 40/18 s, T_ds = T0/10; footprint k centred at k·B, B = 0.07 m.
        const double t0 = 40.0 / 18;
        const double tds = t0 / 10;
        int checked = 0;
        for (const QPointF& p : preview.points(Curve::PendingZmp)) {
            for (int k = 0; k < 2; ++k) {
                if (p.x() > k * t0 + tds / 2 + 1e-9 && p.x() < (k + 1) * t0 - tds / 2 - 1e-9) {
                    QVERIFY2(std::abs(p.y() - k * 0.07) < 1e-12,
                             qPrintable(QString::number(p.y())));
                    ++checked;
                }
            }
        }
        QVERIFY(checked > 300);
    }

    void theHOfTheLawIsShownWithItsValidity() {
        widgets::ReferencePreview preview(robot_);
        preview.preview(defaults(), defaults().values());
        // H = -0.13·2 + 0.71 = 0.45 (eq. 11, the robot's law)
        QVERIFY2(preview.readout().contains(QStringLiteral("H(T_s = 2.00 s) = 0.450 by the law")),
                 qPrintable(preview.readout()));
        QVERIFY(preview.warnings().isEmpty());

        const auto fast = defaults().with(loop::param::kSwingTime, 1.0);
        preview.preview(defaults(), fast.values());
        QCOMPARE(preview.warnings().size(), 1);
        QVERIFY2(preview.warnings()[0].contains(QStringLiteral("extrapolated")),
                 qPrintable(preview.warnings()[0]));

        // The line reaches 0 at 0.71/0.13 = 5.46 s: beyond it H is clamped.
        const auto slow = defaults().with(loop::param::kSwingTime, 6.0);
        preview.preview(defaults(), slow.values());
        QCOMPARE(preview.warnings().size(), 1);
        QVERIFY(preview.warnings()[0].contains(QStringLiteral("clamped to 0")));
        QVERIFY(preview.readout().contains(QStringLiteral("= 0.000 by the law")));

        // A constant H: the law's validity does not apply.
        const auto constant = slow.withChoice(loop::param::kHMode, "constant");
        preview.preview(defaults(), constant.values());
        QVERIFY(preview.warnings().isEmpty());
        QVERIFY(preview.readout().contains(QStringLiteral("in use: the constant H = 0.450")));
        QVERIFY(preview.problem().isEmpty());
    }
};

QTEST_MAIN(TestReferencePreview)
#include "tst_ReferencePreview.moc"
