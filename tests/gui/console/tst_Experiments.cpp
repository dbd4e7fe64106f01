// The console's Experiments menu (issue 15), offscreen, on the real twin (lock-step) and real
// session files: a short Table 2 run from the menu to its end, its table's numbers against
// `zmpctl experiment table2 --json` for the same seed, run as a process (an independent path: the
// command line, its own walks); Cancel of a running sweep stops it and the window reports the
// cells that walked and those cancelled; the sessions' folder opens in the Sessions dock; a value
// out of range is refused where typed and kept; no dialog is modal while the walks run.
#include "ConsoleSession.h"
#include "ExperimentsWiring.h"
#include "MainWindow.h"

#include "robot/DescriptionLoader.h"
#include "widgets/ExperimentDialog.h"
#include "widgets/ExperimentWindow.h"
#include "widgets/SessionBrowser.h"
#include "widgets/SessionTableModel.h"

#include "tst_ConsoleWindow.h"
#include "tst_Patience.h"
#include "tst_ProgramRun.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace zmp;

namespace {

/// The leading number of a cell ("0.412 ± 0.003", "0.412"); NaN when there is none.
double leadingNumber(const QString& text) {
    bool ok = false;
    const double v = text.section(QLatin1Char(' '), 0, 0).toDouble(&ok);
    return ok ? v : NAN;
}

QStringList sessionPathsOf(const widgets::SessionBrowser& browser) {
    QStringList paths;
    const auto* model = browser.model();
    for (int r = 0; r < model->rowCount(); ++r) {
        paths << QFileInfo(
                     model->index(r, 0).data(widgets::SessionTableModel::kPathRole).toString())
                     .absoluteFilePath();
    }
    return paths;
}

void fill(widgets::ExperimentDialog& d, const QList<std::pair<QString, QString>>& fields) {
    for (const auto& [option, text] : fields) {
        d.field(option)->setText(text);
    }
}

QStringList sessionFilesIn(const QString& folder) {
    QStringList paths;
    for (const QFileInfo& f : QDir(folder).entryInfoList({"*.db"}, QDir::Files)) {
        paths << f.absoluteFilePath();
    }
    return paths;
}

} // namespace

class TestExperiments : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    app::ExperimentsWiring* wiring(QWidget& window) {
        return window.findChild<app::ExperimentsWiring*>(QStringLiteral("experimentsWiring"));
    }

    widgets::ExperimentDialog* ask(QWidget& window, const char* action) {
        auto* menu = window.findChild<QMenu*>(QStringLiteral("experimentsMenu"));
        auto* a = window.findChild<QAction*>(QLatin1String(action));
        if (!menu || !a || !menu->actions().contains(a)) {
            return nullptr;
        }
        a->trigger();
        return wiring(window)->dialog();
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(dir_.isValid());
    }

    void aValueOutOfRangeIsRefusedWhereTyped() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        widgets::ExperimentDialog* d = ask(window, "actionExperiment_sweep");
        QVERIFY(d);
        QVERIFY(d->isVisible());
        QVERIFY(!d->isModal());
        QVERIFY(d->findChild<QLabel*>(QStringLiteral("twinNote"))
                    ->text()
                    .contains(QStringLiteral("never on the connected robot")));
        d->field("steps")->setText(QStringLiteral("0"));
        d->field("alpha")->setText(QStringLiteral("0:2:3"));
        d->runButton()->click();
        QVERIFY2(d->message().contains(QStringLiteral("--steps")), qPrintable(d->message()));
        QCOMPARE(d->field("steps")->text(), QStringLiteral("0")); // kept as typed
        QVERIFY(!wiring(window)->window());                       // nothing ran
        d->field("steps")->setText(QStringLiteral("1"));
        d->runButton()->click();
        QVERIFY2(d->message().contains(QStringLiteral("--alpha")), qPrintable(d->message()));
        QCOMPARE(d->field("alpha")->text(), QStringLiteral("0:2:3"));
        QVERIFY(!wiring(window)->window());
    }

    void table2FromTheMenuGivesZmpctlsNumbers() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        window.show();
        widgets::ExperimentDialog* d = ask(window, "actionExperiment_table2");
        QVERIFY(d);
        const QString folder = dir_.filePath(QStringLiteral("console-table2"));
        // The smallest Table 2 the command allows: one seed, one step, one controller.
        fill(*d, {{"seeds", "1"}, {"steps", "1"}, {"workers", "2"}, {"output", folder}});
        d->controllerBox(QStringLiteral("svr"))->setChecked(false);
        d->controllerBox(QStringLiteral("pd"))->setChecked(false);
        d->controllerBox(QStringLiteral("com"))->setChecked(false);
        d->runButton()->click();
        widgets::ExperimentWindow* view = wiring(window)->window();
        QVERIFY2(view, qPrintable(d ? d->message() : QString()));
        // While it walks, nothing modal stands between the operator and the emergency stop.
        QVERIFY(!QApplication::activeModalWidget());
        QVERIFY(window.findChild<QPushButton*>(QStringLiteral("emergencyButton"))->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(view->status().startsWith(QStringLiteral("Finished")),
                                 test::kPatienceMs);
        // A line per walk: 2 gaits × 3 references.
        QCOMPARE(view->lines()->toPlainText().split('\n', Qt::SkipEmptyParts).size(), 6);
        QCOMPARE(view->progress()->value(), 6);

        const auto cli = test::runProgram(
            QStringLiteral(ZMPCTL_PATH),
            {"experiment", "table2", "--seeds", "1", "--steps", "1", "--controllers", "none",
             "--workers", "2", "--json", "--output", dir_.filePath(QStringLiteral("cli-table2"))},
            {{}, test::kPatienceMs, QProcessEnvironment::systemEnvironment(), {}});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        const QJsonObject json = QJsonDocument::fromJson(cli.out).object();
        const QJsonArray rows = json.value("rows").toArray();
        QTableWidget* table = view->table();
        QCOMPARE(table->rowCount(), rows.size());
        QStringList header;
        for (int c = 0; c < table->columnCount(); ++c) {
            header << table->horizontalHeaderItem(c)->text();
        }
        const int xnColumn = header.indexOf(QStringLiteral("XN_RMS"));
        const int nmColumn = header.indexOf(QStringLiteral("NM_RMS (deg)"));
        const int walkedColumn = header.indexOf(QStringLiteral("walked"));
        QVERIFY(xnColumn >= 0 && nmColumn >= 0 && walkedColumn >= 0);
        for (int r = 0; r < rows.size(); ++r) {
            const QJsonObject row = rows[r].toObject();
            QCOMPARE(table->item(r, 1)->text(), row.value("reference").toString());
            QCOMPARE(table->item(r, 2)->text(), row.value("controller").toString());
            QCOMPARE(table->item(r, walkedColumn)->text(), QStringLiteral("%1/%2")
                                                               .arg(row.value("walked").toInt())
                                                               .arg(row.value("walks").toInt()));
            if (row.value("walked").toInt() == 0) { // no mean: "-" on both sides
                QCOMPARE(table->item(r, xnColumn)->text(), QStringLiteral("-"));
                QVERIFY(row.value("xn_rms").toObject().value("mean").isNull());
                continue;
            }
            const double xn = row.value("xn_rms").toObject().value("mean").toDouble(NAN);
            const double nm = row.value("nm_rms_deg").toObject().value("mean").toDouble(NAN);
            const double shownXn = leadingNumber(table->item(r, xnColumn)->text());
            const double shownNm = leadingNumber(table->item(r, nmColumn)->text());
            // Shown to 3 and 2 decimals; two runs of the twin agree to about ±0.002
            // (docs/results.md: the robot stands in real time before its walk).
            QVERIFY2(std::fabs(shownXn - xn) < 0.01,
                     qPrintable(QStringLiteral("row %1: XN_RMS %2 shown, %3 by zmpctl")
                                    .arg(r)
                                    .arg(shownXn)
                                    .arg(xn)));
            QVERIFY2(std::fabs(shownNm - nm) < 0.05,
                     qPrintable(QStringLiteral("row %1: NM_RMS %2 shown, %3 by zmpctl")
                                    .arg(r)
                                    .arg(shownNm)
                                    .arg(nm)));
        }

        // Every walk a session in the folder, and the folder in the Sessions dock.
        auto* browser = window.findChild<widgets::SessionBrowser*>();
        QVERIFY(browser->folders().contains(folder));
        const QStringList files = sessionFilesIn(folder);
        QCOMPARE(files.size(), 6);
        QTRY_VERIFY_WITH_TIMEOUT(
            [&] {
                const QStringList listed = sessionPathsOf(*browser);
                for (const QString& f : files) {
                    if (!listed.contains(f)) {
                        return false;
                    }
                }
                return true;
            }(),
            test::kPatienceMs);
    }

    void cancelOfASweepReportsWhatFinished() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        window.show();
        widgets::ExperimentDialog* d = ask(window, "actionExperiment_sweep");
        QVERIFY(d);
        const QString folder = dir_.filePath(QStringLiteral("console-sweep"));
        fill(*d, {{"alpha", "0:0.25:6"},
                  {"h", "0.2:0.7:6"},
                  {"steps", "1"},
                  {"workers", "1"},
                  {"output", folder}});
        d->choice("controller")->setCurrentText(QStringLiteral("none"));
        d->runButton()->click();
        widgets::ExperimentWindow* view = wiring(window)->window();
        QVERIFY2(view, qPrintable(d ? d->message() : QString()));
        QTRY_VERIFY_WITH_TIMEOUT(!view->lines()->toPlainText().isEmpty(), test::kPatienceMs);
        QElapsedTimer clock;
        clock.start();
        view->cancelButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(view->status().startsWith(QStringLiteral("Cancelled")),
                                 test::kPatienceMs);
        qInfo("cancelled after %lld ms", static_cast<long long>(clock.elapsed()));
        QVERIFY2(view->progress()->value() < 36, qPrintable(view->status()));

        // The table: every cell, those that walked with their numbers, the others cancelled.
        QTableWidget* table = view->table();
        QCOMPARE(table->rowCount(), 36);
        int walked = 0, cancelled = 0;
        for (int r = 0; r < table->rowCount(); ++r) {
            const QString mark = table->item(r, 5)->text();
            if (mark == QStringLiteral("cancelled")) {
                ++cancelled;
                QCOMPARE(table->item(r, 2)->text().section('/', 0, 0), QStringLiteral("0"));
            } else if (table->item(r, 2)->text() == QStringLiteral("1/1")) {
                ++walked;
                QVERIFY(std::isfinite(leadingNumber(table->item(r, 3)->text())));
            }
        }
        QVERIFY2(walked >= 1, qPrintable(view->lines()->toPlainText()));
        QVERIFY(cancelled >= 1);
        QVERIFY(walked + cancelled <= 36);
        QVERIFY(view->heatMap());
        QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("sweep-heatmap.png"))));
        auto* browser = window.findChild<widgets::SessionBrowser*>();
        QVERIFY(browser->folders().contains(folder));
        QVERIFY(sessionFilesIn(folder).size() >= walked);
    }
};

QTEST_MAIN(TestExperiments)
#include "tst_Experiments.moc"
