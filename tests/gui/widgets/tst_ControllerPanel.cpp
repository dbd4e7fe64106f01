#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ControllerPanel.h"
#include "widgets/ParameterPanel.h"

#include "tst_TestFiles.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using widgets::ControllerPanel;

namespace {

const QString kModel = QStringLiteral(ZMP_SOURCE_DIR "/resources/control/default-svr.model");

} // namespace

class TestControllerPanel : public QObject {
    Q_OBJECT
private slots:
    void theModelItsVectorsAndTrainingDataAreShown() {
        ControllerPanel panel;
        QVERIFY(panel.description().contains(QStringLiteral("none loaded")));
        QVERIFY(panel.loadModel(kModel));
        QVERIFY(panel.pending());
        QVERIFY(!panel.running());
        panel.pendingApplied();
        QVERIFY(panel.running() && !panel.pending());
        // What the shipped model's sidecar says (resources/control/default-svr.model.meta).
        const QString text = panel.description();
        QVERIFY2(text.contains(QStringLiteral("default-svr.model\n326 support vectors, 2 "
                                              "features, rbf kernel")),
                 qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("trained on default-svr-training.csv (1777 rows)")));
    }

    void aBadModelFileIsRefusedWithTheReadersMessage() {
        QTemporaryDir dir;
        ControllerPanel panel;
        panel.loadModel(kModel);
        panel.pendingApplied();
        const auto running = panel.running();
        QSignalSpy spy(&panel, &ControllerPanel::pendingChanged);
        const QString bad = zmp::test::writeTestFile(dir, QStringLiteral("bad.model"),
                                                     "svm_type epsilon_svr\nkernel_type rbf\n");
        QString reader; // what the model reader itself says of the file
        try {
            (void)control::loadSvr(bad.toStdString());
        } catch (const std::exception& e) {
            reader = QString::fromUtf8(e.what());
        }
        QVERIFY(reader.contains(bad));
        QVERIFY(!panel.loadModel(bad));
        QVERIFY2(panel.refusal().contains(reader), qPrintable(panel.refusal()));
        QVERIFY(!panel.pending());
        QCOMPARE(panel.running(), running);
        QCOMPARE(spy.count(), 0);
        QVERIFY(!panel.loadModel(dir.filePath(QStringLiteral("absent.model"))));
        QVERIFY(!panel.refusal().isEmpty());
    }

    void aModelIsSentWithThePendingSet() {
        widgets::ParameterPanel parameters(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel()), robot::paperRobot());
        QSignalSpy models(&parameters, &widgets::ParameterPanel::svrChosen);
        QSignalSpy sets(&parameters, &widgets::ParameterPanel::edited);
        ControllerPanel* controller = parameters.controllerPanel();
        QVERIFY(controller->loadModel(kModel));
        QVERIFY(parameters.hasPendingChanges());
        QCOMPARE(models.count(), 0); // pending until Apply
        auto* apply = parameters.findChild<QPushButton*>(QStringLiteral("applyButton"));
        QVERIFY(apply->isEnabled());
        apply->click();
        QCOMPARE(models.count(), 1);
        QCOMPARE(sets.count(), 0); // no parameter changed: no new set
        QCOMPARE(models.at(0).at(0).value<ControllerPanel::Model>(), controller->running());
        QVERIFY(!parameters.hasPendingChanges());

        // Revert forgets a model loaded and not applied.
        QVERIFY(controller->loadModel(kModel));
        parameters.revert();
        QVERIFY(!controller->pending());
    }
};

QTEST_MAIN(TestControllerPanel)
#include "tst_ControllerPanel.moc"
