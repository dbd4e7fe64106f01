// The CoM-state PD (issue 15) walking the twin: the real MuJoCo simulator in lock-step, through
// the one walk (loop::WalkRun, as zmpctl walk and the experiments walk). At 0.07 m / 2 s, four
// steps, seed 1, it walks every step and its XN_RMS is at least 10 % below the same walk
// without a controller, for each of Table 2's references (docs/controller.md measured 22-29 %).
// The default SVR, trained on that teacher's walks (scripts/train-default-svr), reads the CoM's
// error and walks the same way at least 5 % below no control (docs/results.md measured 9-26 %
// at this gait).
//
// Oracle: eq. 12 computed here from the recorded samples (the RMS of X_ZMP − X_ZMP_ref over X_S
// of every walking sample of each step, averaged over the steps), not the product's metrics
// (which select a step's samples their own way: both must show the drop), and the comparison
// against the uncontrolled walk of the same twin (lock-step; seed 1).
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "experiment/CancelToken.h"
#include "experiment/TwinWalk.h"
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>

using namespace zmp;

namespace {

struct Walked {
    bool walked = false;
    int steps = 0;
    double productXn = 0; ///< the walk's own XN_RMS, for the message
    double xn = 0;        ///< eq. 12 from the recording
    double largestCorrection_rad = 0;
};

Walked walk(const QString& path, const char* reference, const char* controller) {
    const robot::RobotDescription robot = robot::paperRobot();
    experiment::TwinWalkSpec spec(loop::ParameterSet::defaults(loop::makeBalanceParameterModel())
                                      .withChoice(loop::param::kReference, reference)
                                      .withChoice(loop::param::kController, controller)
                                      .with(loop::param::kStepLength, 0.07)
                                      .with(loop::param::kSwingTime, 2.0));
    spec.robot = &robot;
    spec.seed = 1;
    spec.steps = 4;
    spec.recordPath = path.toStdString();
    spec.experiment = "tst_com_state_walk";
    if (std::string_view(controller) == "svr") {
        auto loaded = control::loadSvr(ZMP_DEFAULT_SVR_MODEL);
        spec.svr = std::make_shared<control::SvrController>(
            std::move(loaded.model), std::move(loaded.scaling), loaded.features);
    }
    experiment::CancelToken cancel;
    const experiment::TwinWalk w = experiment::walkOnTwin(spec, cancel);
    Walked out;
    out.walked = w.recorded && w.result.ended().outcome == loop::WalkOutcome::Walked;
    out.steps = w.result.stepsDone();
    out.productXn = w.result.toJson().value("xn_rms").toDouble();

    // eq. 12: per step, sqrt(mean((x_zmp − x_zmp_ref)²)) / X_S; then the mean over the steps.
    session::SessionReader reader(spec.recordPath);
    std::map<int, std::pair<double, int>> perStep; // step -> (sum of squares, samples)
    reader.forEachSample(session::SampleRange::all(), [&](const session::LoopSample& s) {
        if (session::isWalkingState(s.state) && s.step >= 1) {
            const double e = s.xZmp_m - s.xZmpRef_m;
            perStep[s.step].first += e * e;
            perStep[s.step].second += 1;
        }
        out.largestCorrection_rad = std::max(out.largestCorrection_rad, std::abs(s.correction_rad));
    });
    double sum = 0;
    for (const auto& [step, squares] : perStep) {
        sum += std::sqrt(squares.first / squares.second) / robot.normalisation.xZmpM;
    }
    out.xn = perStep.empty() ? NAN : sum / static_cast<double>(perStep.size());
    return out;
}

} // namespace

class TestComStateWalk : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void lowersXnRmsAgainstNoControl_data() {
        QTest::addColumn<QString>("reference");
        for (const char* reference : {"fixed", "kurt", "proposed"}) {
            QTest::newRow(reference) << QString::fromLatin1(reference);
        }
    }

    void lowersXnRmsAgainstNoControl() {
        QFETCH(QString, reference);
        const QByteArray r = reference.toLatin1();
        const Walked none = walk(dir_.filePath(reference + "-none.db"), r.constData(), "none");
        const Walked com = walk(dir_.filePath(reference + "-com.db"), r.constData(), "com");
        const QString seen = QStringLiteral("XN_RMS none %1 (the walk's %2), com %3 (%4)")
                                 .arg(none.xn)
                                 .arg(none.productXn)
                                 .arg(com.xn)
                                 .arg(com.productXn);
        qInfo("%s: %s", r.constData(), qPrintable(seen));
        QVERIFY2(none.walked && none.steps == 4, qPrintable(seen));
        QVERIFY2(com.walked && com.steps == 4, qPrintable(seen));
        QCOMPARE(none.largestCorrection_rad, 0.0);
        QVERIFY(com.largestCorrection_rad > 0.005); // it did act
        QVERIFY2(com.xn <= 0.9 * none.xn, qPrintable(seen));
        // The walk's own index says the same (it is measured over the same steps).
        QVERIFY2(com.productXn <= 0.9 * none.productXn, qPrintable(seen));
    }

    void theDefaultSvrLowersXnRmsAgainstNoControl_data() { lowersXnRmsAgainstNoControl_data(); }

    void theDefaultSvrLowersXnRmsAgainstNoControl() {
        QFETCH(QString, reference);
        QVERIFY(control::loadSvr(ZMP_DEFAULT_SVR_MODEL).features == control::SvrFeatures::ComError);
        const QByteArray r = reference.toLatin1();
        const Walked none = walk(dir_.filePath(reference + "-none2.db"), r.constData(), "none");
        const Walked svr = walk(dir_.filePath(reference + "-svr.db"), r.constData(), "svr");
        const QString seen = QStringLiteral("XN_RMS none %1 (the walk's %2), svr %3 (%4)")
                                 .arg(none.xn)
                                 .arg(none.productXn)
                                 .arg(svr.xn)
                                 .arg(svr.productXn);
        qInfo("%s: %s", r.constData(), qPrintable(seen));
        QVERIFY2(none.walked && none.steps == 4, qPrintable(seen));
        QVERIFY2(svr.walked && svr.steps == 4, qPrintable(seen));
        QVERIFY(svr.largestCorrection_rad > 0.005);
        QVERIFY2(svr.xn <= 0.95 * none.xn, qPrintable(seen));
        QVERIFY2(svr.productXn <= 0.95 * none.productXn, qPrintable(seen));
    }
};

QTEST_GUILESS_MAIN(TestComStateWalk)
#include "tst_ComStateWalk.moc"
