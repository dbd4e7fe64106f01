// The Sessions menu's "Estimate α and H…" and "H law…" in the console's window (issue 14),
// offscreen: on the session being replayed, then on the browser's selection; the sessions are
// read off the GUI thread and shown; Use and Apply put values into the parameter panel's
// pending set, and nothing is sent. Oracle: sessions written here whose swing-phase ZMP is known
// (tst_SwingSession.h: H_e = amplitude, α_e = centre / (2 amplitude)); the H-law line through
// them in closed form.
#include "AnalysisWiring.h"
#include "ConsoleSession.h"
#include "MainWindow.h"
#include "ReplayWindow.h"

#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "widgets/EstimateDialog.h"
#include "widgets/HLawEditor.h"
#include "widgets/ParameterPanel.h"

#include "tst_ConsoleWindow.h"
#include "tst_SwingOracle.h"
#include "tst_SwingSession.h"

#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace zmp;

class TestAnalysisWiring : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QStringList paths_;
    const QList<double> swingTimes_{1.6, 2.0, 2.4};
    const QList<double> amplitudes_{0.6, 0.5, 0.4};
    static constexpr double kCentre = 0.1;

    QAction* action(QMainWindow& window, const char* name) {
        return window.findChild<QAction*>(QLatin1String(name));
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<loop::ParameterSetPtr>();
        QVERIFY(dir_.isValid());
        for (int i = 0; i < swingTimes_.size(); ++i) {
            paths_ << dir_.filePath(QStringLiteral("swing-%1.db").arg(i));
            test::writeSwingSession(paths_.last(), swingTimes_[i], amplitudes_[i], kCentre);
        }
    }

    void estimateTheReplayedSessionIntoPending() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        auto* wiring = window.findChild<app::AnalysisWiring*>(QStringLiteral("analysisWiring"));
        QVERIFY(wiring);
        auto* sessions = window.findChild<QMenu*>(QStringLiteral("sessionsMenu"));
        QVERIFY(sessions->actions().contains(action(window, "actionEstimateAlphaH")));
        QVERIFY(sessions->actions().contains(action(window, "actionHLaw")));
        auto* replay = new app::ReplayWindow(paths_[1], session.robot(), &window);
        replay->setWindowFlag(Qt::Window);
        QCOMPARE(wiring->sessionsToUse(), QStringList{paths_[1]});

        auto* panel = window.findChild<widgets::ParameterPanel*>();
        QSignalSpy sent(panel, &widgets::ParameterPanel::edited);
        action(window, "actionEstimateAlphaH")->trigger();
        widgets::EstimateDialog* dialog = wiring->estimateDialog();
        QVERIFY(dialog->isVisible());
        QTRY_COMPARE(dialog->table()->rowCount(), 1); // read on a worker thread
        QVERIFY(dialog->use());
        const double alphaE = kCentre / (2 * amplitudes_[1]);
        QVERIFY2(std::fabs(panel->pendingValue(loop::param::kAlpha) - alphaE) < 1e-12,
                 qPrintable(dialog->message()));
        QVERIFY(std::fabs(panel->pendingValue(loop::param::kH) - amplitudes_[1]) < 1e-12);
        QCOMPARE(sent.count(), 0);
        delete replay;
        QVERIFY(wiring->sessionsToUse().isEmpty());
    }

    void hLawOfTheBrowsersSelection() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        auto* wiring = window.findChild<app::AnalysisWiring*>(QStringLiteral("analysisWiring"));
        wiring->setSelection([this] { return paths_; });
        QCOMPARE(wiring->sessionsToUse(), paths_);
        action(window, "actionHLaw")->trigger();
        widgets::HLawEditor* editor = wiring->hlawEditor();
        QVERIFY(editor->isVisible());
        QTRY_VERIFY(editor->fit().has_value());
        std::vector<std::pair<double, double>> points;
        for (int i = 0; i < swingTimes_.size(); ++i) {
            points.emplace_back(swingTimes_[i], amplitudes_[i]);
        }
        const test::Line line = test::leastSquares(points); // -0.25 T_s + 1.0
        QVERIFY(std::fabs(editor->fit()->law.slope - line.slope) < 1e-9);
        QVERIFY(std::fabs(editor->fit()->law.intercept - line.intercept) < 1e-9);
        auto* panel = window.findChild<widgets::ParameterPanel*>();
        QSignalSpy sent(panel, &widgets::ParameterPanel::edited);
        QVERIFY(editor->apply());
        QVERIFY(std::fabs(panel->pendingValue(loop::param::kHSlope) - line.slope) < 1e-9);
        QVERIFY(std::fabs(panel->pendingValue(loop::param::kHIntercept) - line.intercept) < 1e-9);
        QCOMPARE(sent.count(), 0);
    }
};

QTEST_MAIN(TestAnalysisWiring)
#include "tst_AnalysisWiring.moc"
