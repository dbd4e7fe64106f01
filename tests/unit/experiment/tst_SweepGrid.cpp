// The sweep's grid and its best cell (core/experiment): FROM:TO:N read and refused with the
// option named, the values ending exactly at TO, a fallen or unfinished cell never best however
// low its XN_RMS, ties broken by NM_RMS then the grid's order; the text table's padding.
#include "experiment/Experiment.h"
#include "experiment/ExperimentError.h"
#include "experiment/GridAxis.h"
#include "experiment/Sweep.h"
#include "experiment/TextTable.h"

#include <QtTest>

using namespace zmp::experiment;

namespace {

SweepCell cell(double xn, double nm, CellState state = CellState::Walked) {
    SweepCell c;
    c.state = state;
    c.walks = 1;
    if (state == CellState::Walked) {
        c.xn = {xn};
        c.nm = {nm};
    }
    return c;
}

} // namespace

class TestSweepGrid : public QObject {
    Q_OBJECT
private slots:
    void axisValues() {
        const GridAxis a = parseGridAxis("0:0.3:4", "--alpha", -1, 1);
        const std::vector<double> v = a.values();
        QCOMPARE(v.size(), std::size_t(4));
        QCOMPARE(v.front(), 0.0);
        QCOMPARE(v.back(), 0.3); // exactly, not 0.1 + 0.1 + 0.1
        QVERIFY(std::abs(v[1] - 0.1) < 1e-15);
        QVERIFY(parseGridAxis("0.45:0.45:1", "--h", 0, 1).values() == std::vector<double>{0.45});
        QCOMPARE(parseGridAxis("0.5:0.1:3", "--h", 0, 1).values().back(), 0.1); // downwards
    }

    // The grid's points are the decimals A0 + i·(A1 − A0)/(N − 1) worked out exactly, each the
    // double the compiler reads for that decimal (the literals below are the oracle): the JSON
    // said 0.44999999999999996 and 0.5249999999999999 for 0.3:0.6:5 (0.3 + 0.15 in doubles).
    void axisValuesAreTheDecimalsTyped() {
        QCOMPARE(parseGridAxis("0.3:0.6:5", "--h", 0, 1).values(),
                 (std::vector<double>{0.3, 0.375, 0.45, 0.525, 0.6}));
        QCOMPARE(parseGridAxis("0.45:0.6:4", "--h", 0, 1).values(),
                 (std::vector<double>{0.45, 0.5, 0.55, 0.6}));
        QCOMPARE(parseGridAxis("-0.2:0.3:6", "--alpha", -1, 1).values(),
                 (std::vector<double>{-0.2, -0.1, 0.0, 0.1, 0.2, 0.3}));
        QCOMPARE(parseGridAxis("0.7:0.1:7", "--h", 0, 1).values(),
                 (std::vector<double>{0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1}));
        // Not a terminating decimal: the double nearest a third, as 1.0 / 3 is.
        QCOMPARE(parseGridAxis("0:1:4", "--h", 0, 1).values()[1], 1.0 / 3);
        QCOMPARE(parseGridAxis("0.1:0.2:4", "--h", 0, 1).values()[1], 2.0 / 15);
        // Printed, and in the sessions' names, as the shortest decimal that reads back.
        QCOMPARE(labelNumber(parseGridAxis("0.3:0.6:5", "--h", 0, 1).values()[2]),
                 std::string("0.45"));
        QCOMPARE(labelNumber(0.44999999999999996), std::string("0.44999999999999996"));
        QCOMPARE(labelNumber(1e-7), std::string("1e-07"));
    }

    void axisRefused_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        QTest::newRow("shape") << "0:1"
                               << "--h: '0:1' is not FROM:TO:N";
        QTest::newRow("number") << "0:x:3"
                                << "is not FROM:TO:N (two numbers";
        QTest::newRow("range") << "0:1.5:3"
                               << "leaves [0, 1]";
        QTest::newRow("count") << "0:1:0"
                               << "N outside 1-50";
        QTest::newRow("many") << "0:1:51"
                              << "N outside 1-50";
        QTest::newRow("one between") << "0:1:1"
                                     << "N 1 needs FROM = TO";
        QTest::newRow("several at one") << "0.2:0.2:3"
                                        << "several values at one point";
    }
    void axisRefused() {
        QFETCH(QString, text);
        QFETCH(QString, message);
        try {
            parseGridAxis(text, "--h", 0, 1);
            QFAIL("accepted");
        } catch (const ExperimentUsageError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
        }
    }

    void fallenCellNeverBest() {
        std::vector<SweepCell> cells{cell(0.30, 1.0), cell(0, 0, CellState::Fell), cell(0.25, 1.2),
                                     cell(0, 0, CellState::NotWalked)};
        // A fell cell with walks that walked before the fall still counts as fallen.
        cells[1].xn = {0.01};
        cells[1].nm = {0.5};
        QVERIFY(bestCellOf(cells) == std::optional<std::size_t>(2));
        cells[2].state = CellState::Cancelled;
        QVERIFY(bestCellOf(cells) == std::optional<std::size_t>(0));
    }

    void tiesByNmThenOrder() {
        QVERIFY(bestCellOf({cell(0.2, 1.5), cell(0.2, 1.4), cell(0.2, 1.4)}) ==
                std::optional<std::size_t>(1));
    }

    void noCellWalked() {
        QVERIFY(bestCellOf({cell(0, 0, CellState::Fell)}) == std::nullopt);
        QVERIFY(bestCellOf({}) == std::nullopt);
    }

    void tablePadsByCharacters() {
        TextTable t;
        t.title = "T";
        t.columns = {"a", "b"};
        t.rows = {{"0.2 ± 0.1", "x"}, {"1", ""}};
        t.notes = {"n"};
        QCOMPARE(t.render(), QString("T\na         b\n0.2 ± 0.1 x\n1\nn\n"));
    }
};

QTEST_APPLESS_MAIN(TestSweepGrid)
#include "tst_SweepGrid.moc"
