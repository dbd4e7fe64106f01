// The per-step metrics dock (issue 13): a row a step as BalanceLoop::stepFinished reports it,
// and the walk's means over its steps (eqs. 12-13) against a hand computation.
#include "widgets/MetricsTable.h"

#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>

using namespace zmp::widgets;

class TestMetricsTable : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aRowAStepAndTheWalksMean() {
        MetricsTable metrics;
        metrics.show();
        QTableWidget* table = metrics.table();
        metrics.addStep(1, 0.10, 1.50, 100);
        QCOMPARE(table->rowCount(), 2); // the step and the mean
        metrics.addStep(2, 0.25, 2.00, 120);
        metrics.addStep(3, 0.43, 4.25, 110);
        QCOMPARE(table->rowCount(), 4);
        QCOMPARE(table->item(1, 0)->text(), QStringLiteral("2"));
        QCOMPARE(table->item(1, 1)->text(), QStringLiteral("120"));
        QCOMPARE(table->item(1, 2)->text(), QStringLiteral("0.250"));
        QCOMPARE(table->item(1, 3)->text(), QStringLiteral("2.00"));
        // By hand: (0.10 + 0.25 + 0.43) / 3 = 0.26; (1.50 + 2.00 + 4.25) / 3 = 2.58333...
        QCOMPARE(table->item(3, 0)->text(), QStringLiteral("walk (3 steps)"));
        QCOMPARE(table->item(3, 1)->text(), QStringLiteral("330"));
        QCOMPARE(table->item(3, 2)->text(), QStringLiteral("0.260"));
        QCOMPARE(table->item(3, 3)->text(), QStringLiteral("2.58"));
        QVERIFY(std::abs(table->item(3, 2)->data(Qt::UserRole).toDouble() - 0.26) < 1e-12);
        QVERIFY(std::abs(table->item(3, 3)->data(Qt::UserRole).toDouble() - 7.75 / 3) < 1e-12);
        QVERIFY(table->item(3, 0)->font().bold());
        QCOMPARE(metrics.walk().steps.size(), std::size_t{3});
    }

    void aNewWalkStartsANewTable() {
        MetricsTable metrics;
        metrics.addStep(1, 0.1, 1.0, 10);
        metrics.beginWalk();
        QCOMPARE(metrics.table()->rowCount(), 0);
        QVERIFY(std::isnan(metrics.walk().xnRms)); // no step: no mean
        metrics.addStep(1, 0.2, 3.0, 10);
        QCOMPARE(metrics.table()->item(1, 0)->text(), QStringLiteral("walk (1 step)"));
        QCOMPARE(metrics.table()->item(1, 2)->text(), QStringLiteral("0.200"));
    }
};

QTEST_MAIN(TestMetricsTable)
#include "tst_MetricsTable.moc"
