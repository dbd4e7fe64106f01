#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ControllerPanel.h"
#include "widgets/ParameterPanel.h"

#include "tst_TestFiles.h"

#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using widgets::ControllerPanel;

namespace {

const QString kModel = QStringLiteral(ZMP_SOURCE_DIR "/resources/control/default-svr.model");

QList<QByteArray> linesOf(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll().split('\n') : QList<QByteArray>();
}

// key=value lines of a model's sidecar, read here rather than by the code under test.
QMap<QString, QString> sidecarOf(const QString& model) {
    QMap<QString, QString> keys;
    for (const QByteArray& line : linesOf(model + ".meta")) {
        const qsizetype eq = line.indexOf('=');
        if (eq > 0 && !line.startsWith('#')) {
            keys.insert(QString::fromUtf8(line.left(eq)), QString::fromUtf8(line.mid(eq + 1)));
        }
    }
    return keys;
}

// The value of a "key value" line of libsvm's model header.
QString modelHeader(const QString& model, const QByteArray& key) {
    for (const QByteArray& line : linesOf(model)) {
        if (line.startsWith(key + ' ')) {
            return QString::fromUtf8(line.mid(key.size() + 1)).trimmed();
        }
    }
    return {};
}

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
        // What the shipped model's files say: its sidecar (resources/control/
        // default-svr.model.meta) and its libsvm header's support vector count.
        const QMap<QString, QString> meta = sidecarOf(kModel);
        const QString text = panel.description();
        QVERIFY2(text.contains(QStringLiteral("default-svr.model\n%1 support vectors of %2, rbf "
                                              "kernel")
                                   .arg(modelHeader(kModel, "total_sv"),
                                        meta["feature.1"] == "com_e_m"
                                            ? QStringLiteral("the CoM's error and its change")
                                            : QStringLiteral("e and Δe"))),
                 qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("trained on default-svr-training.csv (%1 rows)")
                                  .arg(meta["training.rows"])));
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
