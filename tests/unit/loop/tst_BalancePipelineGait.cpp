// BalancePipeline::setGait (issue 8): a gait is changed only between walks. Taken while
// standing (the pipeline then walks it), refused with a reason while a walk is under way (the
// gait in use stays), taken again once the walk is over.
#include "gait/RecordedGait.h"
#include "gait/WalkingGait.h"
#include "loop/BalanceParameters.h"
#include "loop/BalancePipeline.h"
#include "loop/GaitFile.h"
#include "robot/DescriptionLoader.h"
#include "tst_GaitFileSamples.h"

#include <QtTest>

#include <memory>
#include <stdexcept>
#include <string>

using namespace zmp;

namespace {

std::unique_ptr<gait::Gait> recorded(const robot::RobotDescription& robot) {
    return std::make_unique<gait::RecordedGait>(robot, loop::loadGaitFile(test::kGaitSample).cycle);
}

std::unique_ptr<gait::Gait> designed(const robot::RobotDescription& robot) {
    return std::make_unique<gait::WalkingGait>(robot, gait::WalkingGaitDesign{});
}

} // namespace

class TestBalancePipelineGait : public QObject {
    Q_OBJECT
private slots:
    void takenWhileStandingRefusedWhileWalking() {
        const robot::RobotDescription robot = robot::paperRobot();
        loop::BalancePipeline pipeline(robot, 0.01);
        const loop::ActiveParameters parameters(std::make_shared<const loop::ParameterSet>(
            loop::ParameterSet::defaults(loop::makeBalanceParameterModel())));
        pipeline.configure(parameters);
        QCOMPARE(pipeline.gait().describe(), std::string("designed"));

        // Standing: taken.
        pipeline.beginStanding(0, pipeline.gait().standingPosture());
        pipeline.setGait(recorded(robot));
        const std::string fromFile = "recorded gait from " + test::kGaitSample.toStdString();
        QCOMPARE(pipeline.gait().describe(), fromFile);

        // Walking: refused, saying why, and the gait from file stays the one walked.
        pipeline.startWalk(0, 4);
        QVERIFY(pipeline.gait().walking());
        try {
            pipeline.setGait(designed(robot));
            QFAIL("a gait was taken mid-walk");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(std::string(e.what()).find("walking") != std::string::npos, e.what());
        }
        QCOMPARE(pipeline.gait().describe(), fromFile);
        QVERIFY(pipeline.gait().walking());

        // Stopping (finishing the step) is still walking: refused too.
        pipeline.stopWalk();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pipeline.setGait(designed(robot)));
        QCOMPARE(pipeline.gait().describe(), fromFile);

        // The walk forgotten (a new connection): taken again.
        pipeline.reset();
        QVERIFY(!pipeline.gait().walking());
        pipeline.setGait(designed(robot));
        QCOMPARE(pipeline.gait().describe(), std::string("designed"));
    }

    void noGaitIsRefused() {
        loop::BalancePipeline pipeline(robot::paperRobot(), 0.01);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pipeline.setGait(nullptr));
        QCOMPARE(pipeline.gait().describe(), std::string("designed"));
    }
};

QTEST_GUILESS_MAIN(TestBalancePipelineGait)
#include "tst_BalancePipelineGait.moc"
