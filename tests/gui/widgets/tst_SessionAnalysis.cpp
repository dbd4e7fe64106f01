// α_e, H_e and the H law from recorded walks in the console's widgets (issue 14), offscreen, on
// three walks recorded by the real simulator at three swing times (`zmpctl walk --simulate
// --record`) and one written by hand whose ZMP left the foot (H_e = 1.5). The estimate dialog's
// Use puts into the pending set the numbers `zmpctl session estimate --json` prints on the same
// files (an independent program run); the H-law editor's line is the least-squares line computed
// here in closed form over (T_s, H_e) points whose H_e is computed here from `zmpctl session
// export`'s CSV (eq. 10 by hand); Apply puts its slope and intercept into the pending set; nothing
// is applied.
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "session/SessionEstimates.h"
#include "widgets/EstimateDialog.h"
#include "widgets/HLawEditor.h"
#include "widgets/ParameterPanel.h"
#include "widgets/ReferencePreview.h"

#include "tst_ProgramRun.h"
#include "tst_RecordedWalks.h"
#include "tst_SwingOracle.h"
#include "tst_SwingSession.h"

#include <QCheckBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace zmp;

namespace {

using Run = test::ProgramRun;
using zmp::test::zmpctl;

loop::ParameterSet defaults() {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel());
}

session::SessionEstimates estimatesOf(const QStringList& paths) {
    std::vector<std::string> files;
    for (const QString& p : paths) {
        files.push_back(QFile::encodeName(p).toStdString());
    }
    return session::SessionEstimates::of(files);
}

bool near(double a, double b, double tolerance = 1e-12) {
    return std::fabs(a - b) <= tolerance * std::max(1.0, std::fabs(b));
}

QString choiceOf(const widgets::ParameterPanel& panel, const char* name) {
    const auto& model = panel.running().model();
    return QString::fromStdString(model.choice(panel.pendingSet().values(), name));
}

} // namespace

class TestSessionAnalysis : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QStringList walks_;
    const QList<double> swingTimes_{1.6, 2.0, 2.4};
    QString wild_; // H_e = 1.5 at T_s = 2.2: the ZMP left the foot
    robot::RobotDescription robot_ = robot::paperRobot();

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<loop::ParameterSetPtr>();
        QVERIFY(dir_.isValid());
        for (double ts : swingTimes_) {
            const QString db = dir_.filePath(QStringLiteral("walk-%1.db").arg(ts));
            const QString failed = test::recordSimulatedWalk(QStringLiteral(ZMPCTL_PATH), db, ts);
            QVERIFY2(failed.isEmpty(), qPrintable(failed));
            walks_ << db;
        }
        wild_ = dir_.filePath(QStringLiteral("wild.db"));
        test::writeSwingSession(wild_, 2.2, 1.5);
    }

    void estimateIntoPendingAsZmpctlSays() {
        const Run r = zmpctl(QStringList{"session", "estimate", "--json"} + walks_);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonArray sessions = o["sessions"].toArray();
        QCOMPARE(sessions.size(), 3);

        widgets::ParameterPanel panel(defaults(), robot_);
        QSignalSpy sent(&panel, &widgets::ParameterPanel::edited);
        widgets::EstimateDialog dialog(panel);
        dialog.setEstimates(estimatesOf(walks_));
        dialog.show();
        QTableWidget* table = dialog.table();
        QCOMPARE(table->rowCount(), 4); // three sessions and all of them
        QCOMPARE(dialog.pooledRow(), 3);
        QCOMPARE(dialog.chosenRow(), 3); // over all, unless the operator chooses one
        for (int i = 0; i < 3; ++i) {
            const QJsonObject s = sessions[i].toObject();
            QCOMPARE(table->item(i, widgets::EstimateDialog::SessionColumn)->text(),
                     QFileInfo(walks_[i]).fileName());
            const auto e = dialog.estimateAt(i);
            QVERIFY(e && e->alphaE);
            QVERIFY(near(*e->alphaE, s["alpha_e"].toDouble()));
            QVERIFY(near(e->hE, s["h_e"].toDouble()));
            QCOMPARE(e->steps, s["steps"].toInt());
            QCOMPARE(table->item(i, widgets::EstimateDialog::SwingTimeColumn)->text(),
                     QString::number(swingTimes_[i], 'f', 2));
        }

        QVERIFY(dialog.useButton()->isEnabled());
        QTest::mouseClick(dialog.useButton(), Qt::LeftButton);
        QVERIFY2(near(panel.pendingValue(loop::param::kAlpha), o["alpha_e"].toDouble()),
                 qPrintable(dialog.message()));
        QVERIFY(near(panel.pendingValue(loop::param::kH), o["h_e"].toDouble()));
        QCOMPARE(choiceOf(panel, loop::param::kReference), QStringLiteral("proposed"));
        QCOMPARE(choiceOf(panel, loop::param::kHMode), QStringLiteral("constant"));
        QVERIFY(dialog.message().contains(QStringLiteral("not applied")));
        // Pending, shown in the preview, never applied.
        QVERIFY(panel.hasPendingChanges());
        QCOMPARE(sent.count(), 0);
        QCOMPARE(panel.running().value(loop::param::kAlpha), defaults().value(loop::param::kAlpha));
        QVERIFY2(panel.preview()->readout().contains(
                     QStringLiteral("constant H = %1")
                         .arg(QString::number(o["h_e"].toDouble(), 'f', 3))),
                 qPrintable(panel.preview()->readout()));

        // One session's row puts that session's numbers in.
        table->selectRow(1);
        QVERIFY(dialog.use());
        QVERIFY(near(panel.pendingValue(loop::param::kAlpha),
                     sessions[1].toObject()["alpha_e"].toDouble()));
        QVERIFY(
            near(panel.pendingValue(loop::param::kH), sessions[1].toObject()["h_e"].toDouble()));
        QCOMPARE(sent.count(), 0);
    }

    void anHOutsideZeroOneIsShownAndPutInOnlyWhenChosen() {
        const QString bogus = dir_.filePath(QStringLiteral("not-a-session.db"));
        {
            QFile f(bogus);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is no SQLite file\n");
        }
        widgets::ParameterPanel panel(defaults(), robot_);
        widgets::EstimateDialog dialog(panel);
        dialog.setEstimates(estimatesOf({walks_[0], wild_, bogus}));
        QTableWidget* table = dialog.table();
        QCOMPARE(table->rowCount(), 4);
        // The file that is no session: a row saying why, no numbers.
        QVERIFY(!dialog.estimateAt(2));
        QVERIFY2(!table->item(2, widgets::EstimateDialog::NoteColumn)->text().isEmpty(),
                 "the unreadable file says why");
        // The walk whose ZMP left the foot: shown with why.
        table->selectRow(1);
        QVERIFY(near(dialog.estimateAt(1)->hE, 1.5));
        const QString note = table->item(1, widgets::EstimateDialog::NoteColumn)->text();
        QVERIFY2(note.contains(QStringLiteral("left the foot")), qPrintable(note));
        QVERIFY(dialog.clampBox()->isEnabled());
        QVERIFY(!dialog.clampBox()->isChecked());
        // Use leaves H as it was (α_e = 0 goes in), and says why.
        const double h = panel.pendingValue(loop::param::kH);
        QVERIFY(dialog.use());
        QCOMPARE(panel.pendingValue(loop::param::kH), h);
        QVERIFY(near(panel.pendingValue(loop::param::kAlpha), 0.0));
        QVERIFY2(dialog.message().contains(QStringLiteral("H left as it is")) &&
                     dialog.message().contains(QStringLiteral("left the foot")),
                 qPrintable(dialog.message()));
        // Chosen by the operator: H = 1, clamped, and said.
        dialog.clampBox()->setChecked(true);
        QVERIFY(dialog.use());
        QCOMPARE(panel.pendingValue(loop::param::kH), 1.0);
        QVERIFY2(dialog.message().contains(QStringLiteral("clamped")),
                 qPrintable(dialog.message()));
        // A walk in range: nothing to choose.
        table->selectRow(0);
        QVERIFY(!dialog.clampBox()->isEnabled());
    }

    void useNeverReplacesATypedValue() {
        widgets::ParameterPanel panel(defaults(), robot_);
        widgets::EstimateDialog dialog(panel);
        dialog.setEstimates(estimatesOf({walks_[0]}));
        panel.show();
        // α typed, not entered: Use would show every field anew, so it refuses, saying why.
        auto* alpha = qobject_cast<QLineEdit*>(panel.editor(loop::param::kAlpha));
        QVERIFY(alpha);
        alpha->setFocus();
        QTest::keyClick(alpha, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(alpha, QStringLiteral("0.2"));
        QVERIFY(!dialog.use());
        QCOMPARE(alpha->text(), QStringLiteral("0.2"));
        QCOMPARE(panel.pendingValue(loop::param::kAlpha), defaults().value(loop::param::kAlpha));
        QVERIFY2(dialog.message().contains(QStringLiteral("typed and not entered")),
                 qPrintable(dialog.message()));
        // Entered, it is the operator's pending value; Use may then put the estimate in.
        QTest::keyClick(alpha, Qt::Key_Return);
        QCOMPARE(panel.pendingValue(loop::param::kAlpha), 0.2);
        QVERIFY2(dialog.use(), qPrintable(dialog.message()));
        QVERIFY(panel.pendingValue(loop::param::kAlpha) != 0.2);
    }

    void hLawEditorFitsTheLeastSquaresLine() {
        // The oracle: (T_s, H_e) with H_e by eq. 10 from each walk's exported CSV, by hand.
        std::vector<std::pair<double, double>> points;
        for (int i = 0; i < walks_.size(); ++i) {
            const Run exported = zmpctl({"session", "export", walks_[i]});
            QCOMPARE(exported.exitCode, 0);
            test::Extremes e;
            QVERIFY(test::addExport(exported.out, 0, test::kSwingSessionSensorX_m, e) > 0);
            points.emplace_back(swingTimes_[i], e.hE());
        }
        const test::Line oracle = test::leastSquares(points);

        widgets::ParameterPanel panel(defaults(), robot_);
        QSignalSpy sent(&panel, &widgets::ParameterPanel::edited);
        widgets::HLawEditor editor(panel);
        editor.setEstimates(estimatesOf(walks_ + QStringList{wild_}));
        editor.show();
        QVERIFY2(editor.fit(), qPrintable(editor.fitProblem()));
        QVERIFY2(near(editor.fit()->law.slope, oracle.slope, 1e-9), qPrintable(editor.summary()));
        QVERIFY(near(editor.fit()->law.intercept, oracle.intercept, 1e-9));
        QCOMPARE(editor.fit()->points, 3);

        // The points, each naming its session; the one that left the foot apart, saying why.
        const auto fitted = editor.points(widgets::HLawEditor::Series::Fitted);
        QCOMPARE(fitted.size(), std::size_t{3});
        for (std::size_t i = 0; i < 3; ++i) {
            QVERIFY(near(fitted[i].x(), points[i].first));
            QVERIFY(near(fitted[i].y(), points[i].second, 1e-9));
        }
        const auto leftOut = editor.points(widgets::HLawEditor::Series::LeftOut);
        QCOMPARE(leftOut.size(), std::size_t{1});
        QVERIFY(near(leftOut[0].x(), 2.2) && near(leftOut[0].y(), 1.5));
        const QStringList labels = editor.pointLabels();
        for (const QString& path : walks_ + QStringList{wild_}) {
            QVERIFY2(labels.contains(QFileInfo(path).fileName()), qPrintable(labels.join(", ")));
        }
        QTableWidget* table = editor.table();
        QCOMPARE(table->rowCount(), 4);
        const QString why = table->item(3, widgets::HLawEditor::NoteColumn)->text();
        QVERIFY2(why.contains(QStringLiteral("left out")) && why.contains("left the foot"),
                 qPrintable(why));
        // The residuals: H_e less the line's H at each point.
        QCOMPARE(editor.residualBars(), std::size_t{3});
        for (int i = 0; i < 3; ++i) {
            const double residual =
                points[i].second - (oracle.slope * points[i].first + oracle.intercept);
            const double shown =
                table->item(i, widgets::HLawEditor::ResidualColumn)->toolTip().toDouble();
            QVERIFY2(std::fabs(shown - residual) < 1e-9, qPrintable(QString::number(shown)));
        }
        // The lines drawn: the fit and the paper's (eq. 11: H = -0.13 T_s + 0.71).
        for (const QPointF& p : editor.points(widgets::HLawEditor::Series::Line)) {
            QVERIFY(near(p.y(), oracle.slope * p.x() + oracle.intercept, 1e-9));
        }
        const auto paper = editor.points(widgets::HLawEditor::Series::PaperLine);
        QCOMPARE(paper.size(), std::size_t{2});
        for (const QPointF& p : paper) {
            QVERIFY(near(p.y(), -0.13 * p.x() + 0.71));
        }

        // Apply: the slope and intercept pending (the law chosen), nothing sent.
        QVERIFY(editor.applyButton()->isEnabled());
        QTest::mouseClick(editor.applyButton(), Qt::LeftButton);
        QVERIFY(near(panel.pendingValue(loop::param::kHSlope), oracle.slope, 1e-9));
        QVERIFY(near(panel.pendingValue(loop::param::kHIntercept), oracle.intercept, 1e-9));
        QCOMPARE(choiceOf(panel, loop::param::kHMode), QStringLiteral("law"));
        QCOMPARE(choiceOf(panel, loop::param::kReference), QStringLiteral("proposed"));
        QVERIFY(editor.message().contains(QStringLiteral("not applied")));
        QCOMPARE(sent.count(), 0);
        QCOMPARE(panel.running().value(loop::param::kHSlope),
                 defaults().value(loop::param::kHSlope));
    }

    void hLawEditorWithOnePointSaysWhyThereIsNoLine() {
        widgets::ParameterPanel panel(defaults(), robot_);
        widgets::HLawEditor editor(panel);
        editor.setEstimates(estimatesOf({walks_[0], wild_}));
        QVERIFY(!editor.fit());
        QVERIFY2(editor.summary().startsWith(QStringLiteral("No line")),
                 qPrintable(editor.summary()));
        QVERIFY(!editor.applyButton()->isEnabled());
        const double slope = panel.pendingValue(loop::param::kHSlope);
        QVERIFY(!editor.apply());
        QCOMPARE(panel.pendingValue(loop::param::kHSlope), slope);
        QCOMPARE(editor.points(widgets::HLawEditor::Series::Fitted).size(), std::size_t{1});
        QCOMPARE(editor.points(widgets::HLawEditor::Series::LeftOut).size(), std::size_t{1});
    }
};

QTEST_MAIN(TestSessionAnalysis)
#include "tst_SessionAnalysis.moc"
