// widgets::decimalText: a value that rounds to zero reads as zero, without a sign it does not
// have (the H law editor's residuals read "-0.0000"); every other value as QString::number's
// fixed notation, locale-free.
#include "widgets/DecimalText.h"

#include <QtTest>

class TestDecimalText : public QObject {
    Q_OBJECT
private slots:
    void aZeroHasNoSign_data() {
        QTest::addColumn<double>("value");
        QTest::addColumn<int>("decimals");
        QTest::addColumn<QString>("text");
        QTest::newRow("tiny negative") << -0.00004 << 4 << "0.0000";
        QTest::newRow("negative zero") << -0.0 << 4 << "0.0000";
        QTest::newRow("tiny positive") << 0.00004 << 4 << "0.0000";
        QTest::newRow("rounds away from zero") << -0.00005001 << 4 << "-0.0001";
        QTest::newRow("negative") << -0.0123 << 4 << "-0.0123";
        QTest::newRow("two decimals") << -0.004 << 2 << "0.00";
        QTest::newRow("positive") << 0.71 << 3 << "0.710";
    }
    void aZeroHasNoSign() {
        QFETCH(double, value);
        QFETCH(int, decimals);
        QFETCH(QString, text);
        QCOMPARE(zmp::widgets::decimalText(value, decimals), text);
    }
};

QTEST_APPLESS_MAIN(TestDecimalText)
#include "tst_DecimalText.moc"
