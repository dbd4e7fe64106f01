// The what-if re-run (issue 14) against walks of the real MuJoCo simulator recorded by the live
// loop: re-run with the recorded parameters, it reproduces the recorded corrections and commands
// bit for bit over the whole walk, for every reference and every controller (the CoM-state PD
// too), parameter changes made just before the walk and in the middle of it, and the operator's
// stop included (the oracle is the recording itself, which the live loop wrote). With other
// parameters it is open loop: the measured ZMP stays the recorded one and only what the pipeline
// computes changes. Recordings it cannot re-run are refused, saying why.
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "loop/BalanceLoop.h"
#include "loop/BalanceParameters.h"
#include "loop/RecorderSink.h"
#include "loop/WhatIfRun.h"
#include "robot/DescriptionLoader.h"
#include "session/Recorder.h"
#include "session/SessionReader.h"
#include "session/SessionWriter.h"
#include "sim/SimTransport.h"
#include "tst_Patience.h"
#include "tst_RecordedWalk.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace zmp;
using session::LoopState;

namespace {

std::shared_ptr<control::SvrController> defaultSvr() {
    auto loaded = control::loadSvr(ZMP_DEFAULT_SVR_MODEL);
    return std::make_shared<control::SvrController>(std::move(loaded.model),
                                                    std::move(loaded.scaling), loaded.features);
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

QString shown(double v) {
    return QString::number(v, 'g', 17) + (std::signbit(v) && v == 0 ? QStringLiteral(" (-0)") : "");
}

/// The file keeps numbers to the bit but for the sign of zero: SQLite writes an integer-valued
/// REAL as an integer, so a -0 the loop computed reads back as 0. Compared as the file keeps it.
bool sameAsRecorded(double recorded, double rerun) {
    const double stored = rerun == 0.0 ? 0.0 : rerun;
    return (std::isnan(recorded) && std::isnan(rerun)) || sameBits(recorded, stored);
}

/// The first field in which the re-run's sample differs from the recorded one, bit for bit.
QString difference(const session::LoopSample& r, const session::LoopSample& x) {
    const std::pair<const char*, std::pair<double, double>> fields[] = {
        {"correction_rad", {r.correction_rad, x.correction_rad}},
        {"torso_correction_rad", {r.torsoCorrection_rad, x.torsoCorrection_rad}},
        {"ankle_correction_rad", {r.ankleCorrection_rad, x.ankleCorrection_rad}},
        {"x_zmp_ref_m", {r.xZmpRef_m, x.xZmpRef_m}},
        {"x_com_ref_m", {r.xComRef_m, x.xComRef_m}},
        {"x_zmp_m", {r.xZmp_m, x.xZmp_m}},
        {"error_m", {r.error_m, x.error_m}},
        {"delta_error_m", {r.deltaError_m, x.deltaError_m}},
        {"gait_time_s", {r.gaitTime_s, x.gaitTime_s}},
        {"theta_torso_rad", {r.thetaTorso_rad, x.thetaTorso_rad}},
    };
    for (const auto& [name, values] : fields) {
        if (!sameAsRecorded(values.first, values.second)) {
            return QStringLiteral("%1: recorded %2, re-run %3")
                .arg(QLatin1String(name))
                .arg(shown(values.first), shown(values.second));
        }
    }
    for (std::size_t j = 0; j < r.jointCommand_rad.size(); ++j) {
        if (!sameAsRecorded(r.jointCommand_rad[j], x.jointCommand_rad[j])) {
            return QStringLiteral("command %1: recorded %2, re-run %3")
                .arg(j)
                .arg(shown(r.jointCommand_rad[j]), shown(x.jointCommand_rad[j]));
        }
    }
    if (r.step != x.step || r.phase != x.phase || r.supportFoot != x.supportFoot) {
        return QStringLiteral("step/phase/support: recorded %1, re-run %2").arg(r.step).arg(x.step);
    }
    return {};
}

} // namespace

class TestWhatIfRun : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void reproducesTheRecording_data() {
        QTest::addColumn<QString>("reference");
        QTest::addColumn<QString>("controller");
        QTest::addColumn<bool>("stop");
        for (const char* reference : {"fixed", "kurt", "shifted", "proposed"}) {
            for (const char* controller : {"none", "pd", "svr", "com"}) {
                QTest::addRow("%s-%s", reference, controller)
                    << QString::fromLatin1(reference) << QString::fromLatin1(controller) << false;
            }
        }
        QTest::addRow("proposed-pd-operator-stop")
            << QStringLiteral("proposed") << QStringLiteral("pd") << true;
    }

    void reproducesTheRecording() {
        QFETCH(QString, reference);
        QFETCH(QString, controller);
        QFETCH(bool, stop);
        const QByteArray r = reference.toLatin1();
        const QByteArray c = controller.toLatin1();
        test::WalkScript script;
        script.reference = r.constData();
        script.controller = c.constData();
        script.steps = stop ? 0 : 3;
        script.stopAtStep1 = stop;
        const auto svr = controller == QLatin1String("svr") ? defaultSvr() : nullptr;
        const QString path = dir_.filePath(
            QStringLiteral("%1-%2-%3.db").arg(reference, controller).arg(stop ? "stop" : "steps"));
        const QString failed = test::recordSimulatedWalk(path, script, svr);
        QVERIFY2(failed.isEmpty(), qPrintable(failed));

        session::SessionReader reader(path.toStdString());
        loop::RerunSettings settings;
        settings.svr = controller == QLatin1String("svr") ? defaultSvr() : nullptr;
        loop::WhatIfRun rerun(reader, robot::paperRobot(), settings);
        QString first;
        std::uint64_t walking = 0;
        double largest = 0;
        const auto result = rerun.run([&](const loop::RerunSample& s) {
            if (first.isEmpty()) {
                const QString d = difference(s.recorded, s.rerun);
                if (!d.isEmpty())
                    first = QStringLiteral("period %1 (%2, step %3): %4")
                                .arg(s.recorded.period)
                                .arg(QLatin1String(loop::toString(s.recorded.state)))
                                .arg(s.recorded.step)
                                .arg(d);
            }
            walking += session::isWalkingState(s.recorded.state) ? 1 : 0;
            largest = std::max(largest, std::abs(s.rerun.correction_rad));
            return true;
        });
        QVERIFY2(first.isEmpty(), qPrintable(first));
        QCOMPARE(result.samples, reader.summary().samples);
        QCOMPARE(result.identicalSamples, result.samples);
        QVERIFY(walking > 500); // the walk is in it
        QCOMPARE(largest > 0, controller != QLatin1String("none"));
        QCOMPARE(result.periodSource, std::string("the robot's HELLO"));
        QCOMPARE(result.rerun.steps.size(), result.recorded.steps.size());
        QVERIFY(sameBits(result.rerun.xnRms, result.recorded.xnRms));
        QVERIFY(sameBits(result.rerun.nmRms_deg, result.recorded.nmRms_deg));
        // The mid-walk edits are in the recording, so the identity covered them.
        QVERIFY(reader.parameterSets().size() >= 3);
    }

    void otherParametersAreOpenLoop() {
        const QString path = dir_.filePath(QStringLiteral("open-loop.db"));
        test::WalkScript script;
        script.editMidWalk = false;
        const QString failed = test::recordSimulatedWalk(path, script, nullptr);
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
        session::SessionReader reader(path.toStdString());

        loop::RerunSettings none;
        none.choices[loop::param::kController] = "none";
        none.choices[loop::param::kReference] = "fixed";
        loop::WhatIfRun rerun(reader, robot::paperRobot(), none);
        std::uint64_t refDiffers = 0;
        std::uint64_t walking = 0;
        bool zmpSame = true;
        bool noCorrection = true;
        const auto result = rerun.run([&](const loop::RerunSample& s) {
            zmpSame = zmpSame && sameAsRecorded(s.recorded.xZmp_m, s.rerun.xZmp_m);
            noCorrection = noCorrection && s.rerun.correction_rad == 0.0;
            if (session::isWalkingState(s.recorded.state)) {
                ++walking;
                refDiffers += s.recorded.xZmpRef_m != s.rerun.xZmpRef_m ? 1 : 0;
            }
            return true;
        });
        QVERIFY(zmpSame);      // the robot's motion is the recorded one
        QVERIFY(noCorrection); // no controller: no correction, ever
        QVERIFY(refDiffers > walking / 2);
        QVERIFY(result.identicalSamples < result.samples);
        QCOMPARE(result.rerun.steps.size(), result.recorded.steps.size());
        QVERIFY(result.rerun.xnRms != result.recorded.xnRms);
        for (const auto& set : result.parameterSets) {
            QVERIFY(set.parameters.find("\"controller\":\"none\"") != std::string::npos);
            QVERIFY(set.parameters.find("\"reference\":\"fixed\"") != std::string::npos);
        }

        // Cancelled from the sink: it stops there.
        loop::WhatIfRun again(reader, robot::paperRobot(), {});
        std::uint64_t seen = 0;
        const auto cut = again.run([&](const loop::RerunSample&) { return ++seen < 10; });
        QVERIFY(cut.cancelled);
        QCOMPARE(cut.samples, std::uint64_t{10});
    }

    void refusesWhatItCannotRerun() {
        const QString path = dir_.filePath(QStringLiteral("open-loop.db"));
        QVERIFY(QFile::exists(path)); // from the test before
        session::SessionReader reader(path.toStdString());
        const auto refused = [&](loop::RerunSettings s) {
            try {
                loop::WhatIfRun run(reader, robot::paperRobot(), std::move(s));
            } catch (const loop::RerunError& e) {
                return QString::fromStdString(e.what());
            }
            return QString();
        };
        loop::RerunSettings unknown;
        unknown.values["gamma"] = 1;
        QVERIFY(refused(unknown).contains(QLatin1String("'gamma'")));
        loop::RerunSettings outside;
        outside.values[loop::param::kAlpha] = 7;
        QVERIFY(refused(outside).contains(QLatin1String("alpha")));
        loop::RerunSettings badChoice;
        badChoice.choices[loop::param::kReference] = "sideways";
        QVERIFY(refused(badChoice).contains(QLatin1String("sideways")));

        // A recording that begins in the middle of a walk, and one of a gait from a file.
        const auto write = [&](const QString& name, const std::string& gait, LoopState state) {
            const QString file = dir_.filePath(name);
            session::SessionMetadata metadata;
            metadata.values["gait"] = gait;
            session::SessionWriter writer(file.toStdString(), metadata);
            session::LoopSample s;
            s.period = 5;
            s.state = state;
            const session::ParameterSetRecord set{
                1, 0, 1, loop::ParameterSet::defaults(loop::makeBalanceParameterModel()).toJson()};
            writer.write({&s, 1}, {}, {&set, 1});
            writer.close("walked");
            return file;
        };
        {
            session::SessionReader mid(
                write(QStringLiteral("mid.db"), "designed", LoopState::Walking).toStdString());
            loop::WhatIfRun run(mid, robot::paperRobot(), {});
            QVERIFY_THROWS_EXCEPTION(loop::RerunError, run.run());
        }
        session::SessionReader fromFile(
            write(QStringLiteral("gait.db"), "recorded.csv", LoopState::Connected).toStdString());
        QVERIFY_THROWS_EXCEPTION(loop::RerunError,
                                 loop::WhatIfRun(fromFile, robot::paperRobot(), {}));
    }
};

QTEST_GUILESS_MAIN(TestWhatIfRun)
#include "tst_WhatIfRun.moc"
