// The output stage: saturation, rate limit, the paper's torso/ankle split, joint limits.
#include "control/Errors.h"
#include "control/OutputStage.h"

#include <QtTest>

#include <cmath>

using namespace zmp::control;

class TestControlOutputStage : public QObject {
    Q_OBJECT
private slots:
    // Paper, section V: 50 % to the torso; 50 % to the ankle, divided by 2.76.
    void splitsAsThePaper() {
        OutputStage stage({});
        const JointCorrection out = stage.apply(0.1, 0.01, 0.2, -0.05);
        QCOMPARE(out.correction_rad, 0.1);
        QCOMPARE(out.torso_rad, 0.2 + 0.05);
        QCOMPARE(out.ankle_rad, -0.05 + 0.05 / 2.76);
        QVERIFY(!out.saturated && !out.rateLimited && !out.torsoClamped && !out.ankleClamped);
    }

    void splitIsAParameter() {
        OutputStageConfig config;
        config.split = {0.7, 0.3, 2.0};
        OutputStage stage(config);
        const JointCorrection out = stage.apply(-0.2, 0.01, 0.0, 0.0);
        QCOMPARE(out.torso_rad, 0.7 * -0.2);
        QCOMPARE(out.ankle_rad, 0.3 * -0.2 / 2.0);
    }

    void saturates() {
        OutputStageConfig config;
        config.maxCorrection_rad = 0.05;
        OutputStage stage(config);
        JointCorrection out = stage.apply(0.3, 0.01, 0.0, 0.0);
        QCOMPARE(out.correction_rad, 0.05);
        QVERIFY(out.saturated);
        out = stage.apply(-0.3, 0.01, 0.0, 0.0);
        QCOMPARE(out.correction_rad, -0.05);
        out = stage.apply(0.01, 0.01, 0.0, 0.0);
        QCOMPARE(out.correction_rad, 0.01);
        QVERIFY(!out.saturated);
    }

    // A step of the correction becomes a ramp of slope maxRate until it reaches the step.
    void rateLimitTurnsAStepIntoARamp() {
        OutputStageConfig config;
        config.maxRate_rad_per_s = 0.5;
        OutputStage stage(config);
        const double dt = 0.01, target = 0.0237;
        double previous = 0.0;
        for (int k = 1; k <= 10; ++k) {
            const JointCorrection out = stage.apply(target, dt, 0.0, 0.0);
            const double expected = std::min(target, 0.5 * dt * k);
            QVERIFY2(std::abs(out.correction_rad - expected) <= 1e-15,
                     qPrintable(QStringLiteral("k %1: %2").arg(k).arg(out.correction_rad)));
            QCOMPARE(out.rateLimited, expected < target);
            QVERIFY(out.correction_rad - previous <= 0.5 * dt + 1e-15);
            previous = out.correction_rad;
        }
        stage.reset();
        QVERIFY(std::abs(stage.apply(-1.0, dt, 0.0, 0.0).correction_rad + 0.005) <= 1e-15);
    }

    void clampsToJointRanges() {
        OutputStageConfig config;
        config.torso = {-0.3, 0.3};
        config.ankle = {-0.2, 0.1};
        OutputStage stage(config);
        const JointCorrection out = stage.apply(0.2, 0.01, 0.25, 0.08);
        QCOMPARE(out.torso_rad, 0.3);
        QVERIFY(out.torsoClamped);
        QCOMPARE(out.ankle_rad, 0.1);
        QVERIFY(out.ankleClamped);
        QCOMPARE(out.correction_rad, 0.2); // the correction itself is not changed by the clamp
    }

    void holdsTheLastCorrectionWhenGivenNonsense() {
        OutputStage stage({});
        stage.apply(0.04, 0.01, 0.0, 0.0);
        const JointCorrection out = stage.apply(std::nan(""), 0.01, 0.0, 0.0);
        QVERIFY(out.rejected);
        QCOMPARE(out.correction_rad, 0.04);
        QVERIFY(!stage.apply(INFINITY, 0.01, 0.0, 0.0).saturated);
    }

    void rejectsBadConfigurations() {
        const auto withChange = [](auto change) {
            OutputStageConfig config;
            change(config);
            return config;
        };
        QVERIFY_THROWS_EXCEPTION(InputError, OutputStage(withChange([](OutputStageConfig& c) {
                                     c.maxCorrection_rad = 0;
                                 })));
        QVERIFY_THROWS_EXCEPTION(InputError, OutputStage(withChange([](OutputStageConfig& c) {
                                     c.maxRate_rad_per_s = -1;
                                 })));
        QVERIFY_THROWS_EXCEPTION(InputError, OutputStage(withChange([](OutputStageConfig& c) {
                                     c.split.ankleDivisor = 0;
                                 })));
        QVERIFY_THROWS_EXCEPTION(InputError, OutputStage(withChange([](OutputStageConfig& c) {
                                     c.split.torsoFraction = std::nan("");
                                 })));
        QVERIFY_THROWS_EXCEPTION(InputError, OutputStage(withChange([](OutputStageConfig& c) {
                                     c.torso = {0.2, -0.2};
                                 })));
    }
};

QTEST_APPLESS_MAIN(TestControlOutputStage)
#include "tst_ControlOutputStage.moc"
