#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ParameterField.h"
#include "widgets/ParameterPanel.h"
#include "widgets/ReferencePreview.h"

#include "tst_TestFiles.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using widgets::ParameterField;
using widgets::ParameterPanel;

namespace {

loop::ParameterSet defaults() {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel());
}

QString mark(const ParameterPanel& panel, const char* name) {
    return panel.findChild<QLabel*>(QStringLiteral("pending-") + QLatin1String(name))->text();
}

QPushButton* button(const ParameterPanel& panel, const char* name) {
    return panel.findChild<QPushButton*>(QLatin1String(name));
}

/// Types `text` over the field's content, as an operator would: select all, type, Return.
void typeInto(QWidget* editor, const QString& text, bool enter = true) {
    editor->setFocus();
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, text);
    if (enter) {
        QTest::keyClick(editor, Qt::Key_Return);
    }
}

} // namespace

class TestParameterPanel : public QObject {
    Q_OBJECT
private:
    robot::RobotDescription robot_ = robot::paperRobot();

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<loop::ParameterSetPtr>();
    }

    void editorsFollowTheMetadata() {
        ParameterPanel panel(defaults(), robot_);
        auto* step = qobject_cast<ParameterField*>(panel.editor(loop::param::kStepLength));
        QVERIFY(step);
        QCOMPARE(step->text(), QStringLiteral("0.070"));
        QVERIFY2(step->toolTip().contains(QStringLiteral("Range 0 to 0.15 m")),
                 qPrintable(step->toolTip()));
        QVERIFY(step->toolTip().contains(QStringLiteral("next step")));
        auto* reference = qobject_cast<QComboBox*>(panel.editor(loop::param::kReference));
        QVERIFY(reference);
        QCOMPARE(reference->count(), 4);
        QCOMPARE(reference->currentText(), QStringLiteral("proposed"));
        QVERIFY(panel.editor("no-such") == nullptr);
        // Which fields act at once and which at the next step is on every row.
        QCOMPARE(mark(panel, loop::param::kStepLength), QStringLiteral("next step"));
        QCOMPARE(mark(panel, loop::param::kKp), QStringLiteral("at once"));
    }

    // The fault: "0.8" typed in the 0–0.15 m step length became 0.000 m and was applied.
    void aTypedValueOutOfRangeIsRefusedWhereTyped() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        QWidget* step = panel.editor(loop::param::kStepLength);
        typeInto(step, QStringLiteral("0.8"));
        auto* problem = panel.findChild<QLabel*>(QStringLiteral("problem-step-length"));
        QVERIFY(problem->isVisible());
        QVERIFY2(problem->text().contains(QStringLiteral("0.8 is out of range [0, 0.15] m")),
                 qPrintable(problem->text()));
        QCOMPARE(qobject_cast<ParameterField*>(step)->text(), QStringLiteral("0.8")); // as typed
        QCOMPARE(panel.pendingValue(loop::param::kStepLength), 0.07);
        QVERIFY(!button(panel, "applyButton")->isEnabled());
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("pendingStatus"))
                    ->text()
                    .contains(QStringLiteral("Step length (refused)")));
        // Neither the shortcut nor apply() sends anything while it is refused.
        QTest::keyClick(step, Qt::Key_Return, Qt::ControlModifier);
        panel.apply();
        step->clearFocus();
        QCOMPARE(spy.count(), 0);
        QVERIFY(panel.message().contains(QStringLiteral("nothing was sent")));

        typeInto(step, QStringLiteral("abc"));
        QVERIFY(problem->text().contains(QStringLiteral("'abc' is not a number")));
        QCOMPARE(spy.count(), 0);

        typeInto(step, QStringLiteral("0.1"));
        QVERIFY(!problem->isVisible());
        QCOMPARE(panel.pendingValue(loop::param::kStepLength), 0.1);
        QCOMPARE(spy.count(), 0); // pending, not sent
    }

    void editsArePendingUntilAppliedWhole() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        typeInto(panel.editor(loop::param::kAlpha), QStringLiteral("0.2"));
        qobject_cast<QComboBox*>(panel.editor(loop::param::kController))->setCurrentIndex(2);
        QCOMPARE(spy.count(), 0);
        QCOMPARE(mark(panel, loop::param::kAlpha), QStringLiteral("pending, next step"));
        QCOMPARE(mark(panel, loop::param::kController), QStringLiteral("pending, at once"));
        QVERIFY(panel.hasPendingChanges());
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("pendingStatus"))
                    ->text()
                    .contains(QStringLiteral("α")));
        QCOMPARE(panel.running().value(loop::param::kAlpha), 0.125);

        QTest::keyClick(panel.editor(loop::param::kAlpha), Qt::Key_Return, Qt::ControlModifier);
        QCOMPARE(spy.count(), 1);
        const auto set = *spy.takeFirst().at(0).value<loop::ParameterSetPtr>();
        QCOMPARE(set.version(), 2u);
        QCOMPARE(set.value(loop::param::kAlpha), 0.2);
        QCOMPARE(set.choice(loop::param::kController), std::string("none"));
        QCOMPARE(set.value(loop::param::kStepLength), 0.07); // the rest as it was
        QVERIFY(!panel.hasPendingChanges());
        QVERIFY(!button(panel, "applyButton")->isEnabled());
        // Sent; the step-boundary field stays marked until the loop reports it in force.
        QCOMPARE(mark(panel, loop::param::kAlpha), QStringLiteral("sent, at next step"));
        QCOMPARE(mark(panel, loop::param::kController), QStringLiteral("sent"));
        QCOMPARE(panel.running().value(loop::param::kAlpha), 0.125);
        panel.setAppliedVersion(2);
        QCOMPARE(mark(panel, loop::param::kAlpha), QStringLiteral("next step"));
        QCOMPARE(panel.running().value(loop::param::kAlpha), 0.2);
    }

    void theShortcutAppliesWhatIsTypedStill() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        QWidget* kp = panel.editor(loop::param::kKp);
        typeInto(kp, QStringLiteral("3.5"), false); // no Return: the shortcut takes it
        QVERIFY(panel.applyAction()->isEnabled());
        QTest::keyClick(kp, Qt::Key_Return, Qt::ControlModifier);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).value<loop::ParameterSetPtr>()->value(loop::param::kKp), 3.5);
    }

    void revertReturnsToTheRunningSet() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        typeInto(panel.editor(loop::param::kOmega), QStringLiteral("7"));
        typeInto(panel.editor(loop::param::kDsp), QStringLiteral("500")); // refused
        QTest::mouseClick(button(panel, "revertButton"), Qt::LeftButton);
        QCOMPARE(qobject_cast<ParameterField*>(panel.editor(loop::param::kOmega))->text(),
                 QStringLiteral("6.02"));
        QCOMPARE(qobject_cast<ParameterField*>(panel.editor(loop::param::kDsp))->text(),
                 QStringLiteral("20.0"));
        QVERIFY(!panel.findChild<QLabel*>(QStringLiteral("problem-dsp"))->isVisible());
        QVERIFY(!panel.hasPendingChanges());
        QCOMPARE(spy.count(), 0);
    }

    void fieldsTheChoicesDoNotUseAreDisabled() {
        ParameterPanel panel(defaults(), robot_);
        auto* reference = qobject_cast<QComboBox*>(panel.editor(loop::param::kReference));
        auto* hMode = qobject_cast<QComboBox*>(panel.editor(loop::param::kHMode));
        QVERIFY(panel.editor(loop::param::kHSlope)->isEnabled());
        QVERIFY(!panel.editor(loop::param::kH)->isEnabled());
        hMode->setCurrentIndex(1); // constant
        QVERIFY(panel.editor(loop::param::kH)->isEnabled());
        QVERIFY(!panel.editor(loop::param::kHSlope)->isEnabled());
        reference->setCurrentIndex(1); // kurt: no α, no H
        QVERIFY(!panel.editor(loop::param::kAlpha)->isEnabled());
        QVERIFY(!panel.editor(loop::param::kH)->isEnabled());
        QVERIFY(!hMode->isEnabled());
        QVERIFY(panel.editor(loop::param::kStepLength)->isEnabled());
        qobject_cast<QComboBox*>(panel.editor(loop::param::kController))->setCurrentIndex(0);
        QVERIFY(!panel.editor(loop::param::kKp)->isEnabled()); // svr: no PD gains
    }

    // The CoM-state PD is among the controller choices, its gains in the Controller group,
    // enabled only with it, and a gain typed out of its range is refused where it is typed.
    void theCoMStateControllerAndItsGains() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        auto* controller = qobject_cast<QComboBox*>(panel.editor(loop::param::kController));
        const int com = controller->findText(QStringLiteral("com"));
        QVERIFY(com >= 0);
        QWidget* kc = panel.editor(loop::param::kKc);
        QVERIFY(kc && panel.editor(loop::param::kKv));
        QVERIFY(!kc->isEnabled()); // the default controller is the PD
        controller->setCurrentIndex(com);
        QVERIFY(kc->isEnabled() && panel.editor(loop::param::kKv)->isEnabled());
        QVERIFY(!panel.editor(loop::param::kKp)->isEnabled());
        QCOMPARE(mark(panel, loop::param::kKc), QStringLiteral("at once"));
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        typeInto(kc, QStringLiteral("20"));
        auto* problem = panel.findChild<QLabel*>(QStringLiteral("problem-kc"));
        QVERIFY(problem->isVisible());
        QVERIFY2(problem->text().contains(QStringLiteral("20 is out of range [0, 15] rad/m")),
                 qPrintable(problem->text()));
        QCOMPARE(panel.pendingValue(loop::param::kKc), 3.0);
        QVERIFY(!button(panel, "applyButton")->isEnabled());
        typeInto(kc, QStringLiteral("4.5"));
        QVERIFY(!problem->isVisible());
        QCOMPARE(panel.pendingValue(loop::param::kKc), 4.5);
        QCOMPARE(spy.count(), 0); // pending, not sent
    }

    void thePreviewFollowsThePendingValues() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        using Curve = widgets::ReferencePreview::Curve;
        const auto before = panel.preview()->points(Curve::PendingZmp);
        QCOMPARE(before, panel.preview()->points(Curve::RunningZmp));
        typeInto(panel.editor(loop::param::kAlpha), QStringLiteral("0.3"));
        QVERIFY(panel.preview()->points(Curve::PendingZmp) != before);
        QCOMPARE(panel.preview()->points(Curve::RunningZmp), before); // the running one stays
    }

    void presetsSaveAndLoadThePendingSet() {
        QTemporaryDir dir;
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        typeInto(panel.editor(loop::param::kKp), QStringLiteral("2.25"));
        const QString path = dir.filePath(QStringLiteral("bench.json"));
        QVERIFY(panel.savePreset(path));
        panel.revert();
        QCOMPARE(panel.pendingValue(loop::param::kKp), 0.5);
        QVERIFY(panel.loadPreset(path));
        QCOMPARE(panel.pendingValue(loop::param::kKp), 2.25);
        QCOMPARE(mark(panel, loop::param::kKp), QStringLiteral("pending, at once"));
        QCOMPARE(qobject_cast<ParameterField*>(panel.editor(loop::param::kKp))->text(),
                 QStringLiteral("2.25"));

        // A bad file: a clear message naming it, nothing changed.
        const QString bad =
            zmp::test::writeTestFile(dir, QStringLiteral("bad.json"), "{\"kp\": 1, \"alpha\": 7}");
        QVERIFY(!panel.loadPreset(bad));
        QVERIFY2(panel.message().contains(bad), qPrintable(panel.message()));
        QVERIFY2(panel.message().contains(QStringLiteral("nothing changed")),
                 qPrintable(panel.message()));
        QCOMPARE(panel.pendingValue(loop::param::kKp), 2.25);
        QCOMPARE(panel.pendingValue(loop::param::kAlpha), 0.125);
    }

    void othersFillThePendingSet() {
        ParameterPanel panel(defaults(), robot_);
        panel.show();
        QSignalSpy spy(&panel, &ParameterPanel::edited);
        // e.g. α_e and H_e estimated from a session (replay)
        typeInto(panel.editor(loop::param::kKp), QStringLiteral("1.5"));
        const auto estimate =
            panel.pendingSet().with(loop::param::kAlpha, 0.14).with(loop::param::kH, 0.4);
        QVERIFY(panel.setPending(estimate));
        QCOMPARE(panel.pendingValue(loop::param::kKp), 1.5); // the other edits stay
        QCOMPARE(panel.pendingValue(loop::param::kAlpha), 0.14);
        QCOMPARE(mark(panel, loop::param::kAlpha), QStringLiteral("pending, next step"));
        QCOMPARE(spy.count(), 0);
        // The settings' round trip.
        const QString json = panel.toJson();
        panel.revert();
        QVERIFY(panel.fromJson(json));
        QCOMPARE(panel.pendingValue(loop::param::kH), 0.4);
        QString why;
        QVERIFY(!panel.fromJson(QStringLiteral("{\"alpha\":"), &why));
        QVERIFY(why.contains(QStringLiteral("not JSON")));
        QCOMPARE(panel.pendingValue(loop::param::kH), 0.4);
    }
};

QTEST_MAIN(TestParameterPanel)
#include "tst_ParameterPanel.moc"
