#include "loop/BalanceParameters.h"
#include "loop/PendingParameters.h"
#include "loop/ReferencePlan.h"

#include <QtTest>

using namespace zmp::loop;

class TestPendingParameters : public QObject {
    Q_OBJECT
private:
    static PendingParameters fresh() {
        return PendingParameters(ParameterSet::defaults(makeBalanceParameterModel()));
    }
    static std::size_t at(const PendingParameters& p, const char* name) {
        return p.model().indexOf(name);
    }

private slots:
    void editsArePendingUntilTaken() {
        auto p = fresh();
        QVERIFY(!p.hasChanges());
        p.set(at(p, param::kAlpha), 0.2);
        QCOMPARE(p.state(at(p, param::kAlpha)), PendingParameters::State::Pending);
        QCOMPARE(p.state(at(p, param::kKp)), PendingParameters::State::InForce);
        QCOMPARE(p.changes(), std::vector<std::size_t>{at(p, param::kAlpha)});
        QCOMPARE(p.running().value(param::kAlpha), 0.125); // nothing in force changed

        const ParameterSet sent = p.take();
        QCOMPARE(sent.version(), 2u);
        QCOMPARE(sent.value(param::kAlpha), 0.2);
        QVERIFY(!p.hasChanges());
        QCOMPARE(p.state(at(p, param::kAlpha)), PendingParameters::State::Sent);

        p.applied(2); // the loop reports version 2 in force
        QCOMPARE(p.state(at(p, param::kAlpha)), PendingParameters::State::InForce);
        QCOMPARE(p.running().value(param::kAlpha), 0.2);
        QCOMPARE(p.running().version(), 2u);
    }

    void aRefusedValueChangesNothing() {
        auto p = fresh();
        const std::size_t step = at(p, param::kStepLength);
        try {
            p.set(step, 0.8);
            QFAIL("0.8 m accepted in a 0-0.15 m range");
        } catch (const ParameterError& e) {
            QVERIFY2(std::string(e.what()).find("[0, 0.15] m") != std::string::npos, e.what());
        }
        QCOMPARE(p.value(step), 0.07);
        QVERIFY(!p.hasChanges());

        std::vector<double> all(p.values().begin(), p.values().end());
        all[at(p, param::kAlpha)] = 0.3;
        all[step] = -1; // one bad value: none of them is taken
        QVERIFY_THROWS_EXCEPTION(ParameterError, p.setAll(all));
        QCOMPARE(p.value(at(p, param::kAlpha)), 0.125);
    }

    void revertReturnsToTheRunningSetNotTheSentOne() {
        auto p = fresh();
        p.set(at(p, param::kAlpha), 0.2);
        (void)p.take(); // sent, not yet in force (walking: waits for the step)
        p.set(at(p, param::kKp), 3);
        p.revert();
        QCOMPARE(p.value(at(p, param::kKp)), 0.5);
        QCOMPARE(p.value(at(p, param::kAlpha)), 0.125);
        // Reverted against a sent α: sending again would put the running α back.
        QCOMPARE(p.state(at(p, param::kAlpha)), PendingParameters::State::Pending);
        QCOMPARE(p.take().version(), 3u);
    }

    void theRunningSetIsTheOneTheLoopReports() {
        auto p = fresh();
        p.set(at(p, param::kAlpha), 0.2);
        (void)p.take(); // v2
        p.set(at(p, param::kAlpha), 0.3);
        (void)p.take(); // v3
        p.applied(2);
        QCOMPARE(p.running().value(param::kAlpha), 0.2);
        QCOMPARE(p.state(at(p, param::kAlpha)), PendingParameters::State::Sent); // v3's 0.3
        p.applied(1); // an older report changes nothing
        QCOMPARE(p.running().value(param::kAlpha), 0.2);
        p.applied(3);
        QCOMPARE(p.running().value(param::kAlpha), 0.3);
    }

    void parametersInUseFollowTheReferenceAndController() {
        const auto defaults = ParameterSet::defaults(makeBalanceParameterModel());
        const auto& model = defaults.model();
        const auto inUse = [&](const ParameterSet& s, const char* name) -> bool {
            return parametersInUse(model, s.values())[model.indexOf(name)];
        };
        // proposed, H from the law, PD
        QVERIFY(inUse(defaults, param::kAlpha));
        QVERIFY(inUse(defaults, param::kHSlope) && inUse(defaults, param::kHIntercept));
        QVERIFY(!inUse(defaults, param::kH));
        QVERIFY(inUse(defaults, param::kKp) && inUse(defaults, param::kKd));
        const auto constant = defaults.withChoice(param::kHMode, "constant");
        QVERIFY(inUse(constant, param::kH) && !inUse(constant, param::kHSlope));
        const auto kurt = defaults.withChoice(param::kReference, "kurt");
        QVERIFY(!inUse(kurt, param::kAlpha) && !inUse(kurt, param::kHMode));
        QVERIFY(!inUse(kurt, param::kH) && !inUse(kurt, param::kHIntercept));
        QVERIFY(inUse(kurt, param::kStepLength) && inUse(kurt, param::kOmega));
        const auto shifted = defaults.withChoice(param::kReference, "shifted");
        QVERIFY(inUse(shifted, param::kAlpha) && !inUse(shifted, param::kHMode));
        QVERIFY(!inUse(defaults.withChoice(param::kReference, "fixed"), param::kAlpha));
        const auto svr = defaults.withChoice(param::kController, "svr");
        QVERIFY(!inUse(svr, param::kKp) && !inUse(svr, param::kKd));
        QVERIFY(!inUse(svr, param::kKc) && !inUse(svr, param::kKv));
        QVERIFY(inUse(svr, param::kFilterCutoff));
        QVERIFY(!inUse(defaults, param::kKc) && !inUse(defaults, param::kKv));
        const auto com = defaults.withChoice(param::kController, "com");
        QVERIFY(inUse(com, param::kKc) && inUse(com, param::kKv));
        QVERIFY(!inUse(com, param::kKp) && !inUse(com, param::kKd));
    }

    void theStepPlanKeepsTheDoubleSupportAFractionOfTheStep() {
        // T0 = T_s·DSP/(DSP−2): with T_s = 2 s and DSP = 20, T0 = 40/18 s and T_ds = 2·T0/DSP.
        const auto set = ParameterSet::defaults(makeBalanceParameterModel());
        const auto plan = stepPlan(set.model(), set.values());
        QCOMPARE(plan.singleSupportTime, 2.0);
        QVERIFY(std::abs(plan.stepTime() - 40.0 / 18.0) < 1e-12);
        QVERIFY(std::abs(plan.doubleSupportTime - 2 * plan.stepTime() / 20) < 1e-12);
        QCOMPARE(plan.stepLength, 0.07);
    }
};

QTEST_APPLESS_MAIN(TestPendingParameters)
#include "tst_PendingParameters.moc"
