// The disturbances' command-line forms (sim/Disturbance): docs/simulator.md's grammar, units
// (N·s, N, s, degrees, newtons, milliseconds) and the refusals that name what is wrong.
#include "sim/Disturbance.h"

#include <QtTest>

#include <numbers>
#include <stdexcept>

using namespace zmp::sim;

class TestSimDisturbance : public QObject {
    Q_OBJECT
private slots:
    void aPushIsAnImpulseOrAForceForADuration() {
        const Disturbance impulse = parsePush("0.4@2.5");
        QCOMPARE(impulse.kind, Disturbance::Kind::Impulse);
        QCOMPARE(impulse.value, 0.4);
        QCOMPARE(impulse.atS, 2.5);
        const Disturbance force = parsePush("-3:0.2@1");
        QCOMPARE(force.kind, Disturbance::Kind::Force);
        QCOMPARE(force.value, -3.0);
        QCOMPARE(force.durationS, 0.2);
        QCOMPARE(force.atS, 1.0);
        QCOMPARE(parsePush("+0.3").atS, 0.0); // at once; '+' for forward is accepted
        QCOMPARE(parsePush("+0.3").value, 0.3);
    }

    void slopeNoiseAndDropHaveTheirUnits() {
        const Disturbance slope = parseSlope("5@3");
        QCOMPARE(slope.kind, Disturbance::Kind::Slope);
        QCOMPARE(slope.value, 5 * std::numbers::pi / 180);
        QCOMPARE(slope.atS, 3.0);
        const Disturbance noise = parseSensorNoise("0.25");
        QCOMPARE(noise.kind, Disturbance::Kind::SensorNoise);
        QCOMPARE(noise.value, 0.25);
        const Disturbance drop = parseLinkDrop("150@4");
        QCOMPARE(drop.kind, Disturbance::Kind::LinkDrop);
        QCOMPARE(drop.durationS, 0.15);
        QCOMPARE(drop.atS, 4.0);
    }

    void badFormsAreRefusedWithAReason_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("reason");
        QTest::newRow("not a number") << "push"
                                      << "hard"
                                      << "'hard' is not a finite number";
        QTest::newRow("empty") << "push"
                               << ""
                               << "is not a finite number";
        QTest::newRow("bad time") << "push"
                                  << "0.3@soon"
                                  << "the time after '@'";
        QTest::newRow("negative time") << "push"
                                       << "0.3@-1"
                                       << "must not be negative";
        QTest::newRow("zero duration") << "push"
                                       << "3:0"
                                       << "duration must be positive";
        QTest::newRow("trailing junk") << "push"
                                       << "0.3x"
                                       << "'0.3x' is not a finite number";
        QTest::newRow("steep slope") << "slope"
                                     << "60"
                                     << "within ±45°";
        QTest::newRow("slope takes one") << "slope"
                                         << "5:1"
                                         << "takes one value";
        QTest::newRow("negative noise") << "noise"
                                        << "-1"
                                        << "must not be negative";
        QTest::newRow("zero drop") << "drop"
                                   << "0"
                                   << "must be positive";
        QTest::newRow("infinite") << "drop"
                                  << "inf"
                                  << "not a finite number";
    }
    void badFormsAreRefusedWithAReason() {
        QFETCH(QString, kind);
        QFETCH(QString, text);
        QFETCH(QString, reason);
        const std::string t = text.toStdString();
        QString message;
        try {
            if (kind == QLatin1String("push")) {
                parsePush(t);
            } else if (kind == QLatin1String("slope")) {
                parseSlope(t);
            } else if (kind == QLatin1String("noise")) {
                parseSensorNoise(t);
            } else {
                parseLinkDrop(t);
            }
        } catch (const std::invalid_argument& e) {
            message = QString::fromUtf8(e.what());
        }
        QVERIFY2(message.contains(reason), qPrintable(message));
    }
};

QTEST_APPLESS_MAIN(TestSimDisturbance)
#include "tst_SimDisturbance.moc"
