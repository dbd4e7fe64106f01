#include "loop/BalanceParameters.h"
#include "widgets/ParameterPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest>

using namespace zmp;

class TestParameterPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<loop::ParameterSetPtr>();
    }

    void editorsFollowTheMetadata() {
        widgets::ParameterPanel panel(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel()));
        auto* step = qobject_cast<QDoubleSpinBox*>(panel.editor(loop::param::kStepLength));
        QVERIFY(step);
        QCOMPARE(step->minimum(), 0.0);
        QCOMPARE(step->maximum(), 0.15);
        QCOMPARE(step->value(), 0.07);
        QVERIFY(step->suffix().contains(QStringLiteral("m")));
        QVERIFY(step->toolTip().contains(QStringLiteral("next step")));
        auto* reference = qobject_cast<QComboBox*>(panel.editor(loop::param::kReference));
        QVERIFY(reference);
        QCOMPARE(reference->count(), 4);
        QCOMPARE(reference->currentText(), QStringLiteral("proposed"));
        QVERIFY(panel.editor("no-such") == nullptr);
    }

    void anEditEmitsAWholeNewVersion() {
        widgets::ParameterPanel panel(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel()));
        panel.show();
        QSignalSpy spy(&panel, &widgets::ParameterPanel::edited);
        auto* reference = qobject_cast<QComboBox*>(panel.editor(loop::param::kReference));
        reference->setCurrentIndex(1); // kurt
        QCOMPARE(spy.count(), 1);
        const auto set = *spy.takeFirst().at(0).value<loop::ParameterSetPtr>();
        QCOMPARE(set.version(), 2u);
        QCOMPARE(set.choice(loop::param::kReference), std::string("kurt"));
        QCOMPARE(set.value(loop::param::kStepLength), 0.07); // the rest unchanged

        auto* mark = panel.findChild<QLabel*>(QStringLiteral("pending-reference"));
        QVERIFY(mark && mark->isVisible()); // takes effect at the next step
        panel.setAppliedVersion(2);
        QVERIFY(!mark->isVisible());
    }

    void immediateEditsAreNotMarked() {
        widgets::ParameterPanel panel(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel()));
        panel.show();
        auto* kp = qobject_cast<QDoubleSpinBox*>(panel.editor(loop::param::kKp));
        kp->setValue(3.5);
        QCOMPARE(panel.current().value(loop::param::kKp), 3.5);
        auto* mark = panel.findChild<QLabel*>(QStringLiteral("pending-kp"));
        QVERIFY(mark && !mark->isVisible());
    }
};

QTEST_MAIN(TestParameterPanel)
#include "tst_ParameterPanel.moc"
