// What the recording keeps of a period's input (schema 2): the pipeline copies the raw force
// counts and whether servo positions came into the sample as received, and the values in force
// serialise whole (every parameter, numbers to the last bit) for the parameter_sets table.
#include "loop/ActiveParameters.h"
#include "loop/BalanceParameters.h"
#include "loop/BalancePipeline.h"
#include "robot/DescriptionLoader.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <memory>

using namespace zmp;

class TestRecordedInputs : public QObject {
    Q_OBJECT
private slots:
    void theSampleKeepsTheRawInputsAsReceived() {
        const robot::RobotDescription robot = robot::paperRobot();
        loop::BalancePipeline pipeline(robot, 0.01);
        const loop::ActiveParameters parameters(std::make_shared<const loop::ParameterSet>(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel())));
        pipeline.configure(parameters);
        loop::PeriodInput in;
        in.forceCounts = {0, 1, 4095, 65535, 1234, 40000, 7, 32768};
        in.robotTime_s = 1.25;
        in.robotStatus = 0x10;
        in.sensorSequence = 77;
        robot::JointAngles q{};
        for (std::size_t j = 0; j < q.size(); ++j) {
            q[j] = 0.01 * static_cast<double>(j) - 0.02;
        }
        in.servoPositions = q;
        session::LoopSample s;
        robot::JointAngles command{};
        pipeline.step(in, false, s, command);
        for (std::size_t k = 0; k < in.forceCounts.size(); ++k) {
            QCOMPARE(s.forceCounts[k], in.forceCounts[k]);
        }
        QVERIFY(s.servoReported);
        for (std::size_t j = 0; j < q.size(); ++j) {
            QCOMPARE(s.jointMeasured_rad[j], q[j]);
        }
        in.servoPositions.reset();
        in.forceCounts.fill(321);
        pipeline.step(in, false, s, command);
        QVERIFY(!s.servoReported);
        QCOMPARE(s.forceCounts[5], std::uint16_t{321});
    }

    void theValuesInForceSerialiseWhole() {
        const auto model = loop::makeBalanceParameterModel();
        const loop::ParameterSet set =
            loop::ParameterSet::defaults(model).with("alpha", 0.1 + 0.2); // not 0.3 exactly
        const loop::ActiveParameters active(std::make_shared<const loop::ParameterSet>(set));
        const QJsonObject o =
            QJsonDocument::fromJson(QByteArray::fromStdString(active.toJson())).object();
        QCOMPARE(o.size(), static_cast<qsizetype>(model->specs().size()));
        QCOMPARE(o.value("alpha").toDouble(), 0.1 + 0.2); // to the last bit
        QVERIFY(o.value("controller").isString());
        QCOMPARE(active.toJson(), set.toJson());
    }
};

QTEST_GUILESS_MAIN(TestRecordedInputs)
#include "tst_RecordedInputs.moc"
