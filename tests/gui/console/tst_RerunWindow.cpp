// The what-if re-run in the console (issue 14), offscreen: a walk of the real simulator recorded
// by the live loop is opened in a replay window; its Session menu's "Re-run with other
// parameters…" shows the recorded parameters in the parameter panel; another reference chosen
// there and Re-run run on a worker thread (the window answers meanwhile) and show both walks:
// X_ZMP_ref and the corrections overlaid, and both walks' indexes side by side, which are the
// recording's own (session metrics' oracle: core's PerformanceAccumulator over the recorded
// samples) and the re-run's, different. A value typed out of range is refused where it was typed
// and nothing runs; the step plan cannot be changed.
#include "ReplayWindow.h"
#include "RerunWiring.h"

#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"
#include "widgets/ParameterField.h"
#include "widgets/ParameterPanel.h"
#include "widgets/RerunDialog.h"
#include "widgets/RunComparison.h"

#include "tst_Patience.h"
#include "tst_RecordedWalk.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

using namespace zmp;

class TestRerunWindow : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString walk_;

    static widgets::RerunDialog* openDialog(app::ReplayWindow& replay) {
        auto* action = replay.findChild<QAction*>(QStringLiteral("actionRerunReplayed"));
        if (!action)
            return nullptr;
        action->trigger();
        return replay.findChild<widgets::RerunDialog*>();
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        walk_ = dir_.filePath(QStringLiteral("walk.db"));
        test::WalkScript script;
        script.editMidWalk = false;
        const QString failed = test::recordSimulatedWalk(walk_, script, nullptr);
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
    }

    void rerunWithAnotherReferenceShowsBothIndexes() {
        app::ReplayWindow replay(walk_, robot::paperRobot());
        replay.show();
        widgets::RerunDialog* dialog = openDialog(replay);
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        auto* reference =
            qobject_cast<QComboBox*>(dialog->panel()->editor(loop::param::kReference));
        QVERIFY(reference);
        QCOMPARE(reference->currentText().toLower(), QStringLiteral("proposed")); // recorded
        reference->setCurrentIndex(
            reference->findText(QStringLiteral("fixed"), Qt::MatchFixedString));
        QVERIFY(reference->currentIndex() >= 0);
        auto* wiring = replay.findChild<app::RerunWiring*>();
        QVERIFY(wiring);
        QSignalSpy finished(wiring, &app::RerunWiring::finished);
        QTest::mouseClick(dialog->rerunButton(), Qt::LeftButton);
        QVERIFY2(dialog->choice().has_value(), qPrintable(dialog->message()));
        QCOMPARE(dialog->choice()->choices.at(loop::param::kReference), std::string("fixed"));
        QVERIFY(finished.wait(test::kPatienceMs));
        QCOMPARE(finished.first().first().toBool(), true);

        auto* comparison = wiring->comparisonWindow()->findChild<widgets::RunComparison*>();
        QVERIFY(comparison);
        QVERIFY(wiring->comparisonWindow()->windowTitle().contains(QLatin1String("open loop")));
        QTableWidget* table = comparison->indexes();
        QVERIFY(table->rowCount() >= 4); // the walk and its 3 steps
        // The recorded column is the recording's own indexes (eqs. 12-13 over its samples).
        session::SessionReader reader(walk_.toStdString());
        const auto samples = reader.samples();
        const session::WalkIndexes recorded = session::performanceIndexes(samples);
        QCOMPARE(table->item(0, 0)->text(), QString::number(recorded.xnRms, 'f', 4));
        QCOMPARE(table->item(0, 2)->text(), QString::number(recorded.nmRms_deg, 'f', 3));
        QVERIFY(!table->item(0, 1)->text().isEmpty());
        QVERIFY(table->item(0, 1)->text() != table->item(0, 0)->text()); // another reference
        // X_ZMP_ref and the corrections, recorded and re-run, overlaid.
        for (QwtPlot* plot : {comparison->referencePlot(), comparison->correctionPlot()}) {
            const auto curves = plot->itemList(QwtPlotItem::Rtti_PlotCurve);
            QVERIFY(curves.size() >= 2);
            for (const auto* item : curves)
                QVERIFY(static_cast<const QwtPlotCurve*>(item)->dataSize() > 500);
        }
        const QString note = comparison->findChild<QLabel*>(QStringLiteral("rerunNote"))->text();
        QVERIFY(note.contains(QLatin1String("OPEN LOOP")));
        QVERIFY(note.contains(QLatin1String("reference fixed")));
        wiring->comparisonWindow()->close();
        dialog->close();
    }

    void aRefusedValueRunsNothing() {
        app::ReplayWindow replay(walk_, robot::paperRobot());
        widgets::RerunDialog* dialog = openDialog(replay);
        QVERIFY(dialog);
        auto* alpha =
            qobject_cast<widgets::ParameterField*>(dialog->panel()->editor(loop::param::kAlpha));
        QVERIFY(alpha);
        alpha->setFocus();
        alpha->selectAll();
        QTest::keyClicks(alpha, QStringLiteral("7"));
        QTest::keyClick(alpha, Qt::Key_Return);
        QTest::mouseClick(dialog->rerunButton(), Qt::LeftButton);
        QVERIFY(!dialog->choice().has_value());
        QVERIFY(dialog->message().startsWith(QLatin1String("Not re-run")));
        QCOMPARE(alpha->text(), QStringLiteral("7")); // as typed, never replaced
        QVERIFY(!alpha->problem().isEmpty());

        // The step plan is the recording's: shown, not offered (a fresh dialog).
        dialog->close();
        QTRY_VERIFY(!replay.findChild<widgets::RerunDialog*>());
        dialog = openDialog(replay);
        QVERIFY(dialog);
        for (const char* name :
             {loop::param::kStepLength, loop::param::kSwingTime, loop::param::kDsp}) {
            QWidget* editor = dialog->panel()->editor(name);
            QVERIFY2(editor && !editor->isEnabled(), name);
            auto* mark = dialog->findChild<QLabel*>(QStringLiteral("pending-%1").arg(name));
            QVERIFY2(mark && mark->text().contains(QLatin1String("recording")), name);
        }
        dialog->close();
    }

    // Nothing is sent from a re-run's dialog (there is no robot): a value taken by Re-run, or
    // refused, is never marked "sent".
    void noValueLooksSent() {
        app::ReplayWindow replay(walk_, robot::paperRobot());
        widgets::RerunDialog* dialog = openDialog(replay);
        QVERIFY(dialog);
        const auto marks = [dialog] {
            QStringList sent;
            for (auto* mark : dialog->findChildren<QLabel*>()) {
                if (mark->objectName().startsWith(QLatin1String("pending-")) &&
                    mark->text().startsWith(QLatin1String("sent")))
                    sent << mark->objectName();
            }
            return sent;
        };
        auto* alpha =
            qobject_cast<widgets::ParameterField*>(dialog->panel()->editor(loop::param::kAlpha));
        QVERIFY(alpha);
        // Refused: nothing runs, nothing reads "sent".
        alpha->setText(QStringLiteral("7"));
        QTest::mouseClick(dialog->rerunButton(), Qt::LeftButton);
        QVERIFY(!dialog->choice().has_value());
        QVERIFY(dialog->message().startsWith(QLatin1String("Not re-run")));
        QVERIFY2(marks().isEmpty(), qPrintable(marks().join(QStringLiteral(", "))));
        // Taken: the re-run runs with α 0.2, and still nothing reads "sent" (it read "sent, at
        // next step", as if a robot had been sent it).
        alpha->setText(QStringLiteral("0.2"));
        auto* wiring = replay.findChild<app::RerunWiring*>();
        QVERIFY(wiring);
        QSignalSpy finished(wiring, &app::RerunWiring::finished);
        QTest::mouseClick(dialog->rerunButton(), Qt::LeftButton);
        QVERIFY2(dialog->choice().has_value(), qPrintable(dialog->message()));
        QCOMPARE(dialog->choice()->values.at(loop::param::kAlpha), 0.2);
        QVERIFY2(marks().isEmpty(), qPrintable(marks().join(QStringLiteral(", "))));
        QVERIFY(finished.wait(test::kPatienceMs));
        if (wiring->comparisonWindow())
            wiring->comparisonWindow()->close();
        dialog->close();
    }

    void theSessionsMenuHasTheEntry() {
        // The live window's Sessions menu: asking for the file is a file dialog; the entry is
        // there and opens the same dialog (RerunWiring::open) for a file.
        app::ReplayWindow replay(walk_, robot::paperRobot());
        auto* wiring = app::RerunWiring::open(&replay, walk_, robot::paperRobot());
        QVERIFY(wiring);
        QVERIFY(wiring->dialog());
        wiring->dialog()->close();
        const QString text = dir_.filePath(QStringLiteral("text.db"));
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a session\n");
        f.close();
        QTimer::singleShot(0, [] {
            // The message box that says why: closed as the operator would.
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* box = qobject_cast<QMessageBox*>(w))
                    box->accept();
        });
        QVERIFY(!app::RerunWiring::open(&replay, text, robot::paperRobot()));
    }
};

QTEST_MAIN(TestRerunWindow)
#include "tst_RerunWindow.moc"
