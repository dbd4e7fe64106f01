// Sessions ▸ Train SVR… (issue 14): the dialog trains on the PD teacher's rows of walks of the
// real simulator (lock-step) recorded by the live loop, off the GUI thread, charts the CV error
// of every grid point and the model over the teacher's points, saves model + scale + sidecar
// (which names the sessions relative to the model), and Load into controller makes the model
// the controller panel's pending one, never the running one. A second training (the default
// grid) is cancelled: cancelled at once, nothing reported or kept after, its thread ends with
// the fit it was in. A session without the teacher and a grid that does not parse are refused
// with why. Oracles: the recorded samples as SessionReader reads them (the teacher's rows are
// the walking and stopping samples), the targets' spread (a model that learned is closer).
#include "TrainingWiring.h"

#include "control/Sidecar.h"
#include "control/SvrFiles.h"
#include "session/SessionMetadata.h"
#include "session/SessionReader.h"
#include "session/SessionWriter.h"
#include "widgets/ControllerPanel.h"
#include "widgets/SvrTrainingCharts.h"
#include "widgets/SvrTrainingDialog.h"

#include "tst_RecordedWalk.h"

#include <QAction>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <vector>

using namespace zmp;

constexpr int kPatience_ms = zmp::test::kPatienceMs; // the machine may be busy

namespace {

// A walk at 100 Hz under `controller` written directly (for the refusal: no PD teacher).
void writeWalk(const QString& path, const char* controller, int rows) {
    session::SessionMetadata m;
    m.robotId = "sim";
    session::SessionWriter writer(path.toStdString(), m);
    std::vector<session::LoopSample> samples;
    for (int i = 0; i < rows; ++i) {
        session::LoopSample s;
        s.period = static_cast<std::uint64_t>(i);
        s.arrival_ns = 1'000'000'000 + i * 10'000'000LL;
        s.robotTime_s = 0.01 * i;
        s.state = session::LoopState::Walking;
        s.step = 1 + i / 200;
        s.error_m = 0.006 * std::sin(0.031 * i);
        samples.push_back(s);
    }
    const std::vector<session::ParameterSetRecord> sets{
        {0, 1'000'000'000, 1, std::string(R"({"controller":")") + controller + "\"}"}};
    writer.write(samples, {}, sets);
    writer.close("walked");
}

// The teacher's rows of a recording of the PD controller: its walking and stopping samples.
int teacherRows(const QString& path) {
    session::SessionReader reader(path.toStdString());
    int rows = 0;
    for (const session::LoopSample& s : reader.samples()) {
        rows += s.state == session::LoopState::Walking || s.state == session::LoopState::Stopping;
    }
    return rows;
}

} // namespace

class TestSvrTraining : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QMainWindow window_;
    QMenu* menu_ = nullptr;
    widgets::ControllerPanel* controller_ = nullptr;
    app::TrainingWiring* wiring_ = nullptr;
    int rows_ = 0;  // pd-1's teacher rows
    int rows2_ = 0; // pd-2's

    widgets::SvrTrainingDialog& dialog() { return *wiring_->dialog(); }

    void setGrid(const QString& c, const QString& epsilon, const QString& gamma) {
        dialog().findChild<QLineEdit*>("svrGridC")->setText(c);
        dialog().findChild<QLineEdit*>("svrGridEpsilon")->setText(epsilon);
        dialog().findChild<QLineEdit*>("svrGridGamma")->setText(gamma);
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QDir(dir_.path()).mkdir("sessions");
        QDir(dir_.path()).mkdir("models");
        for (const char* name : {"sessions/pd-1.db", "sessions/pd-2.db"}) {
            test::WalkScript script;
            script.steps = 1;
            script.editMidWalk = false;
            const QString failed = test::recordSimulatedWalk(dir_.filePath(name), script, nullptr);
            QVERIFY2(failed.isEmpty(), qPrintable(failed));
        }
        rows_ = teacherRows(dir_.filePath("sessions/pd-1.db"));
        rows2_ = teacherRows(dir_.filePath("sessions/pd-2.db"));
        QVERIFY(rows_ > 100 && rows2_ > 100); // a 2 s step at 100 Hz
        writeWalk(dir_.filePath("sessions/none.db"), "none", 100);
        menu_ = window_.menuBar()->addMenu("Sessions");
        controller_ = new widgets::ControllerPanel(&window_);
        wiring_ = new app::TrainingWiring(window_, *menu_, *controller_);
        QAction* action = menu_->findChild<QAction*>("actionTrainSvr");
        QVERIFY(action);
        action->trigger();
        QVERIFY(wiring_->dialog());
        QVERIFY(dialog().isVisible());
    }

    void trainsSavesAndLoadsPending() {
        dialog().setSessions(
            {dir_.filePath("sessions/pd-1.db"), dir_.filePath("sessions/pd-2.db")});
        setGrid("1, 10", "0.1", "0.5, 2");
        dialog().findChild<QSpinBox*>("svrFolds")->setValue(3);
        QSignalSpy finished(&dialog().run(), &widgets::SvrTrainingRun::finished);
        QSignalSpy progress(&dialog().run(), &widgets::SvrTrainingRun::progress);
        QSignalSpy rowsRead(&dialog().run(), &widgets::SvrTrainingRun::rowsRead);
        QVERIFY(dialog().train());
        QVERIFY(dialog().run().running()); // off the GUI thread: train() returned at once
        QVERIFY(!dialog().findChild<QPushButton*>("svrTrain")->isEnabled());
        QVERIFY(dialog().findChild<QPushButton*>("svrCancel")->isEnabled());
        QVERIFY(finished.wait(kPatience_ms));
        QCOMPARE(rowsRead.size(), 1);
        QCOMPARE(rowsRead.first().at(0).toInt(), rows_ + rows2_);
        QCOMPARE(rowsRead.first().at(1).toInt(), 2);
        QCOMPARE(static_cast<int>(progress.size()), 4 * 3 + 1); // every fit reported
        QCOMPARE(progress.last().at(0).toInt(), 13);
        QCOMPARE(dialog().findChild<QProgressBar*>("svrProgress")->value(), 13);

        QCOMPARE(dialog().charts().gridPoints().size(), std::size_t(4));
        for (const QPointF& p : dialog().charts().gridPoints()) {
            QVERIFY(p.y() > 0 && std::isfinite(p.y()));
        }
        QCOMPARE(dialog().charts().teacherPointCount(), std::size_t(rows_ + rows2_));
        const auto curves = dialog().charts().surfaceCurves();
        QCOMPARE(curves.size(), std::size_t(3));
        for (const auto& curve : curves) {
            QCOMPARE(curve.size(), std::size_t(101));
        }
        // The model learned the teacher: its error is below the corrections' own spread.
        const control::TrainingResult& result = *dialog().run().result();
        QVERIFY2(result.trainingRmse_rad < control::targetSpread(dialog().run().samples()),
                 qPrintable(QString::number(result.trainingRmse_rad)));
        QVERIFY(dialog().findChild<QLabel*>("svrResult")->text().contains("support vectors"));

        // Not loaded by itself; Load waits for a save.
        QVERIFY(!controller_->pending());
        QVERIFY(!dialog().findChild<QPushButton*>("svrLoad")->isEnabled());
        const QString model = dir_.filePath("models/teacher.svr");
        QVERIFY2(dialog().saveTo(model), qPrintable(dialog().status()));
        const control::Sidecar meta =
            control::loadSidecar(control::sidecarPathFor(model.toStdString()));
        QCOMPARE(meta.get("training.file.1").value_or(""), std::string("../sessions/pd-1.db"));
        QCOMPARE(meta.get("training.file.1.rows").value_or(""), std::to_string(rows_));
        QCOMPARE(meta.get("training.file.2").value_or(""), std::string("../sessions/pd-2.db"));
        QCOMPARE(meta.get("selection").value_or(""), std::string("cross-validation"));
        QVERIFY(meta.get("training.sha256").has_value());
        QVERIFY(QFile::exists(model + ".scale"));

        // Refused: writing over a session it was trained on (the session is left whole).
        const QByteArray before = [&] {
            QFile f(dir_.filePath("sessions/pd-1.db"));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        QVERIFY(!dialog().saveTo(dir_.filePath("sessions/pd-1.db")));
        QVERIFY(dialog().status().startsWith("Refused"));
        QFile after(dir_.filePath("sessions/pd-1.db"));
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), before);

        QSignalSpy pending(controller_, &widgets::ControllerPanel::pendingChanged);
        dialog().findChild<QPushButton*>("svrLoad")->click();
        QCOMPARE(static_cast<int>(pending.size()), 1);
        QVERIFY(controller_->pending());
        QVERIFY(!controller_->running()); // pending, never applied by itself
        QCOMPARE(QString::fromStdString(controller_->pending()->modelPath.string()), model);
    }

    // The default grid (32 points x 5 folds + 1 = 161 fits), cancelled after its first fit:
    // cancelled() before Cancel's click returns, finished() never, nothing reported or kept
    // after; the thread ends with the fit it was in.
    void cancelsASecondTraining() {
        dialog().setSessions(
            {dir_.filePath("sessions/pd-1.db"), dir_.filePath("sessions/pd-2.db")});
        setGrid("0.1, 1, 10, 100", "0.01, 0.1", "0.1, 0.5, 2, 8");
        dialog().findChild<QSpinBox*>("svrFolds")->setValue(5);
        QSignalSpy progress(&dialog().run(), &widgets::SvrTrainingRun::progress);
        QSignalSpy points(&dialog().run(), &widgets::SvrTrainingRun::pointFinished);
        QSignalSpy finished(&dialog().run(), &widgets::SvrTrainingRun::finished);
        QSignalSpy cancelled(&dialog().run(), &widgets::SvrTrainingRun::cancelled);
        QVERIFY(dialog().train());
        QVERIFY(!dialog().run().result()); // the first training's is not this one's
        QVERIFY(progress.wait(kPatience_ms));
        QElapsedTimer clock;
        clock.start();
        dialog().findChild<QPushButton*>("svrCancel")->click();
        QCOMPARE(static_cast<int>(cancelled.size()), 1); // at once
        QVERIFY(!dialog().run().running());
        QVERIFY(dialog().status().contains("cancelled"));
        QVERIFY(dialog().findChild<QPushButton*>("svrTrain")->isEnabled());
        const qsizetype reported = progress.size();
        const qsizetype chartedPoints = points.size();
        QTRY_COMPARE_WITH_TIMEOUT(dialog().run().draining(), 0, kPatience_ms);
        qInfo("the cancelled training's thread ended %lld ms after Cancel, after %lld of 161 fits",
              static_cast<long long>(clock.elapsed()), static_cast<long long>(reported));
        QCOMPARE(progress.size(), reported); // nothing more from it
        QCOMPARE(points.size(), chartedPoints);
        QVERIFY(reported < 161);
        QCOMPARE(static_cast<int>(finished.size()), 0);
        QVERIFY(!dialog().run().result());
        QVERIFY(!dialog().findChild<QPushButton*>("svrSave")->isEnabled());
        QVERIFY(!dialog().saveTo(dir_.filePath("models/cancelled.svr")));
        QVERIFY(!QFile::exists(dir_.filePath("models/cancelled.svr")));
    }

    void refusesASessionWithoutTheTeacher() {
        dialog().setSessions({dir_.filePath("sessions/none.db")});
        setGrid("1", "0.1", "0.5");
        QSignalSpy failed(&dialog().run(), &widgets::SvrTrainingRun::failed);
        QVERIFY(dialog().train());
        QVERIFY(failed.wait(kPatience_ms));
        const QString why = failed.first().first().toString();
        QVERIFY2(why.contains("none.db") && why.contains("no walk under a teacher (pd or com)") &&
                     why.contains("none"),
                 qPrintable(why));
        QVERIFY(dialog().status().contains(why));
    }

    void refusesAGridThatDoesNotParse() {
        dialog().setSessions({dir_.filePath("sessions/pd-1.db")});
        setGrid("1, ten", "0.1", "0.5");
        QVERIFY(!dialog().train());
        QVERIFY(dialog().status().contains("C"));
        QCOMPARE(dialog().findChild<QLineEdit*>("svrGridC")->text(), QStringLiteral("1, ten"));
        setGrid("1", "0.1", "-2");
        QVERIFY(!dialog().train());
        QVERIFY(dialog().status().contains("γ"));
        QVERIFY(!dialog().run().running());
    }
};

QTEST_MAIN(TestSvrTraining)
#include "tst_SvrTraining.moc"
